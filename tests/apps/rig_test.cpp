#include <gtest/gtest.h>

#include <filesystem>
#include <nlohmann/json.hpp>

#include "apps/cli_run.hpp"
#include "cli.hpp"
#include "rigforge/document/atomic_file.hpp"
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
  ASSERT_EQ(json["foundFrom"].size(), 23u) << "what each joint was placed from, in the joints' order";
  EXPECT_NE(json["foundFrom"][15].get<std::string>().find("thigh's line"), std::string::npos)
      << json["joints"][15] << ": " << json["foundFrom"][15];
  EXPECT_FALSE(json["preparation"].empty());
  EXPECT_GE(json["humanoid"]["score"].get<float>(), json["humanoid"]["threshold"].get<float>());
  EXPECT_EQ(json["humanoid"]["legs"], 2);
  EXPECT_EQ(json["humanoid"]["cues"].size(), 6u);
  EXPECT_EQ(json["placement"]["normalized"], false);
  EXPECT_EQ(json["placement"]["translationMetres"].size(), 3u);
  EXPECT_TRUE(json["placement"]["turnDegrees"].is_number());
  EXPECT_NE(run.out.find("humanoid confidence"), std::string::npos) << run.out;
  EXPECT_NE(run.out.find("rigged in place"), std::string::npos) << run.out;
}

TEST(RigVerb, ASpiderIsRefusedUnlessForced) {
  const std::string folder = testing::outputDir("rig_verb_spider");
  const std::string out = folder + "/spider.glb";
  const std::string report = folder + "/report.json";
  const std::string spider = testing::modelPath("OBJ/spider.obj");
  const CliRun refused = runCli({"rig", spider, "-o", out, "--weights", "nearest"});
  EXPECT_EQ(refused.exitCode, cli::kExitBadInput);
  EXPECT_NE(refused.err.find("spider.obj"), std::string::npos) << refused.err;
  EXPECT_NE(refused.err.find("expected a humanoid (one head, two arms, two legs), found"), std::string::npos)
      << refused.err;
  EXPECT_NE(refused.err.find("--force"), std::string::npos) << refused.err;
  EXPECT_FALSE(std::filesystem::exists(out));

  const CliRun forced =
      runCli({"rig", spider, "-o", out, "--weights", "nearest", "--force", "--report", report});
  ASSERT_EQ(forced.exitCode, cli::kExitSuccess) << forced.err;
  EXPECT_NE(forced.err.find("warning: rigged as forced although expected a humanoid"), std::string::npos)
      << forced.err;
  Result<std::string> text = readFileText(report);
  ASSERT_TRUE(text);
  const nlohmann::json json = nlohmann::json::parse(*text);
  EXPECT_LT(json["humanoid"]["score"].get<float>(), json["humanoid"]["threshold"].get<float>());
}

TEST(RigVerb, NormalizeReportsTheTransformItApplied) {
  const std::string folder = testing::outputDir("rig_verb_normalize");
  const std::string out = folder + "/human.glb";
  const std::string report = folder + "/report.json";
  const CliRun run = runCli({"rig", testing::modelPath("BLEND/HUMAN.blend"), "-o", out, "--weights",
                             "nearest", "--normalize", "--report", report});
  ASSERT_EQ(run.exitCode, cli::kExitSuccess) << run.err;
  EXPECT_NE(run.out.find("normalized: the body"), std::string::npos) << run.out;
  Result<std::string> text = readFileText(report);
  ASSERT_TRUE(text);
  const nlohmann::json json = nlohmann::json::parse(*text);
  EXPECT_EQ(json["placement"]["normalized"], true);
  Result<Character> rigged = loadCharacter(out);
  ASSERT_TRUE(rigged) << rigged.error().toString();
  float lowest = INFINITY;
  for (const Mesh& mesh : rigged->meshes) {
    for (const Primitive& primitive : mesh.primitives) {
      for (const Vec3& p : primitive.positions) lowest = std::min(lowest, p.y());
    }
  }
  EXPECT_NEAR(lowest, 0.0f, 0.01f) << "feet on y = 0 at the origin";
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
