#include "rigforge/batch/batch_status.hpp"

#include <filesystem>
#include <map>

#include "batch_job_key.hpp"
#include "batch_log.hpp"

namespace rigforge {

const char* toString(BatchJobStatus status) {
  switch (status) {
    case BatchJobStatus::kDone:
      return "done";
    case BatchJobStatus::kStale:
      return "stale";
    case BatchJobStatus::kFailed:
      return "failed";
    case BatchJobStatus::kMissing:
      return "missing";
  }
  return "missing";
}

Result<BatchStatusReport> batchStatus(const BatchPlan& plan) {
  if (plan.jobs.empty())
    return makeError(ErrorCode::kUsage, "expected a batch with jobs, found none", plan.manifest.file);
  BatchStatusReport report;
  const std::vector<nlohmann::json> lines = batch::readBatchLogs(plan.manifest.state);
  report.logLines = static_cast<int>(lines.size());
  std::map<std::string, const nlohmann::json*> latest;  // job name → its latest line
  for (const nlohmann::json& line : lines) {
    if (line.contains("name") && line["name"].is_string()) latest[line["name"].get<std::string>()] = &line;
  }
  FileHashes hashes;
  for (const BatchJob& job : plan.jobs) {
    BatchJobReport entry;
    entry.job = job.index;
    Result<std::string> key = batch::jobKey(plan, job, hashes);
    const std::string current = key ? *key : std::string();
    const auto logged = latest.find(job.name);
    if (logged != latest.end()) entry.finished = logged->second->value("finished", "");
    std::error_code ec;
    if (batch::upToDate(job, current)) {
      entry.status = BatchJobStatus::kDone;
    } else if (logged != latest.end() && logged->second->value("state", "") == "failed" &&
               logged->second->value("key", "") == current) {
      entry.status = BatchJobStatus::kFailed;
      entry.error = logged->second->value("error", "");
    } else if (std::filesystem::is_regular_file(job.output, ec)) {
      entry.status = BatchJobStatus::kStale;
    }
    switch (entry.status) {
      case BatchJobStatus::kDone:
        ++report.done;
        break;
      case BatchJobStatus::kStale:
        ++report.stale;
        break;
      case BatchJobStatus::kFailed:
        ++report.failed;
        break;
      case BatchJobStatus::kMissing:
        ++report.missing;
        break;
    }
    report.jobs.push_back(std::move(entry));
  }
  return report;
}

}  // namespace rigforge
