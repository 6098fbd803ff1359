#include "rigforge/batch/batch_run.hpp"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <filesystem>
#include <mutex>
#include <thread>

#include "batch_job_key.hpp"
#include "batch_job_work.hpp"
#include "batch_log.hpp"
#include "rigforge/document/atomic_file.hpp"

namespace rigforge {
namespace {

using batch::BatchLogWriter;
using batch::RetargetTargets;

// The run's shared state: counts, the log and the progress callback, under one lock.
class RunBook {
 public:
  RunBook(const BatchPlan& plan, const BatchRunOptions& options, BatchLogWriter& log, int total)
      : plan_(plan), options_(options), log_(log), started_(std::chrono::steady_clock::now()) {
    progress_.total = total;
  }

  // Logs and counts a finished job and tells the progress callback, which may cancel the run.
  void finished(const BatchJobResult& result) {
    const BatchJob& job = plan_.jobs[static_cast<size_t>(result.job)];
    nlohmann::json line = {
        {"job", job.index},
        {"name", job.name},
        {"group", plan_.manifest.groups[static_cast<size_t>(job.group)].name},
        {"kind", toString(job.kind)},
        {"stage", job.stage},
        {"state", toString(result.state)},
        {"key", result.hash},
        {"inputs",
         job.character.empty() ? nlohmann::json{job.input} : nlohmann::json{job.input, job.character}},
        {"outputs", job.report.empty() ? nlohmann::json{job.output} : nlohmann::json{job.output, job.report}},
        {"seconds", result.seconds},
        {"shard", options_.shard.toString()},
        {"host", batch::hostName()},
        {"finished", batch::utcTimestamp()}};
    if (!job.clip.empty()) line["clip"] = job.clip;
    if (!result.metrics.is_null()) line["metrics"] = result.metrics;
    if (!result.warnings.empty()) line["warnings"] = result.warnings;
    if (!result.error.empty()) line["error"] = result.error;
    log_.append(line);
    const std::lock_guard lock(mutex_);
    if (result.state == BatchJobState::kDone) ++progress_.done;
    if (result.state == BatchJobState::kSkipped) ++progress_.skipped;
    if (result.state == BatchJobState::kFailed) ++progress_.failed;
    progress_.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - started_).count();
    const int ran = progress_.done + progress_.failed;
    if (ran > 0 && progress_.seconds > 0.0) {
      progress_.jobsPerSecond = ran / progress_.seconds;
      const int remaining = progress_.total - ran - progress_.skipped;
      progress_.etaSeconds = remaining / progress_.jobsPerSecond;
    }
    if (options_.progress && !options_.progress(progress_, result)) cancelled_ = true;
  }

  bool cancelled() const { return cancelled_; }

  double seconds() const {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - started_).count();
  }

 private:
  const BatchPlan& plan_;
  const BatchRunOptions& options_;
  BatchLogWriter& log_;
  std::chrono::steady_clock::time_point started_;
  std::mutex mutex_;
  BatchProgress progress_;
  std::atomic<bool> cancelled_{false};
};

// Why a job cannot run yet: a dependency whose output is missing.
std::string missingDependency(const BatchPlan& plan, const BatchJob& job) {
  for (const int dependency : job.dependsOn) {
    const BatchJob& made = plan.jobs[static_cast<size_t>(dependency)];
    std::error_code ec;
    if (!std::filesystem::is_regular_file(made.output, ec))
      return made.output + ": expected the output of '" + made.name + "' (stage " +
             std::to_string(made.stage) + "), found none: that job failed or has not run yet";
  }
  return {};
}

BatchJobResult runOne(const BatchPlan& plan, const BatchJob& job, bool force, FileHashes& hashes,
                      RetargetTargets& targets) {
  BatchJobResult result;
  result.job = job.index;
  if (std::string missing = missingDependency(plan, job); !missing.empty()) {
    result.error = std::move(missing);
    return result;
  }
  Result<std::string> key = batch::jobKey(plan, job, hashes);
  if (!key) {
    result.error = key.error().toString();
    return result;
  }
  result.hash = *key;
  if (!force && batch::upToDate(job, result.hash)) {
    result.state = BatchJobState::kSkipped;
    return result;
  }
  std::error_code ec;
  std::filesystem::create_directories(std::filesystem::path(job.output).parent_path(), ec);
  if (ec) {
    result.error = job.output + ": expected a folder that can be made for the output, found: " + ec.message();
    return result;
  }
  for (const std::string& output : {job.output, job.report, batchJobRecordPath(job)}) {
    if (!output.empty()) removeAbandonedTemporaries(output);
  }
  batch::runJobWork(plan, job, targets, result);
  if (result.state == BatchJobState::kDone) {
    if (Status status = batch::writeJobRecord(job, result.hash); !status) {
      result.state = BatchJobState::kFailed;
      result.error = status.error().toString();
    }
  }
  return result;
}

}  // namespace

const char* toString(BatchJobState state) {
  switch (state) {
    case BatchJobState::kDone:
      return "done";
    case BatchJobState::kSkipped:
      return "up-to-date";
    case BatchJobState::kFailed:
      return "failed";
  }
  return "failed";
}

std::string defaultBatchLogPath(const BatchPlan& plan, const BatchShard& shard, int stage) {
  const std::filesystem::path state(plan.manifest.state);
  if (shard.count <= 1 && stage < 0) return (state / "log.jsonl").string();
  const std::string name = "stage-" + (stage < 0 ? std::string("all") : std::to_string(stage)) + "-shard-" +
                           std::to_string(shard.index) + "-of-" + std::to_string(shard.count) + ".jsonl";
  return (state / "logs" / name).string();
}

std::string batchJobRecordPath(const BatchJob& job) { return job.output + ".job.json"; }

Result<BatchRunSummary> runBatch(const BatchPlan& plan, const BatchRunOptions& options) {
  BatchRunSummary summary;
  summary.log = options.log.empty() ? defaultBatchLogPath(plan, options.shard, options.stage) : options.log;
  BatchLogWriter log;
  if (Status status = log.open(summary.log); !status) return status.error();

  std::vector<std::vector<int>> stages;
  int total = 0;
  for (int stage = 0; stage < plan.stages; ++stage) {
    if (options.stage >= 0 && stage != options.stage) continue;
    stages.push_back(shardJobs(plan, stage, options.shard));
    total += static_cast<int>(stages.back().size());
  }
  RunBook book(plan, options, log, total);
  FileHashes hashes;
  std::vector<BatchJobResult> results(plan.jobs.size());
  std::vector<char> looked(plan.jobs.size(), 0);  // char: workers set entries concurrently
  const unsigned cores = std::max(1u, std::thread::hardware_concurrency());
  for (const std::vector<int>& jobs : stages) {
    if (book.cancelled()) break;
    RetargetTargets targets;
    for (const int job : jobs) targets.expect(plan.jobs[static_cast<size_t>(job)]);
    std::atomic<size_t> next{0};
    const auto work = [&] {
      for (size_t i = next++; i < jobs.size() && !book.cancelled(); i = next++) {
        const BatchJob& job = plan.jobs[static_cast<size_t>(jobs[i])];
        BatchJobResult result = runOne(plan, job, options.force, hashes, targets);
        targets.release(job);
        book.finished(result);
        results[static_cast<size_t>(job.index)] = std::move(result);
        looked[static_cast<size_t>(job.index)] = 1;
      }
    };
    const size_t workers =
        std::min(jobs.size(), static_cast<size_t>(options.jobs > 0 ? options.jobs : cores));
    std::vector<std::thread> threads;
    for (size_t w = 1; w < workers; ++w) threads.emplace_back(work);
    work();
    for (std::thread& thread : threads) thread.join();
  }
  if (book.cancelled()) return cancelledError("running the batch");
  for (size_t job = 0; job < results.size(); ++job) {
    if (!looked[job]) continue;
    BatchJobResult& result = results[job];
    if (result.state == BatchJobState::kDone) ++summary.done;
    if (result.state == BatchJobState::kSkipped) ++summary.skipped;
    if (result.state == BatchJobState::kFailed) ++summary.failed;
    summary.results.push_back(std::move(result));
  }
  summary.seconds = book.seconds();
  return summary;
}

}  // namespace rigforge
