#include "rigforge/batch/batch_slurm.hpp"

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>

#include "batch_log.hpp"
#include "rigforge/document/atomic_file.hpp"
#include "rigforge/rig/subprocess.hpp"

namespace rigforge {
namespace {

constexpr int kDefaultMaxTasks = 100;

std::string shellQuoted(const std::string& text) {
  std::string quoted = "'";
  for (const char c : text) quoted += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return quoted + "'";
}

std::filesystem::path slurmFolder(const BatchPlan& plan) {
  return std::filesystem::path(plan.manifest.state) / "slurm";
}

// Runs a Slurm client with its stdout and stderr in files of the batch's Slurm folder; returns its stdout.
Result<std::string> runClient(const BatchPlan& plan, const std::vector<std::string>& arguments,
                              const std::string& name) {
  const std::filesystem::path folder = slurmFolder(plan);
  SubprocessSpec spec;
  spec.arguments = arguments;
  spec.timeoutSeconds = 120.0;
  spec.stdoutPath = (folder / (name + ".out")).string();
  spec.stderrPath = (folder / (name + ".err")).string();
  Result<SubprocessOutcome> outcome = runSubprocess(spec);
  if (!outcome) return outcome.error();
  Result<std::string> out = readFileText(spec.stdoutPath);
  Result<std::string> err = readFileText(spec.stderrPath);
  if (outcome->exitCode != 0 || outcome->timedOut) {
    return makeError(ErrorCode::kIo,
                     arguments.front() + " exited with status " + std::to_string(outcome->exitCode) +
                         (outcome->timedOut ? " (timed out)" : "") + stderrNote(err ? *err : "", 800),
                     plan.manifest.file);
  }
  return out ? *out : std::string();
}

std::string trimmed(std::string text) {
  while (!text.empty() && (text.back() == '\n' || text.back() == '\r' || text.back() == ' ')) text.pop_back();
  return text;
}

}  // namespace

std::string slurmScript(const BatchPlan& plan, int stage, int tasks, const SlurmSubmitOptions& options) {
  const std::filesystem::path folder = slurmFolder(plan);
  std::ostringstream script;
  script << "#!/bin/bash\n"
         << "#SBATCH --job-name="
         << "rigforge-" << plan.manifest.name << "-stage" << stage << "\n"
         << "#SBATCH --array=0-" << (tasks - 1) << "\n"
         << "#SBATCH --cpus-per-task=" << options.cpusPerTask << "\n"
         << "#SBATCH --output=" << (folder / ("stage-" + std::to_string(stage) + "-%A_%a.out")).string()
         << "\n";
  if (!options.partition.empty()) script << "#SBATCH --partition=" << options.partition << "\n";
  if (!options.time.empty()) script << "#SBATCH --time=" << options.time << "\n";
  script << "# Written by `rigforge batch --slurm`: task I of this array runs shard I of " << tasks
         << " of stage " << stage
         << "\n# (rigforge reads SLURM_ARRAY_TASK_ID and SLURM_ARRAY_TASK_COUNT itself).\n"
         << "exec " << shellQuoted(options.rigforge) << " batch " << shellQuoted(options.manifest)
         << " --stage " << stage << " --jobs \"${SLURM_CPUS_PER_TASK:-1}\"";
  if (!options.models.empty()) script << " --models " << shellQuoted(options.models);
  if (options.force) script << " --force";
  script << "\n";
  return script.str();
}

Result<SlurmSubmission> submitBatchToSlurm(const BatchPlan& plan, const BatchStatusReport& status,
                                           const SlurmSubmitOptions& options) {
  SlurmSubmission submission;
  const std::filesystem::path folder = slurmFolder(plan);
  std::error_code ec;
  std::filesystem::create_directories(folder, ec);
  if (ec)
    return makeError(ErrorCode::kIo, "expected a folder for the Slurm scripts, found: " + ec.message(),
                     folder.string());
  std::string previous;
  for (int stage = 0; stage < plan.stages; ++stage) {
    SlurmArray array;
    array.stage = stage;
    for (const BatchJob& job : plan.jobs) {
      if (job.stage != stage) continue;
      ++array.jobs;
      if (options.force || status.jobs[static_cast<size_t>(job.index)].status != BatchJobStatus::kDone)
        ++array.pending;
    }
    if (array.pending == 0) continue;
    array.tasks = std::clamp(options.array > 0 ? options.array : kDefaultMaxTasks, 1, array.jobs);
    array.script = (folder / ("stage-" + std::to_string(stage) + ".sbatch")).string();
    if (Status written = writeFileAtomically(array.script, slurmScript(plan, stage, array.tasks, options));
        !written)
      return written.error();
    std::vector<std::string> arguments = {options.sbatch, "--parsable"};
    if (!previous.empty()) arguments.push_back("--dependency=afterany:" + previous);
    arguments.push_back(array.script);
    Result<std::string> printed = runClient(plan, arguments, "sbatch-stage-" + std::to_string(stage));
    if (!printed) return printed.error();
    array.jobId = trimmed(printed->substr(0, printed->find(';')));
    if (array.jobId.empty())
      return makeError(ErrorCode::kIo, "expected sbatch to print the job id, found nothing", array.script);
    previous = array.jobId;
    submission.arrays.push_back(array);
  }
  nlohmann::json record = {{"rigforge", "batch-slurm"}, {"version", 1}, {"submitted", batch::utcTimestamp()}};
  nlohmann::json arrays = nlohmann::json::array();
  for (const SlurmArray& array : submission.arrays) {
    arrays.push_back({{"stage", array.stage},
                      {"tasks", array.tasks},
                      {"jobs", array.jobs},
                      {"pending", array.pending},
                      {"script", array.script},
                      {"jobId", array.jobId}});
  }
  record["arrays"] = arrays;
  submission.record = (folder / "submitted.json").string();
  if (Status written = writeFileAtomically(submission.record, record.dump(2) + "\n"); !written)
    return written.error();
  return submission;
}

std::optional<BatchShard> slurmArrayShard() {
  const char* id = std::getenv("SLURM_ARRAY_TASK_ID");
  const char* count = std::getenv("SLURM_ARRAY_TASK_COUNT");
  if (id == nullptr || count == nullptr) return std::nullopt;
  const char* minimum = std::getenv("SLURM_ARRAY_TASK_MIN");
  BatchShard shard;
  shard.index = std::atoi(id) - (minimum != nullptr ? std::atoi(minimum) : 0);
  shard.count = std::atoi(count);
  if (shard.count < 1 || shard.index < 0 || shard.index >= shard.count) return std::nullopt;
  return shard;
}

std::vector<std::string> slurmQueueSummary(const BatchPlan& plan) {
  Result<std::string> text = readFileText((slurmFolder(plan) / "submitted.json").string());
  if (!text) return {};
  const nlohmann::json record = nlohmann::json::parse(*text, nullptr, false);
  if (!record.is_object() || !record.contains("arrays")) return {};
  std::vector<std::string> lines;
  for (const nlohmann::json& array : record["arrays"]) {
    const std::string id = array.value("jobId", "");
    Result<std::string> queue = runClient(plan, {"squeue", "-h", "-r", "-j", id, "-o", "%T"}, "squeue");
    std::ostringstream line;
    line << "stage " << array.value("stage", 0) << ": Slurm job " << id << ", " << array.value("tasks", 0)
         << " tasks: ";
    if (!queue) {
      line << "squeue could not tell (" << queue.error().message << ")";
    } else {
      std::map<std::string, int> states;
      std::istringstream in(*queue);
      for (std::string state; std::getline(in, state);) {
        if (!trimmed(state).empty()) ++states[trimmed(state)];
      }
      if (states.empty()) line << "no task in the queue";
      for (auto it = states.begin(); it != states.end(); ++it)
        line << (it == states.begin() ? "" : ", ") << it->second << " " << it->first;
    }
    lines.push_back(line.str());
  }
  return lines;
}

}  // namespace rigforge
