#include "rigforge/batch/batch_plan.hpp"

#include <algorithm>
#include <filesystem>
#include <map>

#include "rigforge/document/path_patterns.hpp"

namespace rigforge {
namespace {

// One expanded input: a file, its clip, and the job that makes it (-1: it exists already).
struct ExpandedInput {
  std::string path;
  std::string clip;
  int producer = -1;
};

std::string stemOf(const std::string& path) { return std::filesystem::path(path).stem().string(); }

class Planner {
 public:
  explicit Planner(const BatchManifest& manifest)
      : manifest_(manifest),
        context_{{{"{models}", manifest.paths.models}, {"{manifest}", manifest.folder}}, manifest.folder} {}

  Result<BatchPlan> plan() {
    BatchPlan plan;
    plan.manifest = manifest_;
    groupJobs_.resize(manifest_.groups.size());
    for (size_t g = 0; g < manifest_.groups.size(); ++g) {
      if (Status status = addGroup(static_cast<int>(g), plan); !status) return status.error();
    }
    for (const BatchJob& job : plan.jobs) plan.stages = std::max(plan.stages, job.stage + 1);
    return plan;
  }

 private:
  Result<std::vector<ExpandedInput>> expand(const std::vector<BatchInput>& inputs) const {
    std::vector<ExpandedInput> expanded;
    for (const BatchInput& input : inputs) {
      if (!input.outputsOf.empty()) {
        for (size_t g = 0; g < manifest_.groups.size(); ++g) {
          if (manifest_.groups[g].name != input.outputsOf) continue;
          for (const int job : groupJobs_[g]) expanded.push_back({outputs_.at(job), input.clip, job});
        }
        continue;
      }
      const std::string resolved = resolvePath(input.written, context_);
      if (const auto made = producers_.find(resolved); made != producers_.end()) {
        expanded.push_back({resolved, input.clip, made->second});
        continue;
      }
      Result<std::vector<std::string>> files =
          expandFilePattern(input.written, context_, manifest_.file, input.location);
      if (!files) return files.error();
      for (const std::string& file : *files)
        expanded.push_back({file, input.clip, producers_.count(file) ? producers_.at(file) : -1});
    }
    return expanded;
  }

  std::string outputFor(const BatchGroup& group,
                        const std::vector<std::pair<std::string, std::string>>& values) const {
    std::string written = substitutePlaceholder(group.output, "{group}", group.name);
    for (const auto& [key, value] : values) written = substitutePlaceholder(written, key, value);
    return resolvePath(written, context_);
  }

  Status add(BatchJob job, const std::vector<ExpandedInput>& inputs, const BatchGroup& group,
             const std::string& placeholders, BatchPlan& plan) {
    job.index = static_cast<int>(plan.jobs.size());
    for (const ExpandedInput& input : inputs) {
      if (input.path == job.output)
        return makeError(
            ErrorCode::kInvalidData,
            "expected an output other than the job's own input, found '" + job.output + "' for " + job.name,
            manifest_.file, group.location + "/" + toString(group.kind) + "/output");
      if (input.producer >= 0) {
        job.dependsOn.push_back(input.producer);
        job.stage = std::max(job.stage, plan.jobs[static_cast<size_t>(input.producer)].stage + 1);
      }
    }
    if (const auto taken = producers_.find(job.output); taken != producers_.end()) {
      return makeError(ErrorCode::kInvalidData,
                       "expected one job per output, found '" +
                           plan.jobs[static_cast<size_t>(taken->second)].name + "' and '" + job.name +
                           "' both writing '" + job.output + "' (put " + placeholders +
                           " in the output template)",
                       manifest_.file, group.location + "/" + toString(group.kind) + "/output");
    }
    producers_[job.output] = job.index;
    outputs_[job.index] = job.output;
    groupJobs_[static_cast<size_t>(job.group)].push_back(job.index);
    plan.jobs.push_back(std::move(job));
    return {};
  }

  Status addGroup(int g, BatchPlan& plan) {
    const BatchGroup& group = manifest_.groups[static_cast<size_t>(g)];
    Result<std::vector<ExpandedInput>> inputs = expand(group.inputs);
    if (!inputs) return inputs.error();
    if (group.kind == BatchJobKind::kRetarget) {
      Result<std::vector<ExpandedInput>> characters = expand(group.characters);
      if (!characters) return characters.error();
      for (const ExpandedInput& character : *characters) {
        for (const ExpandedInput& motion : *inputs) {
          BatchJob job;
          job.group = g;
          job.kind = group.kind;
          job.input = motion.path;
          job.clip = motion.clip;
          job.character = character.path;
          const std::string motionName = stemOf(motion.path) + (motion.clip.empty() ? "" : ":" + motion.clip);
          job.name = group.name + ": " + motionName + " \u2192 " + stemOf(character.path);
          job.output = outputFor(group, {{"{motion}", stemOf(motion.path)},
                                         {"{clip}", motion.clip},
                                         {"{character}", stemOf(character.path)}});
          if (Status status =
                  add(std::move(job), {motion, character}, group, "{motion}, {clip} and {character}", plan);
              !status)
            return status;
        }
      }
      return {};
    }
    const std::string placeholder = group.kind == BatchJobKind::kRig ? "{mesh}" : "{input}";
    for (const ExpandedInput& input : *inputs) {
      BatchJob job;
      job.group = g;
      job.kind = group.kind;
      job.input = input.path;
      job.name = group.name + ": " + stemOf(input.path);
      job.output = outputFor(group, {{placeholder, stemOf(input.path)}});
      if (group.rigReport) {
        const std::filesystem::path output(job.output);
        job.report = (output.parent_path() / (output.stem().string() + ".rig.json")).string();
      }
      if (Status status = add(std::move(job), {input}, group, placeholder, plan); !status) return status;
    }
    return {};
  }

  const BatchManifest& manifest_;
  PathContext context_;
  std::map<std::string, int> producers_;     // output path → job
  std::map<int, std::string> outputs_;       // job → output path
  std::vector<std::vector<int>> groupJobs_;  // per group, its jobs
};

}  // namespace

Result<BatchPlan> planBatch(const BatchManifest& manifest) { return Planner(manifest).plan(); }

Result<BatchPlan> loadBatch(const std::string& manifestPath, const BatchPaths& paths) {
  Result<BatchManifest> manifest = loadBatchManifest(manifestPath, paths);
  if (!manifest) return manifest.error();
  return planBatch(*manifest);
}

std::string BatchShard::toString() const { return std::to_string(index) + "/" + std::to_string(count); }

Result<BatchShard> parseBatchShard(const std::string& text) {
  const size_t slash = text.find('/');
  const auto fail = [&] {
    return makeError(ErrorCode::kUsage,
                     "--shard: expected I/N with 0 <= I < N (e.g. 0/4), found '" + text + "'");
  };
  if (slash == std::string::npos) return fail();
  try {
    size_t used = 0;
    BatchShard shard;
    shard.index = std::stoi(text.substr(0, slash), &used);
    if (used != slash) return fail();
    const std::string count = text.substr(slash + 1);
    shard.count = std::stoi(count, &used);
    if (used != count.size() || shard.count < 1 || shard.index < 0 || shard.index >= shard.count)
      return fail();
    return shard;
  } catch (const std::exception&) {
    return fail();
  }
}

std::vector<int> shardJobs(const BatchPlan& plan, int stage, const BatchShard& shard) {
  std::vector<int> ofStage;
  for (const BatchJob& job : plan.jobs) {
    if (job.stage == stage) ofStage.push_back(job.index);
  }
  const size_t count = static_cast<size_t>(std::max(1, shard.count));
  const size_t index = static_cast<size_t>(std::clamp(shard.index, 0, shard.count - 1));
  const size_t begin = ofStage.size() * index / count;
  const size_t end = ofStage.size() * (index + 1) / count;
  return {ofStage.begin() + static_cast<std::ptrdiff_t>(begin),
          ofStage.begin() + static_cast<std::ptrdiff_t>(end)};
}

}  // namespace rigforge
