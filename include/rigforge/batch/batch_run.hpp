#pragma once

// Running a batch plan on all cores: skip what is up to date, run the rest, log every job, never stop on a
// failure.

#include <functional>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "rigforge/batch/batch_plan.hpp"
#include "rigforge/core/result.hpp"

namespace rigforge {

enum class BatchJobState {
  kDone,     // ran and wrote its outputs
  kSkipped,  // its outputs were made from the same inputs and options already
  kFailed,   // the error says why; its outputs are as they were
};
const char* toString(BatchJobState state);

// What one job did.
struct BatchJobResult {
  int job = -1;  // BatchPlan::jobs
  BatchJobState state = BatchJobState::kFailed;
  std::string hash;                   // the job's key (inputs' bytes, options, version); empty when unknown
  double seconds = 0.0;               // wall time of the job, seconds (0 when skipped)
  nlohmann::json metrics;             // rig: joints, humanoid confidence; retarget: the retarget metrics
  std::vector<std::string> warnings;  // the job's own (importer, rigger)
  std::string error;                  // failed: the message, with the file and place
};

// Counts while a batch runs, for a progress line.
struct BatchProgress {
  int total = 0;  // jobs this run looks at (its stages and shard)
  int done = 0;
  int skipped = 0;
  int failed = 0;
  double seconds = 0.0;      // since the run started
  double jobsPerSecond = 0;  // jobs run (not skipped) per second so far
  double etaSeconds = -1.0;  // remaining jobs at that rate; negative until a job has run
};

// Called once per finished job, from the worker that ran it, one call at a time. Returning false cancels the
// run: no further job starts, the jobs in flight finish (and are logged), and runBatch returns kCancelled.
using BatchProgressCallback = std::function<bool(const BatchProgress&, const BatchJobResult&)>;

// How to run.
struct BatchRunOptions {
  int jobs = 0;        // jobs at once; 0: one per core
  bool force = false;  // run every job even when its outputs are up to date
  BatchShard shard;    // this run's share of each stage
  int stage = -1;      // run only this stage (a Slurm array task); -1: every stage in order
  std::string log;     // the JSON-lines log; empty: defaultBatchLogPath
  BatchProgressCallback progress;
};

// The outcome of a run: one result per job it looked at, in plan order.
struct BatchRunSummary {
  std::vector<BatchJobResult> results;
  int done = 0;
  int skipped = 0;
  int failed = 0;
  double seconds = 0.0;
  std::string log;  // the log written
};

// Where a run's log goes: "<state>/log.jsonl" for a whole run, "<state>/logs/stage-S-shard-I-of-N.jsonl"
// for a shard or a stage (one file per Slurm task, so tasks never append to the same file).
std::string defaultBatchLogPath(const BatchPlan& plan, const BatchShard& shard, int stage);

// The file beside an output that records the job key it was made with ("<output>.job.json").
std::string batchJobRecordPath(const BatchJob& job);

// Runs the plan's jobs (options.stage, or every stage in order; within a stage options.shard's share) on a
// pool of options.jobs threads. A job is skipped when its output, its report and its record exist and the
// record's key equals the job's key now (unless options.force). A job runs by rigFile, retargetFile or
// convertFile (a retarget target is loaded once per run while jobs still need it); its output is written
// atomically and then its record, so a run killed at any point loses at most the jobs in flight. Every
// finished job appends one JSON line to the log (job, name, kind, stage, state, key, inputs, outputs,
// seconds, metrics, warnings, error, shard, host, time). A failed job (a bad input, a dependency that was not
// made, an exception) never stops the others. Errors: the log cannot be opened; the progress callback
// cancelled (kCancelled; what finished is in the log and the outputs).
Result<BatchRunSummary> runBatch(const BatchPlan& plan, const BatchRunOptions& options = {});

}  // namespace rigforge
