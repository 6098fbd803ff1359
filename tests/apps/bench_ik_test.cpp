#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include <set>

#include "cli.hpp"

namespace rigforge {
namespace {

std::string runCapturing(std::vector<std::string> arguments, int& exitCode) {
  arguments.insert(arguments.begin(), "rigforge");
  std::vector<char*> argv;
  for (std::string& argument : arguments) argv.push_back(argument.data());
  ::testing::internal::CaptureStdout();
  exitCode = cli::run(static_cast<int>(argv.size()), argv.data());
  return ::testing::internal::GetCapturedStdout();
}

TEST(BenchIkVerb, QuickJsonListsEverySolverAndKdl) {
#ifdef RIGFORGE_SANITIZER_BUILD
  GTEST_SKIP()
      << "orocos KDL frees Eigen memory that the ASan build aligns by hand (see tests/CMakeLists.txt)";
#endif
  int exitCode = -1;
  const std::string out = runCapturing({"bench-ik", "--quick", "--json", "--cases", "3"}, exitCode);
  ASSERT_EQ(exitCode, cli::kExitSuccess);
  const nlohmann::json json = nlohmann::json::parse(out);
  std::set<std::string> solvers;
  std::set<int> joints;
  std::set<std::string> sets;
  for (const nlohmann::json& row : json["rows"]) {
    solvers.insert(row["solver"].get<std::string>());
    joints.insert(row["joints"].get<int>());
    sets.insert(row["set"].get<std::string>());
    EXPECT_EQ(row["solves"], 3);
  }
  EXPECT_TRUE(solvers.count("kdl-lma"));
  EXPECT_TRUE(solvers.count("kdl-nr-jl"));
  EXPECT_TRUE(solvers.count("fabrik"));
  EXPECT_TRUE(solvers.count("dls"));
  EXPECT_EQ(joints, (std::set<int>{3, 10}));
  EXPECT_EQ(sets, (std::set<std::string>{"reachable", "unreachable", "tracking"}));
  // The two-bone solver takes only 3-joint chains: skipped on 10 joints and said so.
  ASSERT_FALSE(json["skipped"].empty());
  EXPECT_NE(json["skipped"][0].get<std::string>().find("two-bone"), std::string::npos);
}

TEST(BenchIkVerb, TablePrintsAHeaderAndRows) {
  int exitCode = -1;
  const std::string out = runCapturing({"bench-ik", "--quick", "--no-kdl", "--cases", "2"}, exitCode);
  ASSERT_EQ(exitCode, cli::kExitSuccess);
  EXPECT_NE(out.find("success"), std::string::npos);
  EXPECT_NE(out.find("µs/solve"), std::string::npos);
  EXPECT_EQ(out.find("kdl-lma"), std::string::npos);
  EXPECT_NE(out.find("sdls"), std::string::npos);
}

}  // namespace
}  // namespace rigforge
