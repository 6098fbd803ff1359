#include <gtest/gtest.h>

#include <filesystem>
#include <nlohmann/json.hpp>

#include "apps/cli_run.hpp"
#include "cli.hpp"
#include "rigforge/io/atomic_file.hpp"
#include "rigforge/io/character_file.hpp"
#include "support/gltf_validator.hpp"
#include "support/test_paths.hpp"

namespace rigforge {
namespace {

using testing::CliRun;
using testing::runCli;

TEST(RigVerb, RigsHumanBlendIntoAValidSkinnedGlb) {
  const std::string folder = testing::outputDir("rig_verb_human");
  const std::string out = folder + "/human.glb";
  const std::string report = folder + "/report.json";
  const CliRun run = runCli({"rig", testing::modelPath("BLEND/HUMAN.blend"), "-o", out, "--weights",
                             "nearest", "--report", report});
  ASSERT_EQ(run.exitCode, cli::kExitSuccess) << run.err;
  EXPECT_NE(run.out.find("23 joints"), std::string::npos) << run.out;
  EXPECT_TRUE(testing::passesGltfValidator(out));
  Result<Character> rigged = loadCharacter(out);
  ASSERT_TRUE(rigged) << rigged.error().toString();
  ASSERT_FALSE(rigged->skins.empty());
  const Skeleton& skeleton = rigged->skeletons[rigged->skins[0].skeleton];
  EXPECT_GE(skeleton.findJoint("LeftForeArm"), 0);
  EXPECT_GE(skeleton.findJoint("RightUpLeg"), 0);
  Result<std::string> text = readFileText(report);
  ASSERT_TRUE(text);
  const nlohmann::json json = nlohmann::json::parse(*text);
  EXPECT_EQ(json["rigger"], "native");
  EXPECT_EQ(json["joints"].size(), 23u);
  EXPECT_FALSE(json["preparation"].empty());
}

TEST(RigVerb, ProfileRenamesTheJoints) {
  const std::string out = testing::outputDir("rig_verb_vrm") + "/human.glb";
  const CliRun run = runCli({"rig", testing::modelPath("BLEND/HUMAN.blend"), "-o", out, "--weights",
                             "nearest", "--profile", "vrm"});
  ASSERT_EQ(run.exitCode, cli::kExitSuccess) << run.err;
  Result<Character> rigged = loadCharacter(out);
  ASSERT_TRUE(rigged) << rigged.error().toString();
  const Skeleton& skeleton = rigged->skeletons[rigged->skins[0].skeleton];
  EXPECT_GE(skeleton.findJoint("leftLowerArm"), 0);
  EXPECT_GE(skeleton.findJoint("hips"), 0);
}

TEST(RigVerb, AnExternalRiggerFromTheConfigFile) {
  const std::string folder = testing::outputDir("rig_verb_external");
  const std::string config = folder + "/riggers.json";
  const nlohmann::json document = {
      {"rigforge", "config"},
      {"version", 1},
      {"riggers",
       {{{"name", "fake-rignet"},
         {"command",
          {"python3", testing::sourcePath("tests/data/riggers/fake_rignet.py"), "{mesh}", "{output}"}},
         {"timeoutSeconds", 60}}}}};
  ASSERT_TRUE(writeFileAtomically(config, document.dump()));
  const std::string out = folder + "/human.glb";
  const CliRun run = runCli({"rig", testing::modelPath("BLEND/HUMAN.blend"), "-o", out, "--rigger",
                             "fake-rignet", "--config", config});
  ASSERT_EQ(run.exitCode, cli::kExitSuccess) << run.err;
  EXPECT_NE(run.out.find("3 joints"), std::string::npos) << run.out;
  EXPECT_TRUE(testing::passesGltfValidator(out));
}

TEST(RigVerb, BadInputFailsCleanlyAndWritesNothing) {
  const std::string folder = testing::outputDir("rig_verb_bad");
  const std::string out = folder + "/out.glb";
  EXPECT_EQ(runCli({"rig", folder + "/missing.obj", "-o", out}).exitCode, cli::kExitBadInput);
  EXPECT_EQ(
      runCli({"rig", testing::modelPath("BLEND/HUMAN.blend"), "-o", out, "--weights", "magic"}).exitCode,
      cli::kExitBadUsage);
  EXPECT_EQ(
      runCli({"rig", testing::modelPath("BLEND/HUMAN.blend"), "-o", out, "--profile", "klingon"}).exitCode,
      cli::kExitBadUsage);
  const CliRun unknown =
      runCli({"rig", testing::modelPath("BLEND/HUMAN.blend"), "-o", out, "--rigger", "rignet"});
  EXPECT_EQ(unknown.exitCode, cli::kExitBadUsage);
  EXPECT_NE(unknown.err.find("--config"), std::string::npos);
  // A skeleton without a mesh (BVH) has nothing to rig.
  const CliRun motion = runCli({"rig", testing::modelPath("BVH/01_01.bvh"), "-o", out});
  EXPECT_EQ(motion.exitCode, cli::kExitBadInput);
  EXPECT_NE(motion.err.find("mesh"), std::string::npos) << motion.err;
  EXPECT_FALSE(std::filesystem::exists(out));
}

}  // namespace
}  // namespace rigforge
