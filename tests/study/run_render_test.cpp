#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "rigforge/io/character_file.hpp"
#include "rigforge/rig/subprocess.hpp"
#include "rigforge/rig/synthetic_humanoid.hpp"
#include "rigforge/study/study_definition.hpp"
#include "rigforge/study/study_run.hpp"
#include "support/gltf_validator.hpp"
#include "support/test_paths.hpp"

namespace rigforge {
namespace {

namespace fs = std::filesystem;

void writeText(const fs::path& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary);
  out << text;
}

// An external retargeter written for the test: RigForge's own CLI without foot contacts, called as another
// tool would be (a separate process given the files).
const char* kToolScript = R"(import subprocess, sys
source, target, output, cli = sys.argv[1:5]
sys.exit(subprocess.call([cli, "retarget", "--source", source, "--target", target, "-o", output,
                          "--no-contacts", "--fps", "30"]))
)";

// A study folder with the tool, a synthetic humanoid character (a second body shape beside BCN_Epileptic)
// and a study of 2 motions × 2 characters × 3 methods.
struct SmallStudy {
  fs::path folder;
  fs::path file;
};

SmallStudy writeSmallStudy(const std::string& name, const std::string& extraMethod = "") {
  SmallStudy small;
  small.folder = testing::outputDir(name);
  writeText(small.folder / "tool.py", kToolScript);
  Result<SyntheticHumanoid> humanoid = generateHumanoid(randomHumanoidParams(5, 0.02f));
  EXPECT_TRUE(humanoid.ok());
  if (humanoid.ok()) {
    EXPECT_TRUE(saveCharacter(toCharacter(*humanoid), (small.folder / "seed5.glb").string()).ok());
  }
  const std::string study = R"({"rigforge": "study", "version": 1, "name": "small", "kind": "retarget",
    "description": "Two CMU motions on two bodies, three methods.",
    "inputs": {"motions": ["{models}/BVH/01_0*.bvh"], "characters": ["{models}/X/BCN_Epileptic.X", "seed5.glb"]},
    "methods": [
      {"name": "two-bone", "retarget": {"bake": {"fps": 30}}},
      {"name": "dls", "retarget": {"ik": {"solver": "dls", "settings": {"damping": 0.1}}, "bake": {"fps": 30}}},
      {"name": "no-contacts tool", "command": ["python3", "{study}/tool.py", "{source}", "{target}", "{output}", ")" +
                            std::string(RIGFORGE_CLI_EXE) + R"("], "timeoutSeconds": 120}
      )" + extraMethod + R"(
    ],
    "report": {"sheetFrames": "0:240:120"}})";
  small.file = small.folder / "small.json";
  writeText(small.file, study);
  return small;
}

StudyPaths modelPaths() {
  StudyPaths paths;
  paths.models = testing::modelPath("");
  return paths;
}

Result<StudyResults> run(const SmallStudy& small, const fs::path& report) {
  Result<StudyDefinition> study = loadStudy(small.file.string(), modelPaths());
  if (!study) return study.error();
  StudyRunOptions options;
  options.reportFolder = report.string();
  return runStudy(*study, options);
}

double meanOf(const StudyResults& results, const std::string& method, const std::string& key) {
  double sum = 0.0;
  int count = 0;
  for (const StudyCellResult& cell : results.cells) {
    if (cell.method != method || !cell.ok || !cell.metrics.count(key)) continue;
    sum += cell.metrics.at(key);
    ++count;
  }
  return count == 0 ? NAN : sum / count;
}

TEST(StudyRun, SmallStudyMeasuresEveryCellWritesTheReportAndReusesCells) {
  const SmallStudy small = writeSmallStudy("study_small");
  const fs::path report = small.folder / "report";
  Result<StudyResults> results = run(small, report);
  ASSERT_TRUE(results.ok()) << results.error().toString();
  ASSERT_EQ(results->cells.size(), 12u);
  for (const StudyCellResult& cell : results->cells) {
    ASSERT_TRUE(cell.ok) << cell.input << " · " << cell.method << ": " << cell.error;
    EXPECT_FALSE(cell.cached);
    EXPECT_TRUE(fs::is_regular_file(report / cell.sheet)) << cell.sheet;
    EXPECT_TRUE(fs::is_regular_file(report / cell.thumbnail)) << cell.thumbnail;
    EXPECT_TRUE(testing::passesGltfValidator((report / cell.output).string()));
    // Every method is measured from its output; only RigForge's own run has IK goals to report.
    EXPECT_TRUE(cell.metrics.count("footSlidingCm") && cell.metrics.count("divergenceMeanDeg"));
    EXPECT_EQ(cell.metrics.count("effectorErrorMeanCm"), cell.method == "no-contacts tool" ? 0u : 1u);
    EXPECT_LT(cell.metrics.at("divergenceMeanDeg"), 15.0) << cell.input << " · " << cell.method;
    EXPECT_LT(cell.metrics.at("boneLengthChangeMaxMm"), 1.0);
  }
  // Planting the feet is what the two native methods do and the tool does not: their sliding is lower.
  EXPECT_LT(meanOf(*results, "two-bone", "footSlidingCm"),
            meanOf(*results, "no-contacts tool", "footSlidingCm"));
  EXPECT_LT(meanOf(*results, "dls", "footSlidingCm"), meanOf(*results, "no-contacts tool", "footSlidingCm"));
  EXPECT_EQ(results->methods, (std::vector<std::string>{"two-bone", "dls", "no-contacts tool"}));
  EXPECT_EQ(results->cells[0].input, "01_01 \u2192 BCN_Epileptic");

  for (const char* file : {"index.html", "results.csv", "results.json"})
    EXPECT_TRUE(fs::is_regular_file(report / file)) << file;
  std::ifstream csv(report / "results.csv");
  int rows = 0;
  for (std::string line; std::getline(csv, line);) ++rows;
  EXPECT_EQ(rows, 13);

  // The page as a reader sees it: no console errors, every chart drawn, every link resolves.
  SubprocessSpec check;
  check.arguments = {"python3", testing::sourcePath("scripts/check-report-in-chromium.py"), report.string()};
  check.timeoutSeconds = 300;
  check.stderrPath = (small.folder / "chromium-check.txt").string();
  Result<SubprocessOutcome> checked = runSubprocess(check);
  ASSERT_TRUE(checked.ok()) << checked.error().toString();
  std::ifstream log(check.stderrPath);
  std::stringstream logText;
  logText << log.rdbuf();
  EXPECT_EQ(checked->exitCode, 0) << logText.str();

  // Run again: every cell is read back with the same figures.
  Result<StudyResults> again = run(small, report);
  ASSERT_TRUE(again.ok()) << again.error().toString();
  for (size_t i = 0; i < again->cells.size(); ++i) {
    EXPECT_TRUE(again->cells[i].cached) << i;
    EXPECT_EQ(again->cells[i].metrics, results->cells[i].metrics) << i;
  }
  // A method whose options change is a new cell; the others are reused.
  std::ifstream in(small.file);
  std::stringstream text;
  text << in.rdbuf();
  std::string changed = text.str();
  changed.replace(changed.find("\"damping\": 0.1"), 14, "\"damping\": 0.2");
  writeText(small.file, changed);
  Result<StudyResults> third = run(small, report);
  ASSERT_TRUE(third.ok()) << third.error().toString();
  int reused = 0;
  for (const StudyCellResult& cell : third->cells) {
    reused += cell.cached ? 1 : 0;
    EXPECT_EQ(cell.cached, cell.method != "dls") << cell.input << " · " << cell.method;
  }
  EXPECT_EQ(reused, 8);
}

TEST(StudyRun, FailingCellsAreRowsOfTheReportNotFailuresOfTheRun) {
  const std::string extra =
      R"json(, {"name": "crashing tool", "command": ["python3", "-c", "import sys; sys.stderr.write('no luck\\n'); sys.exit(3)"]},
      {"name": "slow tool", "command": ["python3", "-c", "import time; time.sleep(30)"], "timeoutSeconds": 0.5},
      {"name": "silent tool", "command": ["python3", "-c", "pass"]})json";
  const SmallStudy small = writeSmallStudy("study_failing", extra);
  Result<StudyDefinition> study = loadStudy(small.file.string(), modelPaths());
  ASSERT_TRUE(study.ok()) << study.error().toString();
  study->motions.resize(1);
  study->characters.resize(1);
  StudyRunOptions options;
  options.reportFolder = (small.folder / "report").string();
  options.sheets = false;
  Result<StudyResults> results = runStudy(*study, options);
  ASSERT_TRUE(results.ok()) << results.error().toString();
  ASSERT_EQ(results->cells.size(), 6u);
  std::map<std::string, const StudyCellResult*> byMethod;
  for (const StudyCellResult& cell : results->cells) byMethod[cell.method] = &cell;
  EXPECT_TRUE(byMethod["two-bone"]->ok);
  EXPECT_FALSE(byMethod["crashing tool"]->ok);
  EXPECT_NE(byMethod["crashing tool"]->error.find("exit code 3"), std::string::npos)
      << byMethod["crashing tool"]->error;
  EXPECT_NE(byMethod["crashing tool"]->error.find("no luck"), std::string::npos);
  EXPECT_FALSE(byMethod["slow tool"]->ok);
  EXPECT_NE(byMethod["slow tool"]->error.find("limit"), std::string::npos) << byMethod["slow tool"]->error;
  EXPECT_FALSE(byMethod["silent tool"]->ok);
  EXPECT_NE(byMethod["silent tool"]->error.find("could not be read"), std::string::npos)
      << byMethod["silent tool"]->error;
  EXPECT_TRUE(byMethod["crashing tool"]->metrics.empty());
  EXPECT_TRUE(fs::is_regular_file(small.folder / "report" / "index.html"));
}

TEST(StudyRun, MissingChartScriptsStopTheRunBeforeAnyCell) {
  const SmallStudy small = writeSmallStudy("study_no_scripts");
  Result<StudyDefinition> study = loadStudy(small.file.string(), modelPaths());
  ASSERT_TRUE(study.ok()) << study.error().toString();
  StudyRunOptions options;
  options.reportFolder = (small.folder / "report").string();
  options.report.scriptsDir = (small.folder / "no-such-folder").string();
  Result<StudyResults> results = runStudy(*study, options);
  ASSERT_FALSE(results.ok());
  EXPECT_NE(results.error().toString().find("setup.sh"), std::string::npos) << results.error().toString();
  EXPECT_FALSE(fs::exists(small.folder / "report" / "cells"));
}

TEST(StudyRun, AnUnknownPrimaryMetricIsRefusedWithItsKey) {
  const SmallStudy small = writeSmallStudy("study_bad_metric");
  Result<StudyDefinition> study = loadStudy(small.file.string(), modelPaths());
  ASSERT_TRUE(study.ok());
  study->primaryMetric = "happiness";
  StudyRunOptions options;
  options.reportFolder = (small.folder / "report").string();
  Result<StudyResults> results = runStudy(*study, options);
  ASSERT_FALSE(results.ok());
  EXPECT_EQ(results.error().location, "/report/primaryMetric");
  EXPECT_NE(results.error().message.find("footSlidingCm"), std::string::npos);
}

}  // namespace
}  // namespace rigforge
