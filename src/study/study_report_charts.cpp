// The report's charts as Vega-Lite specs, and the datasets they read (built from the ok cells only: a failed
// cell has no figures and shows in the tables with its error).
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <optional>
#include <set>

#include "study_report_parts.hpp"

namespace rigforge {

namespace {

using nlohmann::json;

constexpr size_t kMaxCurvePoints = 400;         // samples per curve drawn; longer curves are thinned evenly
constexpr size_t kCurveColumns = 4;             // facet panels per row of a per-frame chart
constexpr size_t kDistributionColumns = 4;      // facet panels per row of the distributions, at most
constexpr size_t kDistributionRowWidth = 1150;  // pixels a row of distribution panels may take

const StudyMetricColumn* chartColumn(const StudyResults& results, const std::string& key) {
  for (const StudyMetricColumn& column : results.columns)
    if (column.key == key) return &column;
  return nullptr;
}

std::string titleWithUnit(const std::string& label, const std::string& unit) {
  return unit.empty() ? label : label + " (" + unit + ")";
}

// Facet titles of the columns, made unique by their key when two columns share a label and unit.
std::vector<std::string> columnTitles(const StudyResults& results) {
  std::vector<std::string> titles;
  for (const StudyMetricColumn& column : results.columns)
    titles.push_back(titleWithUnit(column.label, column.unit));
  for (size_t i = 0; i < titles.size(); ++i) {
    if (std::count(titles.begin(), titles.end(), titles[i]) > 1) {
      for (size_t j = i + 1; j < titles.size(); ++j)
        if (titles[j] == titles[i]) titles[j] += " [" + results.columns[j].key + "]";
      titles[i] += " [" + results.columns[i].key + "]";
    }
  }
  return titles;
}

std::vector<std::string> inputsInOrder(const StudyResults& results) {
  std::vector<std::string> inputs;
  for (const StudyCellResult& cell : results.cells)
    if (cell.ok && std::find(inputs.begin(), inputs.end(), cell.input) == inputs.end())
      inputs.push_back(cell.input);
  return inputs;
}

// The curve keys of the ok cells in order of first appearance, each with the label and unit it first had.
std::vector<const StudyCurve*> curveKinds(const StudyResults& results) {
  std::vector<const StudyCurve*> kinds;
  for (const StudyCellResult& cell : results.cells) {
    if (!cell.ok) continue;
    for (const StudyCurve& curve : cell.curves) {
      const bool known = std::any_of(kinds.begin(), kinds.end(),
                                     [&](const StudyCurve* kind) { return kind->key == curve.key; });
      if (!known) kinds.push_back(&curve);
    }
  }
  return kinds;
}

std::optional<double> chartMetricOf(const StudyCellResult& cell, const std::string& key) {
  const auto found = cell.metrics.find(key);
  if (found == cell.metrics.end() || !std::isfinite(found->second)) return std::nullopt;
  return found->second;
}

// A figure rounded to 4 significant digits: plenty for a chart, and short in the page.
double chartFigure(double value) {
  char text[32];
  std::snprintf(text, sizeof(text), "%.4g", value);
  return std::strtod(text, nullptr);
}

// A logarithmic scale when the values are positive and span more than two decades, else linear from the data.
json scaleFor(const json& rows, const std::string& field) {
  double low = INFINITY, high = -INFINITY;
  for (const json& row : rows) {
    const double value = row.at(field).get<double>();
    low = std::min(low, value);
    high = std::max(high, value);
  }
  if (low > 0.0 && high / low > 100.0) return {{"type", "log"}};
  return {{"zero", false}};
}

// One colour per method: the ten-colour palette, or the twenty-colour one when more methods would repeat it.
json methodColor(const StudyResults& results, bool legend) {
  json scale = {{"domain", results.methods}};
  if (results.methods.size() > 10) scale["scheme"] = "tableau20";
  json color = {{"field", "method"}, {"type", "nominal"}, {"scale", scale}};
  color["legend"] = legend ? json{{"title", "method"}, {"orient", "right"}} : json(nullptr);
  return color;
}

// Looks shared by every chart: the page's system font, quiet grid and frame, the Tableau palette.
json chartConfig() {
  const std::string font =
      "system-ui, -apple-system, 'Segoe UI', Roboto, 'Helvetica Neue', Arial, sans-serif";
  return {
      {"font", font},
      {"view", {{"stroke", "#d0d4d9"}}},
      {"axis",
       {{"labelFontSize", 11}, {"titleFontSize", 11}, {"titleFontWeight", 600}, {"gridColor", "#eceef1"}}},
      {"legend", {{"labelFontSize", 11}, {"titleFontSize", 11}}},
      {"header", {{"labelFontSize", 11}, {"titleFontSize", 11}, {"labelFontWeight", 600}}},
      {"range", {{"category", {{"scheme", "tableau10"}}}}}};
}

json baseSpec(const std::string& dataset) {
  return {{"data", {{"name", dataset}}}, {"config", chartConfig()}, {"autosize", {{"type", "pad"}}}};
}

StudyReportChart scatterChart(const StudyResults& results, const json& rows) {
  const StudyMetricColumn& time = *chartColumn(results, results.timeMetric);
  const StudyMetricColumn& primary = *chartColumn(results, results.primaryMetric);
  const json x = {{"field", "time"},
                  {"type", "quantitative"},
                  {"title", titleWithUnit(time.label, time.unit)},
                  {"axis", {{"tickCount", 8}}},
                  {"scale", scaleFor(rows, "time")}};
  const json y = {{"field", "value"},
                  {"type", "quantitative"},
                  {"title", titleWithUnit(primary.label, primary.unit)},
                  {"scale", scaleFor(rows, "value")}};
  json cells = {
      {"mark", {{"type", "point"}, {"filled", true}, {"size", 55}, {"opacity", 0.7}}},
      {"encoding",
       {{"x", x},
        {"y", y},
        {"color", methodColor(results, true)},
        {"tooltip", json::array({{{"field", "input"}},
                                 {{"field", "method"}},
                                 {{"field", "time"}, {"title", time.label}, {"format", ".3g"}},
                                 {{"field", "value"}, {"title", primary.label}, {"format", ".3g"}}})}}}};
  json means = {
      {"transform",
       json::array({{{"aggregate", json::array({{{"op", "mean"}, {"field", "time"}, {"as", "time"}},
                                                {{"op", "mean"}, {"field", "value"}, {"as", "value"}}})},
                     {"groupby", json::array({"method"})}}})},
      {"mark",
       {{"type", "point"},
        {"shape", "diamond"},
        {"filled", true},
        {"size", 230},
        {"stroke", "#1f2328"},
        {"strokeWidth", 1.2},
        {"opacity", 1}}},
      {"encoding",
       {{"x", x},
        {"y", y},
        {"color", methodColor(results, true)},
        {"tooltip",
         json::array({{{"field", "method"}},
                      {{"field", "time"}, {"title", "mean " + time.label}, {"format", ".3g"}},
                      {{"field", "value"}, {"title", "mean " + primary.label}, {"format", ".3g"}}})}}}};
  json spec = baseSpec("scatter");
  spec["width"] = 560;
  spec["height"] = 340;
  spec["layer"] = json::array({std::move(cells), std::move(means)});
  return {
      "chart-scatter", titleWithUnit(primary.label, primary.unit) + " against " + time.label,
      "One point per cell that ran; diamonds are the means per method. Down and to the left is better when "
      "both are costs.",
      std::move(spec)};
}

StudyReportChart curveChart(const StudyResults& results, const StudyCurve& kind, size_t index,
                            const std::vector<std::string>& inputs) {
  // Small panels take the unit alone as their axis title (the heading names the figure).
  const std::string valueTitle =
      inputs.size() <= 1 || kind.unit.empty() ? titleWithUnit(kind.label, kind.unit) : kind.unit;
  const json line = {
      {"mark", {{"type", "line"}, {"strokeWidth", 1.3}, {"clip", true}}},
      {"encoding",
       {{"x", {{"field", "t"}, {"type", "quantitative"}, {"title", "clip time (s)"}}},
        {"y", {{"field", "value"}, {"type", "quantitative"}, {"title", valueTitle}}},
        {"color", methodColor(results, true)},
        {"tooltip", json::array({{{"field", "method"}},
                                 {{"field", "t"}, {"title", "time (s)"}, {"format", ".3g"}},
                                 {{"field", "value"}, {"title", kind.label}, {"format", ".3g"}}})}}}};
  json spec = baseSpec("curves");
  spec["transform"] = json::array({{{"filter", {{"field", "key"}, {"equal", kind.key}}}}});
  if (inputs.size() <= 1) {
    spec.update(line);
    spec["width"] = 560;
    spec["height"] = 220;
  } else {
    json panel = line;
    panel["width"] = 250;
    panel["height"] = 130;
    spec["facet"] = {{"field", "input"}, {"type", "nominal"}, {"title", nullptr}, {"sort", inputs}};
    spec["columns"] = std::min(kCurveColumns, inputs.size());
    spec["spec"] = std::move(panel);
  }
  return {"chart-curve-" + std::to_string(index + 1), titleWithUnit(kind.label, kind.unit) + " per frame",
          inputs.size() <= 1 ? "One line per method." : "One panel per input, one line per method.",
          std::move(spec)};
}

StudyReportChart distributionChart(const StudyResults& results, const std::vector<std::string>& titleOrder) {
  const size_t panelWidth = std::clamp<size_t>(48 * results.methods.size(), 150, 320);
  const json x = {{"field", "method"},
                  {"type", "nominal"},
                  {"sort", results.methods},
                  {"title", nullptr},
                  {"axis", {{"labelAngle", -30}, {"labelLimit", 110}}}};
  const json y = {
      {"field", "value"}, {"type", "quantitative"}, {"title", nullptr}, {"scale", {{"zero", false}}}};
  // Whiskers from min to max: the 1.5 IQR rule's outlier layer is empty in most panels, and an empty layer
  // warns of an infinite extent under independent scales.
  const json boxes = {{"mark", {{"type", "boxplot"}, {"extent", "min-max"}, {"size", 18}, {"opacity", 0.85}}},
                      {"encoding", {{"x", x}, {"y", y}, {"color", methodColor(results, false)}}}};
  const json points = {
      {"mark", {{"type", "point"}, {"filled", true}, {"size", 16}, {"color", "#1f2328"}, {"opacity", 0.55}}},
      {"encoding",
       {{"x", x},
        {"y", y},
        {"tooltip", json::array({{{"field", "input"}},
                                 {{"field", "method"}},
                                 {{"field", "value"}, {"title", "value"}, {"format", ".3g"}}})}}}};
  const json panel = {{"width", panelWidth}, {"height", 150}, {"layer", json::array({boxes, points})}};
  json spec = baseSpec("metrics");
  spec["facet"] = {{"field", "column"}, {"type", "nominal"}, {"title", nullptr}, {"sort", titleOrder}};
  const size_t fitting = std::max<size_t>(1, kDistributionRowWidth / (panelWidth + 70));
  spec["columns"] = std::min({kDistributionColumns, fitting, titleOrder.size()});
  spec["spec"] = std::move(panel);
  spec["resolve"] = {{"scale", {{"y", "independent"}}}};
  return {
      "chart-distributions", "Distributions per method",
      "Box plots over the inputs of each figure (box: quartiles and median; whiskers: minimum to maximum); "
      "dots are the cells.",
      std::move(spec)};
}

}  // namespace

json studyReportDatasets(const StudyResults& results) {
  const std::vector<std::string> titles = columnTitles(results);
  json scatter = json::array(), metrics = json::array(), curves = json::array();
  for (const StudyCellResult& cell : results.cells) {
    if (!cell.ok) continue;
    const std::optional<double> time = chartMetricOf(cell, results.timeMetric);
    const std::optional<double> primary = chartMetricOf(cell, results.primaryMetric);
    if (time && primary) {
      scatter.push_back(
          {{"input", cell.input}, {"method", cell.method}, {"time", *time}, {"value", *primary}});
    }
    for (size_t c = 0; c < results.columns.size(); ++c) {
      if (const std::optional<double> value = chartMetricOf(cell, results.columns[c].key)) {
        metrics.push_back(
            {{"input", cell.input}, {"method", cell.method}, {"column", titles[c]}, {"value", *value}});
      }
    }
    for (const StudyCurve& curve : cell.curves) {
      const size_t count = std::min(curve.times.size(), curve.values.size());
      const size_t stride = std::max<size_t>(1, (count + kMaxCurvePoints - 1) / kMaxCurvePoints);
      json times = json::array(), values = json::array();
      for (size_t i = 0; i < count; i += stride) {
        if (!std::isfinite(curve.times[i]) || !std::isfinite(curve.values[i])) continue;
        times.push_back(chartFigure(curve.times[i]));
        values.push_back(chartFigure(curve.values[i]));
      }
      if (times.empty()) continue;
      curves.push_back({{"input", cell.input},
                        {"method", cell.method},
                        {"key", curve.key},
                        {"t", std::move(times)},
                        {"value", std::move(values)}});
    }
  }
  return {{"scatter", std::move(scatter)}, {"metrics", std::move(metrics)}, {"curves", std::move(curves)}};
}

std::vector<StudyReportChart> studyReportCharts(const StudyResults& results, const json& datasets) {
  std::vector<StudyReportChart> charts;
  if (chartColumn(results, results.primaryMetric) && chartColumn(results, results.timeMetric) &&
      !datasets["scatter"].empty()) {
    charts.push_back(scatterChart(results, datasets["scatter"]));
  }
  const std::vector<std::string> inputs = inputsInOrder(results);
  std::set<std::string> drawnCurves;  // keys with samples to draw
  for (const json& series : datasets["curves"]) drawnCurves.insert(series["key"].get<std::string>());
  size_t curveCharts = 0;
  for (const StudyCurve* kind : curveKinds(results))
    if (drawnCurves.count(kind->key)) charts.push_back(curveChart(results, *kind, curveCharts++, inputs));
  if (!datasets["metrics"].empty()) {
    // The primary metric's panel first, then the others in the tables' order; only figures that have values.
    const std::vector<std::string> titles = columnTitles(results);
    std::set<std::string> present;
    for (const json& row : datasets["metrics"]) present.insert(row["column"].get<std::string>());
    std::vector<std::string> order;
    for (size_t c = 0; c < results.columns.size(); ++c)
      if (results.columns[c].key == results.primaryMetric && present.count(titles[c]))
        order.push_back(titles[c]);
    for (size_t c = 0; c < results.columns.size(); ++c)
      if (results.columns[c].key != results.primaryMetric && present.count(titles[c]))
        order.push_back(titles[c]);
    charts.push_back(distributionChart(results, order));
  }
  return charts;
}

}  // namespace rigforge
