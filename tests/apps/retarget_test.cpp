#include <gtest/gtest.h>

#include <filesystem>
#include <nlohmann/json.hpp>

#include "apps/cli_run.hpp"
#include "cli.hpp"
#include "rigforge/io/character_file.hpp"
#include "support/gltf_validator.hpp"
#include "support/test_paths.hpp"

namespace rigforge {
namespace {

using testing::CliRun;
using testing::runCli;

TEST(RetargetVerb, TestwusonWalkOntoBcnWithAJsonReport) {
  const std::string out = testing::outputDir("cli_retarget") + "/walk_on_bcn.glb";
  const CliRun run =
      runCli({"retarget", "--source", testing::modelPath("X/Testwuson.X"), "--clip", "Wuson_Walk", "--target",
              testing::modelPath("X/BCN_Epileptic.X"), "-o", out, "--json"});
  ASSERT_EQ(run.exitCode, cli::kExitSuccess) << run.err;
  const nlohmann::json report = nlohmann::json::parse(run.out);
  ASSERT_EQ(report.size(), 1u);
  EXPECT_TRUE(report[0]["ok"].get<bool>());
  EXPECT_EQ(report[0]["clip"], "Wuson_Walk");
  EXPECT_EQ(report[0]["metrics"]["frames"], 109);
  EXPECT_LT(report[0]["metrics"]["boneLengthChangeMax"].get<double>(), 1e-3);
  EXPECT_TRUE(testing::passesGltfValidator(out));
  Result<Character> written = loadCharacter(out);
  ASSERT_TRUE(written.ok()) << written.error().toString();
  ASSERT_EQ(written->clips.size(), 1u);
  EXPECT_EQ(written->clips[0].name, "Wuson_Walk");
}

TEST(RetargetVerb, SeveralSourcesGoToAFolderAsBvh) {
  const std::string dir = testing::outputDir("cli_retarget_batch");
  const CliRun run =
      runCli({"retarget", "--source", testing::modelPath("BVH/01_01.bvh"), "--source",
              testing::modelPath("BVH/01_03.bvh"), "--target", testing::modelPath("X/Testwuson.X"), "-o",
              dir + "/{}_on_wuson.bvh", "--fps", "30", "--in-place", "--no-contacts"});
  ASSERT_EQ(run.exitCode, cli::kExitSuccess) << run.err;
  for (const char* stem : {"01_01", "01_03"}) {
    const std::string path = dir + "/" + stem + "_on_wuson.bvh";
    ASSERT_TRUE(std::filesystem::exists(path)) << path;
    Result<Character> written = loadCharacter(path);
    ASSERT_TRUE(written.ok()) << written.error().toString();
    EXPECT_NEAR(written->clips[0].estimatedFps(), 30.0f, 0.5f);
    EXPECT_NE(run.out.find(stem), std::string::npos) << run.out;
  }
  EXPECT_NE(run.out.find("foot sliding"), std::string::npos);
}

TEST(RetargetVerb, BadOptionsAreUsageErrors) {
  const std::string out = testing::outputDir("cli_retarget_bad") + "/x.glb";
  const std::string bvh = testing::modelPath("BVH/01_01.bvh");
  const std::string x = testing::modelPath("X/BCN_Epileptic.X");
  EXPECT_EQ(runCli({"retarget", "--source", bvh, "-o", out}).exitCode, cli::kExitBadUsage);
  const CliRun solver = runCli({"retarget", "--source", bvh, "--target", x, "-o", out, "--solver", "magic"});
  EXPECT_EQ(solver.exitCode, cli::kExitBadUsage);
  EXPECT_NE(solver.err.find("found 'magic'"), std::string::npos) << solver.err;
  const CliRun clip = runCli({"retarget", "--source", bvh, "--target", x, "-o", out, "--clip", "nope"});
  EXPECT_EQ(clip.exitCode, cli::kExitBadUsage);
  EXPECT_FALSE(std::filesystem::exists(out));
}

}  // namespace
}  // namespace rigforge
