#pragma once

// The concrete jobs of a manifest: every input expanded, every output path made, the order they can run in.

#include <string>
#include <vector>

#include "rigforge/batch/batch_manifest.hpp"
#include "rigforge/core/result.hpp"

namespace rigforge {

// One job: one input file (and for a retarget one character) to one output file.
struct BatchJob {
  int index = 0;  // position in BatchPlan::jobs
  int group = 0;  // BatchManifest::groups
  BatchJobKind kind = BatchJobKind::kRig;
  std::string name;       // "walks: 01_01 → scan01", unique within the plan
  std::string input;      // the mesh (rig), motion (retarget) or file (convert)
  std::string clip;       // retarget: the motion's clip; empty: its first
  std::string character;  // retarget: the target
  std::string output;
  std::string report;          // rig with "report": the rig report's path; else empty
  std::vector<int> dependsOn;  // jobs whose outputs are this job's inputs
  int stage = 0;               // 0 when no dependency, else one more than the latest dependency's
};

// A manifest with its jobs: groups in manifest order; within a retarget group character-major (every motion
// onto the first character, then the second), so that a shard holds few characters.
struct BatchPlan {
  BatchManifest manifest;
  std::vector<BatchJob> jobs;
  int stages =
      1;  // jobs of stage s run after every job of stage s − 1 (a whole local run, or one Slurm array)
};

// Expands the inputs (globs in name order; `outputsOf` and paths that are outputs of earlier groups become
// dependencies, and need not exist yet) and fills the output templates. Errors: an input that neither exists
// nor is made by an earlier job, a glob that matches nothing, two jobs writing the same file (the message
// names both and the placeholder that would tell them apart), an output that is also an input of its own job.
Result<BatchPlan> planBatch(const BatchManifest& manifest);
Result<BatchPlan> loadBatch(const std::string& manifestPath, const BatchPaths& paths = {});

// A deterministic share of the jobs: shard `index` of `count` (0-based).
struct BatchShard {
  int index = 0;
  int count = 1;
  std::string toString() const;  // "2/4"
};

// Parses "I/N" with 0 ≤ I < N; errors (kUsage) say what was expected.
Result<BatchShard> parseBatchShard(const std::string& text);

// The jobs of `stage` that belong to `shard`: the stage's jobs in plan order, cut into `count` contiguous
// runs of sizes differing by at most one (so a shard keeps the jobs of few characters); every job of the
// stage is in exactly one shard.
std::vector<int> shardJobs(const BatchPlan& plan, int stage, const BatchShard& shard);

}  // namespace rigforge
