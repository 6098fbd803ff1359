// index.html: the header with the run's facts, the per-method summary, the charts and the table of cells, in
// one file that opens from disk with no network (scripts, style and data inlined; images linked relatively).
#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <sstream>

#include "study_report_parts.hpp"

namespace rigforge::embedded {
extern const std::size_t studyReportAssetsCount;
extern const char* const studyReportAssetsNames[];
extern const char* const studyReportAssetsTexts[];
}  // namespace rigforge::embedded

namespace rigforge {

namespace {

std::string reportAsset(const char* name) {
  for (std::size_t i = 0; i < embedded::studyReportAssetsCount; ++i)
    if (std::strcmp(embedded::studyReportAssetsNames[i], name) == 0)
      return embedded::studyReportAssetsTexts[i];
  return {};
}

std::string htmlText(const std::string& text) {
  std::string out;
  out.reserve(text.size());
  for (const char c : text) {
    const char* entity = c == '&'    ? "&amp;"
                         : c == '<'  ? "&lt;"
                         : c == '>'  ? "&gt;"
                         : c == '"'  ? "&quot;"
                         : c == '\'' ? "&#39;"
                                     : nullptr;
    if (entity != nullptr) {
      out += entity;
    } else {
      out += c;
    }
  }
  return out;
}

// `text` made safe inside a <script> or <style> element: no "</script", "</style" or "<!--" that would end
// or change the element (each becomes an escape that means the same in JavaScript and CSS).
std::string escapeRawText(std::string text) {
  for (size_t at = text.find('<'); at != std::string::npos; at = text.find('<', at + 1)) {
    std::string lower = text.substr(at + 1, 6);
    std::transform(lower.begin(), lower.end(), lower.begin(),
                   [](unsigned char c) { return std::tolower(c); });
    if (lower.rfind("/scrip", 0) == 0 || lower.rfind("/style", 0) == 0 || lower.rfind("!--", 0) == 0) {
      text.insert(at + 1, "\\");
    }
  }
  return text;
}

// A relative file path as a URL path: every byte but unreserved characters and '/' percent-encoded.
std::string htmlUrlPath(const std::string& path) {
  static const char* const kHex = "0123456789ABCDEF";
  std::string out;
  for (const unsigned char c : path) {
    if (std::isalnum(c) || std::strchr("-._~/", c) != nullptr) {
      out += static_cast<char>(c);
    } else {
      out += '%';
      out += kHex[c >> 4];
      out += kHex[c & 15];
    }
  }
  return out;
}

// The numbers of the cells table and the summary: rounded text, the exact value to sort on and show on hover.
std::string htmlNumberCell(double value, const std::string& extraClass = "") {
  if (!std::isfinite(value)) return "<td class=\"num missing\" data-value=\"\">–</td>";
  const std::string exact = studyExactNumber(value);
  return "<td class=\"num" + extraClass + "\" data-value=\"" + exact + "\" title=\"" + exact + "\">" +
         studyReportNumber(value) + "</td>";
}

std::string htmlColumnHeader(const StudyMetricColumn& column) {
  const std::string direction = column.lowerIsBetter ? "↓" : "↑";
  const std::string hint = column.lowerIsBetter ? "lower is better" : "higher is better";
  return "<th data-type=\"number\" title=\"" + htmlText(column.key + ": " + hint) + "\">" +
         htmlText(column.label) + "<span class=\"unit\">" + htmlText(column.unit) + " " + direction +
         "</span></th>";
}

bool reportHasFile(const std::string& folder, const std::string& relative) {
  if (relative.empty() || std::filesystem::path(relative).is_absolute()) return false;
  std::error_code ec;
  return std::filesystem::is_regular_file(std::filesystem::path(folder) / relative, ec);
}

std::string htmlSeconds(double seconds) {
  if (seconds < 120.0) return studyReportNumber(seconds) + " s";
  return studyReportNumber(seconds / 60.0) + " min";
}

void writeHtmlFacts(std::ostringstream& out, const std::string& heading,
                    const std::vector<std::pair<std::string, std::string>>& facts) {
  if (facts.empty()) return;
  out << "<div class=\"facts\"><h3>" << htmlText(heading) << "</h3><table>\n";
  for (const auto& [name, value] : facts)
    out << "<tr><th>" << htmlText(name) << "</th><td>" << htmlText(value) << "</td></tr>\n";
  out << "</table></div>\n";
}

void writeHtmlHeader(std::ostringstream& out, const StudyResults& results,
                     const std::vector<StudyReportScript>& scripts) {
  const StudyRunInfo& info = results.info;
  const size_t ok = static_cast<size_t>(std::count_if(results.cells.begin(), results.cells.end(),
                                                      [](const StudyCellResult& c) { return c.ok; }));
  std::vector<std::string> inputs;
  for (const StudyCellResult& cell : results.cells)
    if (std::find(inputs.begin(), inputs.end(), cell.input) == inputs.end()) inputs.push_back(cell.input);
  out << "<header>\n<p class=\"kicker\">RigForge " << htmlText(info.kind.empty() ? "" : info.kind + " ")
      << "study</p>\n<h1>" << htmlText(info.name.empty() ? "Study" : info.name) << "</h1>\n";
  if (!info.description.empty()) out << "<p class=\"description\">" << htmlText(info.description) << "</p>\n";
  out << "<p class=\"meta\">" << inputs.size() << " inputs × " << results.methods.size() << " methods · "
      << results.cells.size() << " cells (" << ok << " ok, " << results.cells.size() - ok << " failed) · "
      << htmlSeconds(info.seconds) << " with " << info.jobs << (info.jobs == 1 ? " job" : " jobs") << "</p>\n"
      << "</header>\n";

  std::string charts;
  for (const StudyReportScript& script : scripts)
    charts += (charts.empty() ? "" : ", ") + script.package + " " + script.version;
  std::vector<std::pair<std::string, std::string>> run = {
      {"study file", info.studyFile},      {"RigForge", info.rigforgeVersion},
      {"started (UTC)", info.started},     {"wall time", htmlSeconds(info.seconds)},
      {"jobs", std::to_string(info.jobs)}, {"chart scripts", charts}};
  run.erase(std::remove_if(run.begin(), run.end(), [](const auto& fact) { return fact.second.empty(); }),
            run.end());
  out << "<section id=\"run\" class=\"fact-row\">\n";
  writeHtmlFacts(out, "Run", run);
  writeHtmlFacts(out, "Machine", {info.machine.begin(), info.machine.end()});
  writeHtmlFacts(out, "Settings", {info.settings.begin(), info.settings.end()});
  out << "</section>\n";
}

// One method's row of the summary: its cells' outcomes and the mean of each column over its ok cells.
struct MethodSummary {
  int ok = 0;
  int failed = 0;
  std::vector<double> means;  // per column of the results, NaN when no ok cell has the figure
  double meanSeconds = NAN;   // wall time per ok cell
};

MethodSummary summarizeMethod(const StudyResults& results, const std::string& method) {
  const size_t columns = results.columns.size();
  MethodSummary summary;
  std::vector<double> sum(columns, 0.0);
  std::vector<int> count(columns, 0);
  double seconds = 0.0;
  for (const StudyCellResult& cell : results.cells) {
    if (cell.method != method) continue;
    if (!cell.ok) {
      ++summary.failed;
      continue;
    }
    ++summary.ok;
    seconds += cell.seconds;
    for (size_t c = 0; c < columns; ++c) {
      const auto found = cell.metrics.find(results.columns[c].key);
      if (found == cell.metrics.end() || !std::isfinite(found->second)) continue;
      sum[c] += found->second;
      ++count[c];
    }
  }
  summary.means.assign(columns, NAN);
  for (size_t c = 0; c < columns; ++c)
    if (count[c] > 0) summary.means[c] = sum[c] / count[c];
  if (summary.ok > 0) summary.meanSeconds = seconds / summary.ok;
  return summary;
}

// The best mean of each column across methods; NaN where fewer than two methods have one (nothing to rank).
std::vector<double> bestMeans(const StudyResults& results, const std::vector<MethodSummary>& summaries) {
  std::vector<double> best(results.columns.size(), NAN);
  for (size_t c = 0; c < results.columns.size(); ++c) {
    int withValue = 0;
    for (const MethodSummary& summary : summaries) {
      const double value = summary.means[c];
      if (!std::isfinite(value)) continue;
      ++withValue;
      const bool better = results.columns[c].lowerIsBetter ? value < best[c] : value > best[c];
      if (!std::isfinite(best[c]) || better) best[c] = value;
    }
    if (withValue < 2) best[c] = NAN;
  }
  return best;
}

void writeHtmlSummary(std::ostringstream& out, const StudyResults& results) {
  std::vector<MethodSummary> summaries;
  for (const std::string& method : results.methods) summaries.push_back(summarizeMethod(results, method));
  const std::vector<double> best = bestMeans(results, summaries);
  out << "<section id=\"summary\">\n<h2>Methods</h2>\n"
      << "<p class=\"note\">Means over each method's ok cells; the best mean of each column is "
      << "<span class=\"best-sample\">highlighted</span> (↓ lower is better, ↑ higher is better). "
      << "Click a header to sort.</p>\n"
      << "<table class=\"sortable data\" id=\"summary-table\">\n<thead><tr><th data-type=\"text\">method</th>"
      << "<th data-type=\"number\">ok</th><th data-type=\"number\">failed</th>";
  for (const StudyMetricColumn& column : results.columns) out << htmlColumnHeader(column);
  out << "<th data-type=\"number\">wall time<span class=\"unit\">s per cell</span></th></tr></thead>\n"
      << "<tbody>\n";
  for (size_t m = 0; m < results.methods.size(); ++m) {
    const MethodSummary& summary = summaries[m];
    out << "<tr><td class=\"method\">" << htmlText(results.methods[m])
        << "</td><td class=\"num\" data-value=\"" << summary.ok << "\">" << summary.ok
        << "</td><td class=\"num" << (summary.failed ? " bad" : "") << "\" data-value=\"" << summary.failed
        << "\">" << summary.failed << "</td>";
    for (size_t c = 0; c < results.columns.size(); ++c) {
      const bool isBest = std::isfinite(best[c]) && summary.means[c] == best[c];
      out << htmlNumberCell(summary.means[c], isBest ? " best" : "");
    }
    out << htmlNumberCell(summary.meanSeconds) << "</tr>\n";
  }
  out << "</tbody>\n</table>\n</section>\n";
}

void writeHtmlCharts(std::ostringstream& out, const std::vector<StudyReportChart>& charts) {
  out << "<section id=\"charts\">\n<h2>Charts</h2>\n";
  if (charts.empty()) out << "<p class=\"note\">No cell ran to the end, so there is nothing to chart.</p>\n";
  for (const StudyReportChart& chart : charts) {
    out << "<figure class=\"chart\">\n<h3>" << htmlText(chart.title)
        << "</h3>\n<div class=\"chart-view\" id=\"" << htmlText(chart.id) << "\"></div>\n<figcaption>"
        << htmlText(chart.caption) << "</figcaption>\n</figure>\n";
  }
  out << "</section>\n";
}

void writeHtmlCells(std::ostringstream& out, const StudyResults& results, const std::string& folder) {
  out << "<section id=\"cells\">\n<h2>Cells</h2>\n"
      << "<p class=\"note\">One row per input and method. A thumbnail links to the full contact sheet; hover "
      << "a figure for its exact value.</p>\n"
      << "<table class=\"sortable data\" id=\"cells-table\">\n<thead><tr><th data-type=\"text\">input</th>"
      << "<th data-type=\"text\">method</th><th data-type=\"text\">status</th><th "
         "class=\"nosort\">sheet</th>";
  for (const StudyMetricColumn& column : results.columns) out << htmlColumnHeader(column);
  out << "<th data-type=\"number\">wall time<span class=\"unit\">s</span></th>"
      << "<th data-type=\"text\">cached</th>"
      << "<th class=\"nosort\">output</th></tr></thead>\n<tbody>\n";
  for (const StudyCellResult& cell : results.cells) {
    out << "<tr id=\"cell-" << htmlText(cell.id) << "\"" << (cell.ok ? "" : " class=\"failed-row\"")
        << "><td class=\"input\">" << htmlText(cell.input) << "</td><td class=\"method\">"
        << htmlText(cell.method) << "</td>";
    if (cell.ok) {
      out << "<td class=\"ok\">ok</td>";
    } else {
      out << "<td class=\"error\" data-value=\"failed: " << htmlText(cell.error)
          << "\"><strong>failed</strong> " << htmlText(cell.error) << "</td>";
    }
    out << "<td class=\"sheet\">";
    const bool hasSheet = reportHasFile(folder, cell.sheet);
    const bool hasThumbnail = reportHasFile(folder, cell.thumbnail);
    const std::string alt = "contact sheet of " + cell.input + ", " + cell.method;
    if (hasSheet) out << "<a href=\"" << htmlText(htmlUrlPath(cell.sheet)) << "\">";
    if (hasThumbnail) {
      out << "<img src=\"" << htmlText(htmlUrlPath(cell.thumbnail)) << "\" alt=\"" << htmlText(alt)
          << "\" loading=\"lazy\">";
    } else if (hasSheet) {
      out << "sheet";
    }
    if (hasSheet) out << "</a>";
    out << "</td>";
    for (const StudyMetricColumn& column : results.columns) {
      const auto found = cell.metrics.find(column.key);
      out << htmlNumberCell(found == cell.metrics.end() ? NAN : found->second);
    }
    out << htmlNumberCell(cell.seconds) << "<td>" << (cell.cached ? "cached" : "");
    out << "</td><td>";
    if (reportHasFile(folder, cell.output)) {
      std::string extension = std::filesystem::path(cell.output).extension().string();
      if (!extension.empty()) extension.erase(0, 1);
      std::transform(extension.begin(), extension.end(), extension.begin(),
                     [](unsigned char c) { return std::toupper(c); });
      out << "<a href=\"" << htmlText(htmlUrlPath(cell.output)) << "\">"
          << htmlText(extension.empty() ? "file" : extension) << "</a>";
    }
    out << "</td></tr>\n";
  }
  out << "</tbody>\n</table>\n</section>\n";
}

// The charts' specs and datasets for report.js, as JSON in a data block ('<' escaped so no tag can end it).
std::string chartPayload(const nlohmann::json& datasets, const std::vector<StudyReportChart>& charts) {
  nlohmann::json list = nlohmann::json::array();
  for (const StudyReportChart& chart : charts) list.push_back({{"id", chart.id}, {"spec", chart.spec}});
  const nlohmann::json payload = {{"datasets", datasets}, {"charts", std::move(list)}};
  std::string text = payload.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace);
  std::string out;
  out.reserve(text.size());
  for (const char c : text) out += c == '<' ? std::string("\\u003c") : std::string(1, c);
  return out;
}

}  // namespace

std::string studyReportHtml(const StudyResults& results, const std::vector<StudyReportScript>& scripts,
                            const std::string& folder) {
  const nlohmann::json datasets = studyReportDatasets(results);
  const std::vector<StudyReportChart> charts = studyReportCharts(results, datasets);
  const std::string title = results.info.name.empty() ? "Study" : results.info.name;
  std::ostringstream out;
  out << "<!doctype html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n"
      << "<meta name=\"viewport\" content=\"width=device-width, initial-scale=1\">\n"
      << "<meta name=\"generator\" content=\"RigForge " << htmlText(results.info.rigforgeVersion) << "\">\n"
      << "<title>" << htmlText(title) << " · RigForge study</title>\n"
      << "<style>\n"
      << escapeRawText(reportAsset("report.css")) << "</style>\n";
  for (const StudyReportScript& script : scripts) {
    out << "<script data-package=\"" << htmlText(script.package + "@" + script.version) << "\">\n"
        << escapeRawText(script.text) << "\n</script>\n";
  }
  out << "</head>\n<body>\n<main>\n";
  writeHtmlHeader(out, results, scripts);
  writeHtmlSummary(out, results);
  writeHtmlCharts(out, charts);
  writeHtmlCells(out, results, folder);
  out << "</main>\n<pre id=\"report-status\" hidden></pre>\n"
      << "<script type=\"application/json\" id=\"report-charts\">" << chartPayload(datasets, charts)
      << "</script>\n<script>\n"
      << escapeRawText(reportAsset("report.js")) << "</script>\n</body>\n</html>\n";
  return out.str();
}

}  // namespace rigforge
