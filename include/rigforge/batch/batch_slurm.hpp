#pragma once

// The same batch on a Slurm cluster: one job array per stage over the stage's shards, each task running
// `rigforge batch MANIFEST --stage S` on its share (the shard comes from SLURM_ARRAY_TASK_ID and
// SLURM_ARRAY_TASK_COUNT). Slurm schedules; RigForge only writes the scripts and calls sbatch.

#include <optional>
#include <string>
#include <vector>

#include "rigforge/batch/batch_plan.hpp"
#include "rigforge/batch/batch_status.hpp"
#include "rigforge/core/result.hpp"

namespace rigforge {

// How to submit.
struct SlurmSubmitOptions {
  std::string rigforge;           // absolute path of the rigforge executable the tasks run
  std::string manifest;           // the manifest's path (made absolute)
  std::string models;             // passed on as --models; empty: the default
  int array = 0;                  // tasks per stage; 0: one per job up to 100
  int cpusPerTask = 1;            // --cpus-per-task, and each task's --jobs
  std::string partition;          // --partition; empty: the cluster's default
  std::string time;               // --time limit per task ("1:00:00"); empty: the partition's default
  bool force = false;             // tasks redo every job of their share
  std::string sbatch = "sbatch";  // the submit command (a path, or looked up on PATH)
};

// One submitted array.
struct SlurmArray {
  int stage = 0;
  int tasks = 0;
  int jobs = 0;        // jobs of the stage
  int pending = 0;     // of those, not done when submitted
  std::string script;  // the sbatch script written
  std::string jobId;   // what sbatch printed (the array's job id)
};

// What was submitted; no arrays when every job was done already.
struct SlurmSubmission {
  std::vector<SlurmArray> arrays;
  std::string record;  // "<state>/slurm/submitted.json": the arrays, for --status
};

// The sbatch script of `stage` (text), as submitBatchToSlurm writes it.
std::string slurmScript(const BatchPlan& plan, int stage, int tasks, const SlurmSubmitOptions& options);

// Writes one script per stage that has jobs not done (`status`) into "<state>/slurm/", submits them in stage
// order with sbatch --parsable (each later array after the previous one ends: --dependency=afterany), and
// records the job ids. Errors: sbatch missing or failing (its stderr is in the message).
Result<SlurmSubmission> submitBatchToSlurm(const BatchPlan& plan, const BatchStatusReport& status,
                                           const SlurmSubmitOptions& options);

// The array tasks' shard of this process, from SLURM_ARRAY_TASK_ID, SLURM_ARRAY_TASK_MIN and
// SLURM_ARRAY_TASK_COUNT; nullopt outside a Slurm array task.
std::optional<BatchShard> slurmArrayShard();

// The arrays of the latest submission with each one's task states as squeue sees them
// ("stage 0: job 41, 4 tasks: 2 RUNNING, 2 PENDING" or "… no task in the queue"); empty when the batch was
// never submitted or squeue cannot run.
std::vector<std::string> slurmQueueSummary(const BatchPlan& plan);

}  // namespace rigforge
