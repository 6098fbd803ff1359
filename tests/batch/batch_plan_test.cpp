#include "rigforge/batch/batch_plan.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <random>
#include <set>

#include "support/test_paths.hpp"

namespace rigforge {
namespace {

namespace fs = std::filesystem;

BatchPaths modelPaths(const fs::path& folder) {
  BatchPaths paths;
  paths.models = testing::modelPath("");
  paths.manifest = folder.string();
  return paths;
}

Result<BatchManifest> parse(const std::string& jobs,
                            const fs::path& folder = testing::outputDir("BatchPlan")) {
  const std::string text = R"({"rigforge": "batch", "version": 1, "name": "test", "jobs": )" + jobs + "}";
  return parseBatchManifest(text, (folder / "test.json").string(), modelPaths(folder));
}

// The error of parsing `jobs`, as text ("" when it parsed).
std::string parseError(const std::string& jobs) {
  Result<BatchManifest> manifest = parse(jobs);
  return manifest ? std::string() : manifest.error().toString();
}

TEST(BatchManifest, EveryMistakeIsNamedWithItsJsonPath) {
  EXPECT_NE(parseError("[]").find("/jobs: expected a non-empty array"), std::string::npos);
  EXPECT_NE(
      parseError(R"([{"name": "a", "rig": {"meshes": ["x.obj"], "output": "o/{mesh}.glb", "colour": 1}}])")
          .find("/jobs/0/rig/colour: expected a key of a batch manifest"),
      std::string::npos);
  EXPECT_NE(parseError(R"([{"name": "a", "rig": {"meshes": ["x.obj"], "output": "o.glb"},
                            "convert": {"inputs": ["x.bvh"], "output": "o.bvh"}}])")
                .find("/jobs/0: expected exactly one of"),
            std::string::npos);
  EXPECT_NE(
      parseError(
          R"([{"name": "a", "rig": {"meshes": ["x.obj"], "output": "o/{mesh}.glb", "weights": "hot"}}])")
          .find("/jobs/0/rig/weights: expected heat, voxel or nearest, found \"hot\""),
      std::string::npos);
  EXPECT_NE(parseError(R"([{"name": "a", "rig": {"meshes": ["x.obj"], "output": "o/{mesh}.bvh"}}])")
                .find("/jobs/0/rig/output: expected an output path ending in .glb, .gltf"),
            std::string::npos);
  EXPECT_NE(parseError(R"([{"name": "a", "convert": {"inputs": ["x.bvh"], "output": "o/{input}.glb"}},
                           {"name": "a", "convert": {"inputs": ["y.bvh"], "output": "p/{input}.glb"}}])")
                .find("/jobs/1/name: expected a unique group name"),
            std::string::npos);
  EXPECT_NE(
      parseError(R"([{"name": "r", "retarget": {"motions": ["x.bvh"], "characters": [{"outputsOf": "later"}],
                            "output": "o/{motion}.glb"}}])")
          .find("/jobs/0/retarget/characters/0/outputsOf: expected the name of a group listed before"),
      std::string::npos);
  EXPECT_NE(parseError(R"([{"name": "r", "retarget": {"motions": ["x.bvh"], "characters": ["c.glb"],
                            "output": "o/{motion}.glb", "options": {"ik": {"solver": "magic"}}}}])")
                .find("/jobs/0/retarget/options/ik/solver"),
            std::string::npos);
  EXPECT_NE(parseError(R"([{"name": "r", "retarget": {"motions": ["x.bvh"], "characters": ["c.glb"],
                            "output": "o/{motion}.glb", "targetPose": "sideways"}}])")
                .find("/jobs/0/retarget/targetPose: expected auto, rest, first or a frame number"),
            std::string::npos);
  EXPECT_NE(parseError(R"([{"name": "c", "convert": {"inputs": ["x.bvh"], "output": "o/{input}.bvh",
                            "rotationOrder": "XXY"}}])")
                .find("/jobs/0/convert/rotationOrder"),
            std::string::npos);
}

TEST(BatchPlan, GlobsExpandInNameOrderAndOutputsOfEarlierGroupsBecomeDependencies) {
  const fs::path folder = testing::outputDir("BatchPlanDependencies");
  Result<BatchManifest> manifest = parse(R"([
    {"name": "scans", "rig": {"meshes": ["{models}/OBJ/box.obj", "{models}/OBJ/spider.obj"],
                              "output": "rigged/{mesh}.glb", "report": true}},
    {"name": "walks", "retarget": {"motions": ["{models}/BVH/01_0*.bvh"],
                                   "characters": [{"outputsOf": "scans"}, "{models}/X/BCN_Epileptic.X"],
                                   "output": "out/{character}/{motion}.glb"}},
    {"name": "again", "convert": {"inputs": ["out/BCN_Epileptic/01_01.glb"], "output": "bvh/{input}.bvh"}}])",
                                         folder);
  ASSERT_TRUE(manifest.ok()) << manifest.error().toString();
  Result<BatchPlan> plan = planBatch(*manifest);
  ASSERT_TRUE(plan.ok()) << plan.error().toString();
  ASSERT_EQ(plan->jobs.size(), 2u + 2u * 3u + 1u);
  EXPECT_EQ(plan->stages, 2);
  EXPECT_EQ(plan->jobs[0].output, (folder / "rigged/box.glb").string());
  EXPECT_EQ(plan->jobs[0].report, (folder / "rigged/box.rig.json").string());
  // Character-major: both motions onto box, then spider, then BCN.
  EXPECT_EQ(plan->jobs[2].name, "walks: 01_01 \u2192 box");
  EXPECT_EQ(plan->jobs[3].name, "walks: 01_03 \u2192 box");
  EXPECT_EQ(plan->jobs[2].dependsOn, std::vector<int>{0});
  EXPECT_EQ(plan->jobs[2].stage, 1);
  EXPECT_EQ(plan->jobs[5].dependsOn, std::vector<int>{1});
  EXPECT_TRUE(plan->jobs[6].dependsOn.empty());
  EXPECT_EQ(plan->jobs[6].stage, 0);
  EXPECT_EQ(plan->jobs[7].output, (folder / "out/BCN_Epileptic/01_03.glb").string());
  // A path that is an earlier job's output needs not exist yet.
  EXPECT_EQ(plan->jobs[8].dependsOn, std::vector<int>{6});
  EXPECT_EQ(plan->jobs[8].stage, 1);
}

TEST(BatchPlan, TwoJobsWritingOneFileAndMissingInputsAreRefused) {
  Result<BatchManifest> collide =
      parse(R"([{"name": "walks", "retarget": {"motions": ["{models}/BVH/01_0*.bvh"],
      "characters": ["{models}/X/BCN_Epileptic.X"], "output": "out/{character}.glb"}}])");
  ASSERT_TRUE(collide.ok()) << collide.error().toString();
  Result<BatchPlan> plan = planBatch(*collide);
  ASSERT_FALSE(plan.ok());
  EXPECT_NE(
      plan.error().message.find("'walks: 01_01 \u2192 BCN_Epileptic' and 'walks: 01_03 \u2192 BCN_Epileptic' "
                                "both writing"),
      std::string::npos)
      << plan.error().toString();
  EXPECT_NE(plan.error().message.find("{motion}"), std::string::npos);

  Result<BatchManifest> missing = parse(R"([{"name": "c", "convert": {"inputs": ["{models}/BVH/nothing*.bvh"],
      "output": "o/{input}.glb"}}])");
  ASSERT_TRUE(missing.ok());
  plan = planBatch(*missing);
  ASSERT_FALSE(plan.ok());
  EXPECT_EQ(plan.error().location, "/jobs/0/convert/inputs/0");
  EXPECT_NE(plan.error().message.find("expected files matching"), std::string::npos);
}

TEST(BatchShard, EveryJobOfAStageIsInExactlyOneShardOfNearlyEqualSize) {
  std::mt19937 random(7);
  for (int trial = 0; trial < 40; ++trial) {
    BatchPlan plan;
    const int jobs = std::uniform_int_distribution<int>(0, 200)(random);
    for (int i = 0; i < jobs; ++i) {
      BatchJob job;
      job.index = i;
      job.stage = std::uniform_int_distribution<int>(0, 2)(random);
      plan.jobs.push_back(job);
    }
    plan.stages = 3;
    const int count = std::uniform_int_distribution<int>(1, 17)(random);
    for (int stage = 0; stage < 3; ++stage) {
      std::multiset<int> seen;
      size_t smallest = SIZE_MAX, largest = 0;
      for (int index = 0; index < count; ++index) {
        const std::vector<int> share = shardJobs(plan, stage, {index, count});
        smallest = std::min(smallest, share.size());
        largest = std::max(largest, share.size());
        for (size_t k = 1; k < share.size(); ++k) EXPECT_LT(share[k - 1], share[k]);
        for (const int job : share) {
          seen.insert(job);
          EXPECT_EQ(plan.jobs[static_cast<size_t>(job)].stage, stage);
        }
      }
      const auto ofStage = std::count_if(plan.jobs.begin(), plan.jobs.end(),
                                         [&](const BatchJob& job) { return job.stage == stage; });
      EXPECT_EQ(seen.size(), static_cast<size_t>(ofStage));
      EXPECT_EQ(std::set<int>(seen.begin(), seen.end()).size(), seen.size()) << "a job in two shards";
      EXPECT_LE(largest - smallest, 1u);
    }
  }
}

TEST(BatchShard, ParsesIOfNAndRefusesTheRest) {
  Result<BatchShard> shard = parseBatchShard("3/8");
  ASSERT_TRUE(shard.ok());
  EXPECT_EQ(shard->index, 3);
  EXPECT_EQ(shard->count, 8);
  for (const char* bad : {"8/8", "-1/4", "1", "a/b", "1/0", "1/4x", ""}) {
    Result<BatchShard> refused = parseBatchShard(bad);
    ASSERT_FALSE(refused.ok()) << bad;
    EXPECT_EQ(refused.error().code, ErrorCode::kUsage);
    EXPECT_NE(refused.error().message.find("expected I/N"), std::string::npos);
  }
}

}  // namespace
}  // namespace rigforge
