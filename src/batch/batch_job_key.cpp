#include "batch_job_key.hpp"

#include <filesystem>
#include <nlohmann/json.hpp>

#include "batch_log.hpp"
#include "rigforge/batch/batch_run.hpp"
#include "rigforge/document/atomic_file.hpp"

namespace rigforge::batch {

Result<std::string> jobKey(const BatchPlan& plan, const BatchJob& job, FileHashes& hashes) {
  const BatchGroup& group = plan.manifest.groups[static_cast<size_t>(job.group)];
  nlohmann::json key = {{"rigforge", RIGFORGE_VERSION},
                        {"kind", toString(job.kind)},
                        {"options", group.canonical},
                        {"clip", job.clip},
                        {"format", std::filesystem::path(job.output).extension().string()},
                        {"report", !job.report.empty()}};
  nlohmann::json inputs = nlohmann::json::array();
  for (const std::string& input : {job.input, job.character}) {
    if (input.empty()) continue;
    Result<std::string> hash = hashes.of(input);
    if (!hash) return hash.error();
    inputs.push_back(*hash);
  }
  key["inputs"] = inputs;
  nlohmann::json files = nlohmann::json::array();
  for (const std::string& file : group.optionFiles) {
    Result<std::string> hash = hashes.of(file);
    if (!hash) return hash.error();
    files.push_back(*hash);
  }
  key["optionFiles"] = files;
  return fnv1aHex(key.dump());
}

std::string recordedKey(const BatchJob& job) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(job.output, ec)) return {};
  if (!job.report.empty() && !std::filesystem::is_regular_file(job.report, ec)) return {};
  Result<std::string> text = readFileText(batchJobRecordPath(job));
  if (!text) return {};
  const nlohmann::json record = nlohmann::json::parse(*text, nullptr, false);
  if (!record.is_object() || !record.contains("key") || !record["key"].is_string()) return {};
  return record["key"].get<std::string>();
}

bool upToDate(const BatchJob& job, const std::string& key) { return !key.empty() && recordedKey(job) == key; }

Status writeJobRecord(const BatchJob& job, const std::string& key) {
  nlohmann::json record = {{"rigforge", "batch-job"}, {"version", 1},       {"key", key},
                           {"job", job.name},         {"input", job.input}, {"finished", utcTimestamp()}};
  if (!job.character.empty()) record["character"] = job.character;
  if (!job.clip.empty()) record["clip"] = job.clip;
  return writeFileAtomically(batchJobRecordPath(job), record.dump(2) + "\n");
}

}  // namespace rigforge::batch
