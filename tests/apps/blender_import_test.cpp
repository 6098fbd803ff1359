#include <gtest/gtest.h>

#include <algorithm>

#include "apps/cli_run.hpp"
#include "cli.hpp"
#include "rigforge/io/character_file.hpp"
#include "support/blender_inspect.hpp"
#include "support/test_paths.hpp"

namespace rigforge {
namespace {

using testing::CliRun;
using testing::runCli;

// Blender 3.4 is the real client: the demo's animated GLB (HUMAN.blend rigged, CMU 01_01 on it) must come in
// with its armature, every vertex weighted to it through an Armature modifier, and the whole clip as an
// action.
TEST(BlenderImport, DemoKeepsArmatureWeightsAndAction) {
  if (!testing::blenderAvailable()) GTEST_SKIP() << "Blender is not installed (scripts/setup.sh installs it)";
  const std::string dir = testing::outputDir("blender_demo");
  ASSERT_EQ(runCli({"demo", "-o", dir}).exitCode, cli::kExitSuccess);
  const std::string glb = dir + "/HUMAN_01_01.glb";
  Result<Character> character = loadCharacter(glb);
  ASSERT_TRUE(character.ok());

  const nlohmann::json report = testing::inspectWithBlender(glb);
  ASSERT_FALSE(report.contains("error")) << report.dump();
  ASSERT_EQ(report["armatures"].size(), 1u) << report.dump();
  EXPECT_EQ(report["armatures"][0]["bones"].size(), character->skins[0].joints.size());
  ASSERT_EQ(report["meshes"].size(), 1u);
  const nlohmann::json& mesh = report["meshes"][0];
  EXPECT_EQ(mesh["weightedVertices"], mesh["vertices"]);
  EXPECT_GE(mesh["vertexGroups"].get<int>(), 20);
  const auto modifiers = mesh["modifiers"].get<std::vector<std::string>>();
  EXPECT_NE(std::find(modifiers.begin(), modifiers.end(), "ARMATURE"), modifiers.end());
  ASSERT_EQ(report["actions"].size(), 1u);
  // 2752 frames at 120 fps last 22.93 s: 550 frames at Blender's default 24 fps.
  const double lastFrame = report["actions"][0]["frameRange"][1].get<double>();
  EXPECT_NEAR(lastFrame, character->clips[0].duration() * 24.0, 2.0);
  EXPECT_GE(report["actions"][0]["bones"].get<int>(), 20);
}

// A real skinned glTF exported by RigForge imports in Blender like the original does.
TEST(BlenderImport, RoundTrippedSimpleSkinMatchesTheOriginal) {
  if (!testing::blenderAvailable()) GTEST_SKIP() << "Blender is not installed (scripts/setup.sh installs it)";
  const std::string original = testing::modelPath("glTF2/simple_skin/simple_skin.gltf");
  Result<Character> character = loadCharacter(original);
  ASSERT_TRUE(character.ok()) << character.error().toString();
  const std::string exported = testing::outputDir("blender_simple_skin") + "/simple_skin.glb";
  ASSERT_TRUE(saveCharacter(*character, exported).ok());

  const nlohmann::json before = testing::inspectWithBlender(original);
  const nlohmann::json after = testing::inspectWithBlender(exported);
  ASSERT_FALSE(after.contains("error")) << after.dump();
  // simple_skin's nodes have no names; RigForge names them node_N on import, Blender would say Node_N.
  ASSERT_EQ(after["armatures"].size(), before["armatures"].size());
  EXPECT_EQ(after["armatures"][0]["bones"].size(), before["armatures"][0]["bones"].size());
  ASSERT_EQ(after["meshes"].size(), before["meshes"].size());
  EXPECT_EQ(after["meshes"][0]["vertices"], before["meshes"][0]["vertices"]);
  EXPECT_EQ(after["meshes"][0]["weightedVertices"], before["meshes"][0]["weightedVertices"]);
  ASSERT_EQ(after["actions"].size(), before["actions"].size());
  EXPECT_EQ(after["actions"][0]["frameRange"], before["actions"][0]["frameRange"]);
}

// A skeleton without a mesh: CMU's 01_01 converted to GLB must come in as one armature with a bone for every
// joint written (its 31 joints and 7 end sites), no empties, and the whole walk as one action (before bare
// skeletons had a skin, Blender made 38 empties and 31 actions).
TEST(BlenderImport, AConvertedBvhIsOneArmatureWithOneAction) {
  if (!testing::blenderAvailable()) GTEST_SKIP() << "Blender is not installed (scripts/setup.sh installs it)";
  const std::string glb = testing::outputDir("blender_bvh") + "/walk.glb";
  const CliRun run = runCli({"convert", testing::modelPath("BVH/01_01.bvh"), glb});
  ASSERT_EQ(run.exitCode, cli::kExitSuccess) << run.err;
  Result<Character> walk = loadCharacter(glb);
  ASSERT_TRUE(walk.ok()) << walk.error().toString();
  std::vector<std::string> joints = walk->skeletons[0].jointNames;
  ASSERT_EQ(joints.size(), 38u);

  const nlohmann::json report = testing::inspectWithBlender(glb);
  ASSERT_FALSE(report.contains("error")) << report.dump();
  ASSERT_EQ(report["armatures"].size(), 1u) << report.dump();
  std::vector<std::string> bones = report["armatures"][0]["bones"].get<std::vector<std::string>>();
  std::sort(bones.begin(), bones.end());
  std::sort(joints.begin(), joints.end());
  EXPECT_EQ(bones, joints);
  EXPECT_TRUE(report["empties"].empty()) << report["empties"].dump();
  EXPECT_TRUE(report["meshes"].empty()) << report["meshes"].dump();
  ASSERT_EQ(report["actions"].size(), 1u) << report["actions"].dump();
  EXPECT_EQ(report["actions"][0]["bones"].get<size_t>(), walk->clips[0].tracks.size());
  const double lastFrame = report["actions"][0]["frameRange"][1].get<double>();
  EXPECT_NEAR(lastFrame, walk->clips[0].duration() * 24.0, 2.0);
}

}  // namespace
}  // namespace rigforge
