#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "cli_run.hpp"
#include "support/test_paths.hpp"

namespace rigforge {
namespace {

namespace fs = std::filesystem;

std::string writeStudy(const std::string& folder, const std::string& text) {
  const std::string path = folder + "/study.json";
  std::ofstream(path) << text;
  return path;
}

// One synthetic humanoid, two native weights methods and an external rigger (the tests' stand-in for
// RigNet, whose three-joint rig is no humanoid: a failed row, not a failed run).
const char* kRigStudy = R"({"rigforge": "study", "version": 1, "name": "rig check", "kind": "rig",
  "inputs": {"meshes": [{"synthetic": {"seeds": [3]}}], "skinFrames": 4, "voxelSize": 0.02},
  "methods": [{"name": "heat", "rig": {"weights": "heat"}}, {"name": "nearest 8", "rig": {"weights": "nearest", "influences": 8}},
              {"name": "stand-in RigNet", "command": ["python3", "RIGGERS/fake_rignet.py", "{mesh}", "{output}"], "timeoutSeconds": 60}]})";

TEST(StudyVerb, RunsARigStudyAndReportsEachMethod) {
  const std::string folder = testing::outputDir("study_verb_rig");
  std::string text = kRigStudy;
  text.replace(text.find("RIGGERS"), 7, testing::sourcePath("tests/data/riggers"));
  const std::string study = writeStudy(folder, text);
  const testing::CliRun run = testing::runCli(
      {"study", study, "-o", folder + "/report", "--no-sheets", "--models", testing::modelPath("")});
  ASSERT_EQ(run.exitCode, 0) << run.err;
  EXPECT_NE(run.out.find("rig check: 3 cells (0 reused, 1 failed)"), std::string::npos) << run.out;
  EXPECT_NE(run.out.find("report: " + folder + "/report/index.html"), std::string::npos) << run.out;
  EXPECT_NE(run.err.find("stand-in RigNet failed"), std::string::npos) << run.err;
  std::ifstream in(folder + "/report/results.json");
  const nlohmann::json results = nlohmann::json::parse(in);
  ASSERT_EQ(results["cells"].size(), 3u);
  for (const nlohmann::json& cell : results["cells"]) {
    if (cell["method"] == "stand-in RigNet") {
      EXPECT_FALSE(cell["ok"].get<bool>());
      continue;
    }
    ASSERT_TRUE(cell["ok"].get<bool>()) << cell.dump();
    EXPECT_LT(cell["metrics"]["jointErrorMeanPercent"].get<double>(), 3.0);
    EXPECT_GT(cell["metrics"]["skinPlacementPercent"].get<double>(), 0.0);
    EXPECT_FALSE(cell["metrics"].contains("skinMeanPercent"));  // no artist skin to judge the weights by
    EXPECT_TRUE(fs::is_regular_file(folder + "/report/" + cell["output"].get<std::string>()));
  }
  // --strict makes the failed row an exit code; every cell is reused, so the run is quick.
  const testing::CliRun strict = testing::runCli({"study", study, "-o", folder + "/report", "--no-sheets",
                                                  "--strict", "--models", testing::modelPath("")});
  EXPECT_EQ(strict.exitCode, 1);
  EXPECT_NE(strict.out.find("(2 reused, 1 failed)"), std::string::npos) << strict.out;
}

TEST(StudyVerb, ABadStudyFileIsAnErrorNamingThePlace) {
  const std::string folder = testing::outputDir("study_verb_bad");
  const testing::CliRun syntax = testing::runCli(
      {"study", writeStudy(folder, "{\"rigforge\": \"study\",\n \"version\": 1,,}"), "-o", folder + "/r"});
  EXPECT_EQ(syntax.exitCode, 1);
  EXPECT_NE(syntax.err.find("study.json:2"), std::string::npos) << syntax.err;
  const testing::CliRun key = testing::runCli(
      {"study",
       writeStudy(
           folder,
           R"({"rigforge": "study", "version": 1, "kind": "rig", "inputs": {"meshes": [{"synthetic": {"seeds": [1]}}]},
                              "methods": [{"name": "a", "rig": {"weights": "paint"}}]})"),
       "-o", folder + "/r"});
  EXPECT_EQ(key.exitCode, 1);
  EXPECT_NE(key.err.find("/methods/0/rig/weights"), std::string::npos) << key.err;
  EXPECT_FALSE(fs::exists(folder + "/r"));
  EXPECT_EQ(testing::runCli({"study", folder + "/none.json", "-o", folder + "/r"}).exitCode, 1);
  EXPECT_EQ(testing::runCli({"study", folder + "/none.json"}).exitCode, 2);  // no -o
}

}  // namespace
}  // namespace rigforge
