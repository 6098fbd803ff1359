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

}  // namespace
}  // namespace rigforge
