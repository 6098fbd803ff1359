#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "rigforge/core/result.hpp"
#include "rigforge/study/study_report.hpp"

namespace rigforge {

// One charting script read from the scripts folder, ready to inline into index.html.
struct StudyReportScript {
  std::string package;  // npm package name: "vega", "vega-lite", "vega-embed"
  std::string version;  // from its package.json, e.g. "5.33.1"
  std::string text;     // the minified browser build, without its source-map comment
};

// Reads the three scripts (in load order: vega, vega-lite, vega-embed) from the options' folder.
Result<std::vector<StudyReportScript>> readStudyReportScripts(const StudyReportOptions& options);

// One chart of the page: the id of its div, a heading, a caption and its Vega-Lite spec, whose data are named
// datasets (see studyReportDatasets) that the page's script supplies when it embeds the chart.
struct StudyReportChart {
  std::string id;       // e.g. "chart-scatter"
  std::string title;    // heading above the chart
  std::string caption;  // one sentence under it
  nlohmann::json spec;  // Vega-Lite spec
};

// The ok cells as the charts' datasets: "scatter" (time and primary metric per cell), "metrics" (one row per
// cell and column) and "curves" (one entry per curve with its samples as arrays "t" and "value", thinned to a
// bounded count and rounded to 4 significant digits; report.js expands it into one row per sample).
nlohmann::json studyReportDatasets(const StudyResults& results);
// Charts: primary metric against time, per-frame curves per curve key, distributions per method; a chart
// whose dataset (`datasets`, from studyReportDatasets) is empty is left out.
std::vector<StudyReportChart> studyReportCharts(const StudyResults& results, const nlohmann::json& datasets);

// results.csv: a header row, then one row per cell (RFC 4180 quoting, CRLF line ends).
std::string studyResultsCsv(const StudyResults& results);

// index.html. `folder` is the report folder, where relative image and file links are checked to exist.
std::string studyReportHtml(const StudyResults& results, const std::vector<StudyReportScript>& scripts,
                            const std::string& folder);

// A figure with 3 significant digits for tables ("0.0123", "4.56", "789", "12346"), "–" when not finite.
std::string studyReportNumber(double value);
// The shortest text that reads back as exactly `value` ("0.1", "1e-07"); "" when not finite.
std::string studyExactNumber(double value);

}  // namespace rigforge
