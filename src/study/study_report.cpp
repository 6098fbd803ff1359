// writeStudyReport: checks the results, reads the scripts and writes the report folder's three files.
#include <filesystem>

#include "rigforge/document/atomic_file.hpp"
#include "study_report_parts.hpp"

namespace rigforge {

namespace {

bool reportHasColumn(const StudyResults& results, const std::string& key) {
  for (const StudyMetricColumn& column : results.columns)
    if (column.key == key) return true;
  return false;
}

Status checkReportResults(const StudyResults& results) {
  const std::pair<const char*, const std::string*> keys[] = {{"primaryMetric", &results.primaryMetric},
                                                             {"timeMetric", &results.timeMetric}};
  for (const auto& [name, key] : keys) {
    if (!key->empty() && !reportHasColumn(results, *key)) {
      return makeError(ErrorCode::kInvalidData, std::string("expected the study's ") + name +
                                                    " to be one of its columns, found \"" + *key + "\"");
    }
  }
  return {};
}

}  // namespace

Status writeStudyReport(const StudyResults& results, const std::string& folder,
                        const StudyReportOptions& options) {
  if (Status status = checkReportResults(results); !status) return status;
  Result<std::vector<StudyReportScript>> scripts = readStudyReportScripts(options);
  if (!scripts) return scripts.error();
  std::error_code ec;
  std::filesystem::create_directories(folder, ec);
  if (ec) return makeError(ErrorCode::kIo, "could not create the report folder: " + ec.message(), folder);
  const std::filesystem::path root(folder);
  // Compact (the curves are long arrays of numbers). Error texts can quote an external tool's output, so
  // bytes that are not UTF-8 are replaced rather than fatal.
  const std::string json =
      toJson(results).dump(-1, ' ', false, nlohmann::json::error_handler_t::replace) + "\n";
  if (Status status = writeFileAtomically((root / "results.json").string(), json); !status) return status;
  if (Status status = writeFileAtomically((root / "results.csv").string(), studyResultsCsv(results));
      !status) {
    return status;
  }
  return writeFileAtomically((root / "index.html").string(), studyReportHtml(results, *scripts, folder));
}

}  // namespace rigforge
