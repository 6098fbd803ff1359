#include <gtest/gtest.h>

#include <filesystem>
#include <nlohmann/json.hpp>

#include "apps/cli_run.hpp"
#include "cli.hpp"
#include "rigforge/armature/chain_map_file.hpp"
#include "support/test_paths.hpp"

namespace rigforge {
namespace {

using testing::CliRun;
using testing::runCli;

TEST(MatchVerb, PrintsTheTableAndWritesTheMap) {
  const std::string map = testing::outputDir("match_verb") + "/map.json";
  const CliRun run = runCli(
      {"match", testing::modelPath("BVH/01_01.bvh"), testing::modelPath("X/BCN_Epileptic.X"), "-o", map});
  ASSERT_EQ(run.exitCode, cli::kExitSuccess) << run.err;
  EXPECT_NE(run.out.find("names cmu 100%"), std::string::npos) << run.out;
  EXPECT_NE(run.out.find("LeftShoulder..LeftHand (4)"), std::string::npos) << run.out;
  EXPECT_NE(run.out.find("B_Clavicle_Left..B_Hand_Left (4)"), std::string::npos) << run.out;
  EXPECT_NE(run.out.find("unmatched target: B_LowerPelvis B_PTail1..B_PTail3"), std::string::npos) << run.out;
  EXPECT_NE(run.out.find("wrote " + map), std::string::npos);
  Result<ChainMapFile> loaded = loadChainMap(map);
  ASSERT_TRUE(loaded.ok()) << loaded.error().toString();
  const ChainPair* arm = loaded->map.find(LimbLabel::kArmR);
  ASSERT_NE(arm, nullptr);
  EXPECT_EQ(arm->sourceEffector, "RightHand");
  EXPECT_EQ(arm->targetEffector, "B_Hand_Right");
}

TEST(MatchVerb, JsonOutputIsTheChainMapDocument) {
  const CliRun run = runCli(
      {"match", testing::modelPath("BVH/01_01.bvh"), testing::modelPath("BVH/Boxing_Toes.bvh"), "--json"});
  ASSERT_EQ(run.exitCode, cli::kExitSuccess) << run.err;
  const nlohmann::json document = nlohmann::json::parse(run.out);
  EXPECT_EQ(document["rigforge"], "chain-map");
  EXPECT_EQ(document["chains"].size(), 7u);
  Result<ChainMapFile> parsed = parseChainMap(run.out, "stdout");
  ASSERT_TRUE(parsed.ok());
  EXPECT_EQ(parsed->map.find(LimbLabel::kLegL)->targetEffector, "LeftToes");
}

TEST(MatchVerb, BadInputAndUsage) {
  const std::string bvh = testing::modelPath("BVH/01_01.bvh");
  EXPECT_EQ(runCli({"match", bvh}).exitCode, cli::kExitBadUsage);
  EXPECT_EQ(runCli({"match", bvh, bvh, "--threshold", "2"}).exitCode, cli::kExitBadUsage);
  EXPECT_EQ(runCli({"match", bvh, bvh, "--gamma", "-1"}).exitCode, cli::kExitBadUsage);
  const CliRun missing = runCli({"match", bvh, testing::modelPath("BVH/no_such_file.bvh")});
  EXPECT_EQ(missing.exitCode, cli::kExitBadInput);
  EXPECT_NE(missing.err.find("no_such_file.bvh"), std::string::npos);
  const std::string badDir = testing::outputDir("match_verb_bad") + "/missing/dir/map.json";
  EXPECT_EQ(runCli({"match", bvh, bvh, "-o", badDir}).exitCode, cli::kExitBadInput);
  EXPECT_FALSE(std::filesystem::exists(badDir));
  EXPECT_EQ(runCli({"match", "--help"}).exitCode, cli::kExitSuccess);
}

TEST(MatchVerb, GeometryOnlyStillPairsTheLimbs) {
  const std::string bvh = testing::modelPath("BVH/01_01.bvh");
  const CliRun run =
      runCli({"match", bvh, testing::modelPath("BVH/Boxing_Toes.bvh"), "--geometry-only", "--json"});
  ASSERT_EQ(run.exitCode, cli::kExitSuccess) << run.err;
  Result<ChainMapFile> parsed = parseChainMap(run.out, "stdout");
  ASSERT_TRUE(parsed.ok());
  EXPECT_EQ(parsed->map.find(LimbLabel::kArmL)->targetEffector, "LeftWrist");
  EXPECT_EQ(parsed->map.find(LimbLabel::kLegR)->targetEffector, "RightToes");
  EXPECT_EQ(parsed->map.pairs[0].terms.name, -1.0f);
}

}  // namespace
}  // namespace rigforge
