#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <nlohmann/json.hpp>

#include "apps/cli_run.hpp"
#include "apps/joint_turn.hpp"
#include "cli.hpp"
#include "rigforge/document/atomic_file.hpp"
#include "rigforge/io/character_file.hpp"
#include "rigforge/kinematics/clip_sampler.hpp"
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

// A static mesh (two nodes, no skin) and a spider are no targets: exit 1, a message saying what was expected
// and found, and no output file.
TEST(RetargetVerb, RefusesTargetsThatAreNoHumanoid) {
  const std::string dir = testing::outputDir("cli_retarget_refuse");
  for (const char* file : {"glTF2/BoxTextured-glTF/BoxTextured.gltf", "OBJ/spider.obj"}) {
    const std::string out = dir + "/out.glb";
    const CliRun run = runCli({"retarget", "--source", testing::modelPath("BVH/01_01.bvh"), "--target",
                               testing::modelPath(file), "-o", out});
    EXPECT_EQ(run.exitCode, cli::kExitBadInput) << file;
    EXPECT_NE(run.err.find("expected a humanoid target skeleton (two legs and a spine)"), std::string::npos)
        << run.err;
    EXPECT_NE(run.err.find("rig it first with `rigforge rig`"), std::string::npos) << run.err;
    EXPECT_EQ(std::count(run.err.begin(), run.err.end(), '\n'), 1) << run.err;
    EXPECT_FALSE(std::filesystem::exists(out)) << file;
  }
}

// The report names each side's reference pose; --source-pose picks another and rejects what is no pose.
TEST(RetargetVerb, ReportsAndTakesReferencePoses) {
  const std::string dir = testing::outputDir("cli_retarget_pose");
  const std::vector<std::string> common = {"retarget",
                                           "--source",
                                           testing::modelPath("BVH/01_01.bvh"),
                                           "--target",
                                           testing::modelPath("X/BCN_Epileptic.X"),
                                           "--json",
                                           "--fps",
                                           "10"};
  std::vector<std::string> automatic = common;
  automatic.insert(automatic.end(), {"-o", dir + "/auto.glb"});
  const CliRun run = runCli(automatic);
  ASSERT_EQ(run.exitCode, cli::kExitSuccess) << run.err;
  const nlohmann::json report = nlohmann::json::parse(run.out);
  EXPECT_EQ(report[0]["sourcePose"]["frame"], -1);
  EXPECT_NE(report[0]["sourcePose"]["reason"].get<std::string>().find("the rest pose stands"),
            std::string::npos);

  std::vector<std::string> framed = common;
  framed.insert(framed.end(), {"-o", dir + "/frame.glb", "--source-pose", "40"});
  const CliRun fromFrame = runCli(framed);
  ASSERT_EQ(fromFrame.exitCode, cli::kExitSuccess) << fromFrame.err;
  EXPECT_EQ(nlohmann::json::parse(fromFrame.out)[0]["sourcePose"]["frame"], 40);

  std::vector<std::string> wrong = common;
  wrong.insert(wrong.end(), {"-o", dir + "/wrong.glb", "--source-pose", "sitting"});
  const CliRun bad = runCli(wrong);
  EXPECT_NE(bad.exitCode, cli::kExitSuccess);
  EXPECT_NE(bad.err.find("--source-pose: expected auto, rest, first or a frame number, found 'sitting'"),
            std::string::npos)
      << bad.err;
  EXPECT_FALSE(std::filesystem::exists(dir + "/wrong.glb"));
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

// The chain map `rigforge match` writes for CMU 01_01 onto BCN_Epileptic, as JSON (null when match failed).
nlohmann::json cmuOntoBcnMap(const std::string& dir) {
  const CliRun match = runCli({"match", testing::modelPath("BVH/01_01.bvh"),
                               testing::modelPath("X/BCN_Epileptic.X"), "-o", dir + "/map.json"});
  EXPECT_EQ(match.exitCode, cli::kExitSuccess) << match.err;
  Result<std::string> text = readFileText(dir + "/map.json");
  return text.ok() ? nlohmann::json::parse(*text) : nlohmann::json();
}

// A user edits the map `rigforge match` wrote (here: drops the left arm) and passes it back with --map: the
// retarget follows it, so the left arm keeps its rest pose while the right arm swings.
TEST(RetargetVerb, AnEditedMapFromMatchIsFollowed) {
  const std::string dir = testing::outputDir("cli_retarget_map");
  const std::string bvh = testing::modelPath("BVH/01_01.bvh");
  const std::string bcn = testing::modelPath("X/BCN_Epileptic.X");
  nlohmann::json map = cmuOntoBcnMap(dir);
  ASSERT_TRUE(map.contains("chains"));
  nlohmann::json& chains = map["chains"];
  const size_t before = chains.size();
  chains.erase(std::remove_if(chains.begin(), chains.end(),
                              [](const nlohmann::json& chain) { return chain["label"] == "arm.L"; }),
               chains.end());
  ASSERT_EQ(chains.size(), before - 1);
  ASSERT_TRUE(writeFileAtomically(dir + "/edited.json", map.dump(2)));

  const std::string out = dir + "/walk.glb";
  const CliRun run =
      runCli({"retarget", "--source", bvh, "--target", bcn, "--map", dir + "/edited.json", "-o", out});
  ASSERT_EQ(run.exitCode, cli::kExitSuccess) << run.err;
  Result<Character> walking = loadCharacter(out);
  ASSERT_TRUE(walking.ok()) << walking.error().toString();
  EXPECT_LT(testing::largestTurnFromRest(*walking, "B_UpperArm_Left", 400, 120.0f, 10), 1e-3f);
  EXPECT_LT(testing::largestTurnFromRest(*walking, "B_ForeArm_Left", 400, 120.0f, 10), 1e-3f);
  EXPECT_GT(testing::largestTurnFromRest(*walking, "B_UpperArm_Right", 400, 120.0f, 10), 0.1f);
}

TEST(RetargetVerb, AMapNamingAMissingJointIsRejectedWithItsPlace) {
  const std::string dir = testing::outputDir("cli_retarget_bad_map");
  const std::string bvh = testing::modelPath("BVH/01_01.bvh");
  const std::string bcn = testing::modelPath("X/BCN_Epileptic.X");
  nlohmann::json map = cmuOntoBcnMap(dir);
  ASSERT_TRUE(map.contains("chains"));
  map["chains"][0]["target"]["root"] = "B_Tail_Of_A_Dragon";
  ASSERT_TRUE(writeFileAtomically(dir + "/bad.json", map.dump(2)));
  const std::string out = dir + "/walk.glb";
  const CliRun run =
      runCli({"retarget", "--source", bvh, "--target", bcn, "--map", dir + "/bad.json", "-o", out});
  EXPECT_EQ(run.exitCode, cli::kExitBadInput);
  EXPECT_NE(run.err.find("bad.json"), std::string::npos) << run.err;
  EXPECT_NE(run.err.find("B_Tail_Of_A_Dragon"), std::string::npos) << run.err;
  EXPECT_FALSE(std::filesystem::exists(out));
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
