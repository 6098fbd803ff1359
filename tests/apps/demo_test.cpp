#include <gtest/gtest.h>

#include <filesystem>

#include "apps/cli_run.hpp"
#include "cli.hpp"
#include "rigforge/io/character_file.hpp"
#include "support/gltf_validator.hpp"
#include "support/test_paths.hpp"

// The demo verb, in its own test program: it renders, and Mesa's GL contexts leak a little (see
// tests/CMakeLists.txt).
namespace rigforge {
namespace {

using testing::CliRun;
using testing::runCli;

// The demo is the main job: HUMAN.blend rigged, CMU 01_01 put on it, both drawn.
TEST(Cli, DemoRigsTheHumanMeshAndPutsTheWalkOnIt) {
  const std::string dir = testing::outputDir("cli_demo");
  const CliRun run = runCli({"demo", "-o", dir});
  ASSERT_EQ(run.exitCode, cli::kExitSuccess) << run.err;
  const std::string rigged = dir + "/HUMAN.glb";
  const std::string animated = dir + "/HUMAN_01_01.glb";
  for (const std::string& glb : {rigged, animated}) {
    ASSERT_TRUE(std::filesystem::exists(glb)) << glb;
    EXPECT_TRUE(testing::passesGltfValidator(glb)) << glb;
  }
  Result<Character> human = loadCharacter(rigged);
  ASSERT_TRUE(human.ok()) << human.error().toString();
  EXPECT_TRUE(human->clips.empty());
  Result<Character> walking = loadCharacter(animated);
  ASSERT_TRUE(walking.ok()) << walking.error().toString();
  ASSERT_EQ(walking->skins.size(), 1u);
  ASSERT_EQ(walking->clips.size(), 1u);
  EXPECT_EQ(walking->clips[0].maxKeyCount(), 2752);
  EXPECT_NEAR(walking->clips[0].duration(), 2751.0f / 120.0f, 1e-3f);
  ASSERT_EQ(walking->meshes.size(), human->meshes.size());
  EXPECT_EQ(walking->meshes[0].vertexCount(), human->meshes[0].vertexCount());
  EXPECT_EQ(walking->skeletons[0].jointNames, human->skeletons[0].jointNames);
  for (const char* picture : {"/HUMAN_rig.png", "/HUMAN_01_01.png"}) {
    EXPECT_TRUE(std::filesystem::exists(dir + picture)) << picture;
  }
  for (const char* step : {"$ rigforge rig ", "$ rigforge retarget --source ", "$ rigforge render "}) {
    EXPECT_NE(run.out.find(step), std::string::npos) << run.out;
  }
}

TEST(Cli, DemoWithAMissingMeshStopsAtTheFirstStep) {
  const std::string dir = testing::outputDir("cli_demo_missing");
  const CliRun run = runCli({"demo", "--mesh", "/nonexistent/scan.obj", "-o", dir});
  EXPECT_EQ(run.exitCode, cli::kExitBadInput);
  EXPECT_NE(run.err.find("/nonexistent/scan.obj"), std::string::npos) << run.err;
  EXPECT_NE(run.err.find("rigforge rig"), std::string::npos) << run.err;
  EXPECT_TRUE(std::filesystem::is_empty(dir));
}

}  // namespace
}  // namespace rigforge
