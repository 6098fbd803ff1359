#include "cli.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "apps/cli_run.hpp"
#include "rigforge/document/atomic_file.hpp"
#include "rigforge/io/character_file.hpp"
#include "support/gltf_validator.hpp"
#include "support/test_paths.hpp"

namespace rigforge {
namespace {

using testing::CliRun;
using testing::runCli;

int lineCount(const std::string& text) {
  return static_cast<int>(std::count(text.begin(), text.end(), '\n'));
}

TEST(Cli, UsageErrorsExitWithTwo) {
  EXPECT_EQ(runCli({}).exitCode, cli::kExitBadUsage);
  EXPECT_EQ(runCli({"frobnicate"}).exitCode, cli::kExitBadUsage);
  EXPECT_EQ(runCli({"info"}).exitCode, cli::kExitBadUsage);
  EXPECT_EQ(runCli({"convert", "a.bvh"}).exitCode, cli::kExitBadUsage);
}

TEST(Cli, EveryVerbHasHelp) {
  for (const char* verb : {"info", "convert", "demo"}) {
    const CliRun run = runCli({verb, "--help"});
    EXPECT_EQ(run.exitCode, cli::kExitSuccess) << verb;
    EXPECT_NE(run.out.find("--"), std::string::npos) << verb;
  }
}

TEST(Cli, MissingFileIsBadInputWithOneLineNamingIt) {
  const CliRun run = runCli({"info", "/nonexistent/walk.bvh"});
  EXPECT_EQ(run.exitCode, cli::kExitBadInput);
  EXPECT_EQ(lineCount(run.err), 1) << run.err;
  EXPECT_NE(run.err.find("/nonexistent/walk.bvh"), std::string::npos);
}

TEST(Cli, InfoJsonDescribesCmuMotion) {
  const CliRun run = runCli({"info", "--json", testing::modelPath("BVH/01_01.bvh")});
  ASSERT_EQ(run.exitCode, cli::kExitSuccess) << run.err;
  const nlohmann::json summary = nlohmann::json::parse(run.out);
  ASSERT_EQ(summary["clips"].size(), 1u);
  EXPECT_EQ(summary["clips"][0]["keys"], 2752);
  EXPECT_NEAR(summary["clips"][0]["fps"].get<double>(), 120.0, 0.5);
  EXPECT_EQ(summary["unit"]["detected"], "cmu");
  EXPECT_GT(summary["height"].get<double>(), 1.2);
  EXPECT_LT(summary["height"].get<double>(), 2.1);
}

TEST(Cli, InfoWorksOnEveryNamedRealFile) {
  for (const char* file : {"BVH/01_01.bvh", "BVH/01_03.bvh", "BVH/Boxing_Toes.bvh", "X/BCN_Epileptic.X",
                           "X/Testwuson.X", "BLEND/HUMAN.blend", "glTF2/simple_skin/simple_skin.gltf",
                           "glTF2/BoxTextured-glTF-Binary/BoxTextured.glb"}) {
    const CliRun run = runCli({"info", testing::modelPath(file)});
    EXPECT_EQ(run.exitCode, cli::kExitSuccess) << file << ": " << run.err;
    EXPECT_NE(run.out.find("skeleton"), std::string::npos) << file;
  }
}

TEST(Cli, ConvertBvhToGlbAndBackPassesTheValidator) {
  const std::string dir = testing::outputDir("cli_convert");
  const std::string glb = dir + "/walk.glb";
  CliRun run = runCli({"convert", testing::modelPath("BVH/01_01.bvh"), glb, "--fps", "30"});
  ASSERT_EQ(run.exitCode, cli::kExitSuccess) << run.err;
  EXPECT_TRUE(testing::passesGltfValidator(glb));
  Result<Character> converted = loadCharacter(glb);
  ASSERT_TRUE(converted.ok()) << converted.error().toString();
  ASSERT_EQ(converted->clips.size(), 1u);
  EXPECT_NEAR(converted->clips[0].estimatedFps(), 30.0f, 0.1f);

  const std::string bvh = dir + "/walk.bvh";
  run = runCli({"convert", glb, bvh, "--rotation-order", "XYZ"});
  ASSERT_EQ(run.exitCode, cli::kExitSuccess) << run.err;
  Result<Character> back = loadCharacter(bvh);
  ASSERT_TRUE(back.ok()) << back.error().toString();
  EXPECT_EQ(back->skeletons[0].jointCount(), converted->skeletons[0].jointCount());
}

TEST(Cli, ConvertScaleAndUnitOverride) {
  const std::string dir = testing::outputDir("cli_scale");
  const std::string glb = dir + "/big.glb";
  const CliRun run =
      runCli({"convert", testing::modelPath("BVH/01_01.bvh"), glb, "--unit", "cm", "--scale", "2"});
  ASSERT_EQ(run.exitCode, cli::kExitSuccess) << run.err;
  const CliRun info = runCli({"info", "--json", glb});
  ASSERT_EQ(info.exitCode, cli::kExitSuccess) << info.err;
  const double height = nlohmann::json::parse(info.out)["height"].get<double>();
  // The CMU figure is about 30 units tall: read as centimetres and doubled it is about 0.6 m.
  EXPECT_GT(height, 0.4);
  EXPECT_LT(height, 0.8);
  EXPECT_TRUE(testing::passesGltfValidator(glb));
}

TEST(Cli, FailedConvertLeavesExistingOutputUntouched) {
  const std::string dir = testing::outputDir("cli_untouched");
  const std::string output = dir + "/keep.glb";
  ASSERT_TRUE(writeFileAtomically(output, "precious").ok());
  const std::string broken = dir + "/broken.bvh";
  ASSERT_TRUE(writeFileAtomically(broken, "HIERARCHY\nROOT Hips\n{\n  OFFSET 0 0 0\n").ok());

  CliRun run = runCli({"convert", broken, output});
  EXPECT_EQ(run.exitCode, cli::kExitBadInput);
  EXPECT_EQ(lineCount(run.err), 1) << run.err;
  EXPECT_NE(run.err.find("broken.bvh"), std::string::npos);

  run = runCli({"convert", testing::modelPath("BVH/01_01.bvh"), output, "--clip", "nope"});
  EXPECT_EQ(run.exitCode, cli::kExitBadUsage);
  EXPECT_NE(run.err.find("01_01"), std::string::npos) << run.err;

  run = runCli({"convert", testing::modelPath("BVH/01_01.bvh"), output, "--unit", "furlong"});
  EXPECT_EQ(run.exitCode, cli::kExitBadUsage);

  EXPECT_EQ(*readFileText(output), "precious");
  EXPECT_EQ(std::distance(std::filesystem::directory_iterator(dir), std::filesystem::directory_iterator()),
            2);
}

}  // namespace
}  // namespace rigforge
