#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "cli_run.hpp"
#include "support/test_paths.hpp"

namespace rigforge {
namespace {

TEST(EvalRigVerb, WritesTheReportAndJsonAndPrintsTheTargets) {
  const std::string dir = testing::outputDir("eval_rig_verb");
  const std::string report = dir + "/report.md";
  const std::string json = dir + "/report.json";
  const testing::CliRun run =
      testing::runCli({"eval-rig", "--count", "1", "--seed", "3", "--voxel-size", "0.02", "--frames", "4",
                       "--models", testing::modelPath(""), "--json", json, "-o", report});
  ASSERT_EQ(run.exitCode, 0) << run.err;
  EXPECT_NE(run.out.find("valid rigs 1/1"), std::string::npos) << run.out;
  EXPECT_NE(run.out.find("mean joint error"), std::string::npos);
  std::ifstream markdown(report);
  std::stringstream text;
  text << markdown.rdbuf();
  EXPECT_NE(text.str().find("| seed 3 |"), std::string::npos);
  std::ifstream in(json);
  const nlohmann::json parsed = nlohmann::json::parse(in);
  EXPECT_EQ(parsed["kind"], "rig-evaluation");
  EXPECT_EQ(parsed["summary"]["cases"], 1);
}

TEST(EvalRigVerb, BadOptionsAreErrorsAndMissedTargetsAreNot) {
  EXPECT_NE(testing::runCli({"eval-rig", "--weights", "magic"}).exitCode, 0);
  const testing::CliRun missing =
      testing::runCli({"eval-rig", "--count", "1", "--motion", "/nonexistent.bvh"});
  EXPECT_NE(missing.exitCode, 0);
  EXPECT_NE(missing.err.find("/nonexistent.bvh"), std::string::npos) << missing.err;
  const testing::CliRun none =
      testing::runCli({"eval-rig", "--count", "0", "--models", testing::modelPath("")});
  EXPECT_EQ(none.exitCode, 0) << "no valid rig is a missed target, printed, not an error";
  EXPECT_NE(none.out.find("**not met**"), std::string::npos) << none.out;
}

// BCN_Epileptic's own skin as the reference: each method's target lines, the report and the JSON by region.
TEST(EvalRigVerb, ComparesMethodsWithAFilesOwnSkin) {
  const std::string dir = testing::outputDir("eval_rig_skin_reference");
  const std::string report = dir + "/skin.md";
  const std::string json = dir + "/skin.json";
  const testing::CliRun run =
      testing::runCli({"eval-rig", "--skin-reference", testing::modelPath("X/BCN_Epileptic.X"), "--methods",
                       "heat,heat:c=1:alignment=0,nearest:influences=8", "--frames", "4", "-o", report, "--json", json});
  ASSERT_EQ(run.exitCode, 0) << run.err;
  EXPECT_NE(run.out.find("BCN_Epileptic.X, heat: mean "), std::string::npos) << run.out;
  EXPECT_NE(run.out.find("BCN_Epileptic.X, nearest:influences=8: mean "), std::string::npos) << run.out;
  EXPECT_NE(run.out.find("BCN_Epileptic.X, heat:c=1:alignment=0: mean "), std::string::npos) << run.out;
  std::ifstream markdown(report);
  std::stringstream text;
  text << markdown.rdbuf();
  EXPECT_NE(text.str().find("### BCN_Epileptic.X, heat, by region"), std::string::npos);
  std::ifstream in(json);
  const nlohmann::json parsed = nlohmann::json::parse(in);
  ASSERT_EQ(parsed.size(), 1u);
  EXPECT_EQ(parsed[0]["frames"], 4);
  EXPECT_GT(parsed[0]["methods"][2]["regions"]["thighs"]["vertices"], 100);
}

TEST(EvalRigVerb, SkinReferenceRefusesBadMethodsAndUnskinnedFiles) {
  const testing::CliRun method =
      testing::runCli({"eval-rig", "--skin-reference", testing::modelPath("X/BCN_Epileptic.X"), "--methods",
                       "heat:smooth=x"});
  EXPECT_EQ(method.exitCode, 2) << "a usage error";
  EXPECT_NE(method.err.find("--methods: 'heat:smooth=x': expected KEY=NUMBER"), std::string::npos)
      << method.err;
  const std::string report = testing::outputDir("eval_rig_skin_refused") + "/skin.md";
  const testing::CliRun bare =
      testing::runCli({"eval-rig", "--skin-reference", testing::modelPath("OBJ/box.obj"), "-o", report});
  EXPECT_EQ(bare.exitCode, 1);
  EXPECT_NE(bare.err.find("expected a skinned mesh"), std::string::npos) << bare.err;
  EXPECT_FALSE(std::filesystem::exists(report));
}

}  // namespace
}  // namespace rigforge
