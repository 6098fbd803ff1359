#pragma once

#include <nlohmann/json.hpp>
#include <string>

#include "rigforge/core/result.hpp"
#include "rigforge/study/study_results.hpp"

namespace rigforge {

// Where the report writer finds the charting scripts it inlines into index.html: the npm packages vega (5),
// vega-lite (5) and vega-embed (6), as installed by scripts/setup.sh into build/tools/node_modules.
struct StudyReportOptions {
  std::string scriptsDir;  // folder holding vega/, vega-lite/, vega-embed/; empty: $RIGFORGE_REPORT_SCRIPTS,
                           // else the build's default (build/tools/node_modules of the source tree)
};

// The scripts folder the options resolve to (the same rule as the field comment above).
std::string studyReportScriptsDir(const StudyReportOptions& options);

// Checks that the three scripts are there, readable and of the expected major versions. Errors (kIo for a
// missing file, kUnsupported for another major version) name the folder and say to run scripts/setup.sh.
// The study verb calls it before running any cell, so a run never ends without its report.
Status checkStudyReportScripts(const StudyReportOptions& options);

// Writes the report folder: index.html (self-contained: the scripts, its style and code inlined; images are
// relative links to the cells' PNGs that exist in `folder`), results.csv (one row per cell) and results.json
// (everything in `results`, read back by loadStudyResults). Each file is written atomically; when the scripts
// are missing nothing is written. `primaryMetric` and `timeMetric`, when set, must be keys of `columns`.
Status writeStudyReport(const StudyResults& results, const std::string& folder,
                        const StudyReportOptions& options);

// The JSON forms of results.json ("study-results" document, version 1) and of one cell (the runner's cache
// entry). The readers report the first problem with its JSON path; a non-finite figure is written as null and
// read back as NaN.
nlohmann::json toJson(const StudyCellResult& cell);
Result<StudyCellResult> cellResultFromJson(const nlohmann::json& json, const std::string& file = {});
nlohmann::json toJson(const StudyResults& results);
Result<StudyResults> studyResultsFromJson(const nlohmann::json& json, const std::string& file = {});
// Reads a results.json written by writeStudyReport (checks the document kind and version).
Result<StudyResults> loadStudyResults(const std::string& path);

}  // namespace rigforge
