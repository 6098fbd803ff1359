#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <iomanip>
#include <iostream>
#include <memory>
#include <sstream>

#include "rigforge/batch/batch_plan.hpp"
#include "rigforge/batch/batch_run.hpp"
#include "rigforge/batch/batch_slurm.hpp"
#include "rigforge/batch/batch_status.hpp"
#include "verbs.hpp"

namespace rigforge::cli {

namespace {

struct BatchVerbOptions {
  std::string manifest;
  int jobs = 0;
  bool force = false;
  std::string shard;
  int stage = -1;
  std::string log;
  std::string models;
  bool status = false;
  bool dryRun = false;
  bool slurm = false;
  int array = 0;
  int cpusPerTask = 1;
  std::string partition;
  std::string time;
};

std::string clockText(double seconds) {
  const long long whole = static_cast<long long>(seconds + 0.5);
  char text[32];
  std::snprintf(text, sizeof text, "%lld:%02lld:%02lld", whole / 3600, whole / 60 % 60, whole % 60);
  return text;
}

// The progress line: redrawn in place on a terminal, a plain line every 10 s (and for each failure) in a log
// such as a Slurm task's output.
class BatchProgressPrinter {
 public:
  BatchProgressPrinter() : terminal_(::isatty(STDERR_FILENO) == 1) {}
  ~BatchProgressPrinter() {
    if (drawn_) std::fprintf(stderr, "\r\033[K");
  }

  void operator()(const BatchProgress& progress, const BatchJobResult& result, const BatchPlan& plan) {
    if (result.state == BatchJobState::kFailed) {
      if (drawn_) std::fprintf(stderr, "\r\033[K");
      std::fprintf(stderr, "rigforge: failed: %s: %s\n",
                   plan.jobs[static_cast<size_t>(result.job)].name.c_str(), result.error.c_str());
    }
    const int finished = progress.done + progress.skipped + progress.failed;
    const bool last = finished == progress.total;
    const double interval = terminal_ ? 0.2 : 10.0;
    if (!last && progress.seconds - shownAt_ < interval) return;
    shownAt_ = progress.seconds;
    std::ostringstream line;
    line << "rigforge: batch " << finished << "/" << progress.total << " (" << progress.done << " done, "
         << progress.skipped << " up to date, " << progress.failed << " failed), "
         << progress.total - finished << " left, " << std::fixed << std::setprecision(2)
         << progress.jobsPerSecond << " jobs/s";
    if (progress.etaSeconds >= 0.0 && !last) line << ", ETA " << clockText(progress.etaSeconds);
    if (terminal_) {
      std::fprintf(stderr, "\r%s\033[K", line.str().c_str());
      drawn_ = !last;
      if (last) std::fprintf(stderr, "\n");
    } else {
      std::fprintf(stderr, "%s\n", line.str().c_str());
    }
    std::fflush(stderr);
  }

 private:
  bool terminal_;
  bool drawn_ = false;
  double shownAt_ = -1e9;
};

Status printStatus(const BatchPlan& plan) {
  Result<BatchStatusReport> report = batchStatus(plan);
  if (!report) return report.error();
  std::cout << plan.manifest.name << ": " << plan.jobs.size() << " jobs in " << plan.stages << " stage"
            << (plan.stages == 1 ? "" : "s") << ": " << report->done << " done, " << report->failed
            << " failed, " << report->stale << " stale, " << report->missing << " missing ("
            << report->logLines << " log lines in " << plan.manifest.state << ")\n";
  int listed = 0;
  for (const BatchJobReport& job : report->jobs) {
    if (job.status != BatchJobStatus::kFailed || listed++ >= 20) continue;
    std::cout << "  failed: " << plan.jobs[static_cast<size_t>(job.job)].name << ": " << job.error << "\n";
  }
  if (listed > 20) std::cout << "  … and " << listed - 20 << " more failed\n";
  for (const std::string& line : slurmQueueSummary(plan)) std::cout << "  " << line << "\n";
  if (!report->complete())
    std::cout << "run `rigforge batch " << plan.manifest.file
              << "` (or with --slurm) again to make what is not done\n";
  return {};
}

Status submit(const BatchPlan& plan, const BatchVerbOptions& options) {
  Result<BatchStatusReport> status = batchStatus(plan);
  if (!status) return status.error();
  SlurmSubmitOptions submit;
  std::error_code ec;
  submit.rigforge = std::filesystem::read_symlink("/proc/self/exe", ec).string();
  if (ec)
    return makeError(ErrorCode::kIo,
                     "expected to find the rigforge executable's path, found: " + ec.message());
  submit.manifest = std::filesystem::absolute(options.manifest).lexically_normal().string();
  submit.models = plan.manifest.paths.models;
  submit.array = options.array;
  submit.cpusPerTask = options.cpusPerTask;
  submit.partition = options.partition;
  submit.time = options.time;
  submit.force = options.force;
  Result<SlurmSubmission> submission = submitBatchToSlurm(plan, *status, submit);
  if (!submission) return submission.error();
  if (submission->arrays.empty()) {
    std::cout << plan.manifest.name << ": every one of the " << plan.jobs.size()
              << " jobs is done; nothing submitted\n";
    return {};
  }
  for (const SlurmArray& array : submission->arrays) {
    std::cout << "submitted stage " << array.stage << " as Slurm job " << array.jobId << ": " << array.tasks
              << " tasks over " << array.jobs << " jobs (" << array.pending << " not done), script "
              << array.script << "\n";
  }
  std::cout << "follow it with `squeue -j " << submission->arrays.back().jobId << "` and `rigforge batch "
            << options.manifest << " --status`; task output goes to " << plan.manifest.state << "/slurm/\n";
  return {};
}

Status runBatchVerb(const BatchVerbOptions& options) {
  BatchPaths paths;
  paths.models = modelsFolder(options.models);
  Result<BatchPlan> plan = loadBatch(options.manifest, paths);
  if (!plan) return plan.error();
  if (options.stage >= plan->stages)
    return makeError(ErrorCode::kUsage, "--stage: expected a stage below " + std::to_string(plan->stages) +
                                            ", found " + std::to_string(options.stage));
  if (options.status) return printStatus(*plan);
  if (options.slurm) return submit(*plan, options);
  BatchRunOptions run;
  run.jobs = options.jobs;
  run.force = options.force;
  run.stage = options.stage;
  run.log = options.log;
  if (!options.shard.empty()) {
    Result<BatchShard> shard = parseBatchShard(options.shard);
    if (!shard) return shard.error();
    run.shard = *shard;
  } else if (const std::optional<BatchShard> task = slurmArrayShard()) {
    run.shard = *task;
  }
  if (options.dryRun) {
    for (int stage = 0; stage < plan->stages; ++stage) {
      if (options.stage >= 0 && stage != options.stage) continue;
      for (const int job : shardJobs(*plan, stage, run.shard)) {
        const BatchJob& planned = plan->jobs[static_cast<size_t>(job)];
        std::cout << "stage " << stage << ": " << planned.name << " -> " << planned.output << "\n";
      }
    }
    return {};
  }
  auto printer = std::make_shared<BatchProgressPrinter>();
  const BatchPlan& planned = *plan;
  run.progress = [printer, &planned](const BatchProgress& progress, const BatchJobResult& result) {
    (*printer)(progress, result, planned);
    return true;
  };
  Result<BatchRunSummary> summary = runBatch(*plan, run);
  printer.reset();
  if (!summary) return summary.error();
  std::cout << plan->manifest.name << " (shard " << run.shard.toString() << "): " << summary->results.size()
            << " jobs: " << summary->done << " done, " << summary->skipped << " up to date, "
            << summary->failed << " failed in " << std::fixed << std::setprecision(1) << summary->seconds
            << " s; log " << summary->log << "\n";
  if (summary->failed > 0) {
    return makeError(ErrorCode::kInvalidData,
                     std::to_string(summary->failed) + " of " + std::to_string(summary->results.size()) +
                         " jobs failed (each is named above and in the log)",
                     summary->log);
  }
  return {};
}

}  // namespace

VerbAction addBatchVerb(CLI::App& app) {
  auto options = std::make_shared<BatchVerbOptions>();
  app.add_option("manifest", options->manifest, "Batch manifest (JSON, kind \"batch\"): the jobs to run")
      ->required();
  app.add_option("--jobs", options->jobs, "Jobs at once (default: one per core)")->type_name("N");
  app.add_flag("--force", options->force, "Redo every job, even those whose outputs are up to date");
  app.add_option("--shard", options->shard,
                 "Run only share I of N of each stage (0-based; under a Slurm array, taken from "
                 "SLURM_ARRAY_TASK_ID and SLURM_ARRAY_TASK_COUNT)")
      ->type_name("I/N");
  app.add_option("--stage", options->stage,
                 "Run only this stage (jobs that use other jobs' outputs come later)")
      ->type_name("S");
  app.add_option("--log", options->log, "JSON-lines log to append to (default: in the batch's state folder)")
      ->type_name("FILE");
  app.add_option("--models", options->models,
                 "Folder {models} stands for (default: Debian's assimp-testmodels)")
      ->type_name("DIR");
  app.add_flag("--status", options->status, "Say what is done, failed, stale and missing; run nothing");
  app.add_flag("--dry-run", options->dryRun, "List the jobs this run would look at; run nothing");
  app.add_flag("--slurm", options->slurm,
               "Submit the batch to Slurm: one job array per stage (sbatch), then return");
  app.add_option("--array", options->array, "With --slurm: tasks per array (default: one per job, up to 100)")
      ->type_name("N");
  app.add_option("--cpus-per-task", options->cpusPerTask, "With --slurm: cores of each task (default 1)")
      ->type_name("C");
  app.add_option("--partition", options->partition, "With --slurm: the partition")->type_name("P");
  app.add_option("--time", options->time, "With --slurm: time limit per task (e.g. 1:00:00)")->type_name("T");
  return [options] { return runBatchVerb(*options); };
}

}  // namespace rigforge::cli
