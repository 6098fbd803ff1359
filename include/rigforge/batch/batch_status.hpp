#pragma once

// What a batch has done so far, read from its outputs, their records and its logs: `rigforge batch --status`.

#include <string>
#include <vector>

#include "rigforge/batch/batch_plan.hpp"
#include "rigforge/core/result.hpp"

namespace rigforge {

enum class BatchJobStatus {
  kDone,     // its outputs were made from its inputs and options as they are now
  kStale,    // its output exists but was made from other inputs or options (or has no record)
  kFailed,   // its latest run failed on these inputs and options (the error says why)
  kMissing,  // never run, or killed before its output was written
};
const char* toString(BatchJobStatus status);

// One job's status.
struct BatchJobReport {
  int job = -1;
  BatchJobStatus status = BatchJobStatus::kMissing;
  std::string error;     // kFailed: the logged error
  std::string finished;  // when its latest logged run ended (UTC, ISO 8601); "" when never logged
};

// The whole batch's status.
struct BatchStatusReport {
  std::vector<BatchJobReport> jobs;  // one per plan job, in plan order
  int done = 0;
  int stale = 0;
  int failed = 0;
  int missing = 0;
  int logLines = 0;  // lines read from the logs

  // True when every job is done.
  bool complete() const { return done == static_cast<int>(jobs.size()); }
};

// Reads every output's record and the batch's logs (runBatch's, on one machine or from every Slurm task);
// hashes each input to tell done from stale. Fails only when the plan is empty.
Result<BatchStatusReport> batchStatus(const BatchPlan& plan);

}  // namespace rigforge
