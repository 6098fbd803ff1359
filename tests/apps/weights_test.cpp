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

TEST(WeightsVerb, ReweightsBcnEpilepticWithEveryMethod) {
  const std::string dir = testing::outputDir("weights_verb");
  for (const char* method : {"heat", "voxel", "nearest"}) {
    const std::string out = dir + "/bcn_" + method + ".glb";
    const std::string report = dir + "/bcn_" + method + ".json";
    const CliRun run = runCli({"weights", testing::modelPath("X/BCN_Epileptic.X"), "--method", method, "-o",
                               out, "--report", report});
    ASSERT_EQ(run.exitCode, cli::kExitSuccess) << method << ": " << run.err;
    EXPECT_NE(run.out.find(std::string(method) + " weights"), std::string::npos) << run.out;
    EXPECT_TRUE(testing::passesGltfValidator(out)) << method;
    Result<Character> reread = loadCharacter(out);
    ASSERT_TRUE(reread.ok()) << reread.error().toString();
    EXPECT_EQ(reread->skins.size(), 1u);
    EXPECT_FALSE(reread->clips.empty());
    Result<std::string> text = readFileText(report);
    ASSERT_TRUE(text.ok());
    const nlohmann::json json = nlohmann::json::parse(*text);
    ASSERT_EQ(json["skeletons"].size(), 1u);
    EXPECT_EQ(json["skeletons"][0]["method"], method);
    EXPECT_GT(json["skeletons"][0]["vertices"].get<int>(), 1000);
  }
}

TEST(WeightsVerb, SimpleSkinWithEightInfluencesAndBindJoints) {
  const std::string out = testing::outputDir("weights_verb_simple") + "/simple.gltf";
  const CliRun run = runCli({"weights", testing::modelPath("glTF2/simple_skin/simple_skin.gltf"),
                             "--influences", "8", "--joints", "bind", "-o", out});
  ASSERT_EQ(run.exitCode, cli::kExitSuccess) << run.err;
  EXPECT_TRUE(testing::passesGltfValidator(out));
  Result<Character> reread = loadCharacter(out);
  ASSERT_TRUE(reread.ok()) << reread.error().toString();
  ASSERT_FALSE(reread->meshes.empty());
  EXPECT_EQ(reread->meshes[0].primitives[0].influences.perVertex, 8);
}

TEST(WeightsVerb, BadInputAndUsage) {
  const std::string dir = testing::outputDir("weights_verb_errors");
  const std::string bcn = testing::modelPath("X/BCN_Epileptic.X");
  EXPECT_EQ(runCli({"weights", bcn}).exitCode, cli::kExitBadUsage);
  EXPECT_EQ(runCli({"weights", bcn, "--method", "magic", "-o", dir + "/x.glb"}).exitCode, cli::kExitBadUsage);
  EXPECT_EQ(runCli({"weights", bcn, "--influences", "5", "-o", dir + "/x.glb"}).exitCode, cli::kExitBadUsage);
  const CliRun motion = runCli({"weights", testing::modelPath("BVH/01_01.bvh"), "-o", dir + "/x.glb"});
  EXPECT_EQ(motion.exitCode, cli::kExitBadUsage);
  EXPECT_NE(motion.err.find("01_01.bvh"), std::string::npos) << motion.err;
  EXPECT_FALSE(std::filesystem::exists(dir + "/x.glb"));
  const CliRun missing = runCli({"weights", "/nonexistent/a.glb", "-o", dir + "/y.glb"});
  EXPECT_EQ(missing.exitCode, cli::kExitBadInput);
  EXPECT_FALSE(std::filesystem::exists(dir + "/y.glb"));
}

}  // namespace
}  // namespace rigforge
