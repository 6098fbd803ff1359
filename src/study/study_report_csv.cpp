// results.csv: one row per cell, every figure exact, for spreadsheets and pandas.
#include <sstream>

#include "study_report_parts.hpp"

namespace rigforge {

namespace {

// A field quoted as RFC 4180 asks: in double quotes, with quotes doubled, when it holds a comma, a quote or
// a line break (or starts or ends with a space, which some readers trim).
std::string csvField(const std::string& text) {
  const bool quote = text.find_first_of(",\"\r\n") != std::string::npos ||
                     (!text.empty() && (text.front() == ' ' || text.back() == ' '));
  if (!quote) return text;
  std::string out = "\"";
  for (const char c : text) {
    if (c == '"') out += '"';
    out += c;
  }
  return out + "\"";
}

void writeCsvRow(std::ostringstream& out, const std::vector<std::string>& fields) {
  for (size_t i = 0; i < fields.size(); ++i) out << (i ? "," : "") << csvField(fields[i]);
  out << "\r\n";
}

}  // namespace

std::string studyResultsCsv(const StudyResults& results) {
  std::ostringstream out;
  std::vector<std::string> header = {"id", "input", "motion", "character", "method",
                                     "ok", "error", "cached", "seconds"};
  for (const StudyMetricColumn& column : results.columns) header.push_back(column.key);
  writeCsvRow(out, header);
  for (const StudyCellResult& cell : results.cells) {
    std::vector<std::string> row = {cell.id,
                                    cell.input,
                                    cell.motion,
                                    cell.character,
                                    cell.method,
                                    cell.ok ? "true" : "false",
                                    cell.error,
                                    cell.cached ? "true" : "false",
                                    studyExactNumber(cell.seconds)};
    for (const StudyMetricColumn& column : results.columns) {
      const auto found = cell.metrics.find(column.key);
      row.push_back(found == cell.metrics.end() ? "" : studyExactNumber(found->second));
    }
    writeCsvRow(out, row);
  }
  return out.str();
}

}  // namespace rigforge
