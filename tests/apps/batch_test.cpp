#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "cli_run.hpp"
#include "rigforge/io/character_file.hpp"
#include "support/test_paths.hpp"

namespace rigforge {
namespace {

namespace fs = std::filesystem;

std::string writeManifest(const std::string& folder, const std::string& text) {
  const std::string path = folder + "/library.json";
  std::ofstream(path) << text;
  return path;
}

const char* kManifest = R"({"rigforge": "batch", "version": 1, "name": "library",
  "jobs": [{"name": "walks", "retarget": {"motions": ["{models}/BVH/01_0*.bvh"],
            "characters": ["{models}/X/BCN_Epileptic.X"], "output": "out/{character}/{motion}.bvh"}},
           {"name": "glb", "convert": {"inputs": ["out/BCN_Epileptic/01_01.bvh"], "output": "glb/{input}.glb"}}]})";

TEST(BatchVerb, ABadManifestIsAnErrorNamingThePlace) {
  const std::string folder = testing::outputDir("batch_verb_bad");
  const testing::CliRun syntax =
      testing::runCli({"batch", writeManifest(folder, "{\"rigforge\": \"batch\",\n \"version\": 1,,}")});
  EXPECT_EQ(syntax.exitCode, 1);
  EXPECT_NE(syntax.err.find("library.json:2"), std::string::npos) << syntax.err;
  const testing::CliRun key = testing::runCli(
      {"batch", writeManifest(folder, R"({"rigforge": "batch", "version": 1, "jobs": [{"name": "a",
         "rig": {"meshes": ["{models}/OBJ/box.obj"], "output": "o/{mesh}.glb", "influences": 6}}]})")});
  EXPECT_EQ(key.exitCode, 1);
  EXPECT_NE(key.err.find("/jobs/0/rig/influences: expected 4 or 8, found 6"), std::string::npos) << key.err;
  EXPECT_EQ(testing::runCli({"batch", folder + "/none.json"}).exitCode, 1);
  const testing::CliRun shard = testing::runCli(
      {"batch", writeManifest(folder, kManifest), "--models", testing::modelPath(""), "--shard", "4/4"});
  EXPECT_EQ(shard.exitCode, 2);
  EXPECT_NE(shard.err.find("--shard: expected I/N"), std::string::npos) << shard.err;
  EXPECT_FALSE(fs::exists(folder + "/out"));
}

TEST(BatchVerb, DryRunListsTheStagesThenARunMakesThemAndStatusAgrees) {
  const std::string folder = testing::outputDir("batch_verb_run");
  const std::string manifest = writeManifest(folder, kManifest);
  const std::string models = testing::modelPath("");
  const testing::CliRun dry = testing::runCli({"batch", manifest, "--models", models, "--dry-run"});
  ASSERT_EQ(dry.exitCode, 0) << dry.err;
  EXPECT_NE(dry.out.find("stage 0: walks: 01_03 \u2192 BCN_Epileptic -> " + folder +
                         "/out/BCN_Epileptic/01_03.bvh"),
            std::string::npos)
      << dry.out;
  EXPECT_NE(dry.out.find("stage 1: glb: 01_01 -> " + folder + "/glb/01_01.glb"), std::string::npos)
      << dry.out;
  const testing::CliRun before = testing::runCli({"batch", manifest, "--models", models, "--status"});
  EXPECT_NE(before.out.find("library: 3 jobs in 2 stages: 0 done, 0 failed, 0 stale, 3 missing"),
            std::string::npos)
      << before.out;
  const testing::CliRun run = testing::runCli({"batch", manifest, "--models", models});
  ASSERT_EQ(run.exitCode, 0) << run.err;
  EXPECT_NE(run.out.find("3 jobs: 3 done, 0 up to date, 0 failed"), std::string::npos) << run.out;
  EXPECT_TRUE(fs::exists(folder + "/glb/01_01.glb"));
  const testing::CliRun after = testing::runCli({"batch", manifest, "--models", models, "--status"});
  EXPECT_NE(after.out.find("3 done, 0 failed, 0 stale, 0 missing"), std::string::npos) << after.out;
  // A changed output template leaves the old files stale-free and the new ones missing; a deleted record
  // makes its output stale.
  fs::remove(folder + "/out/BCN_Epileptic/01_03.bvh.job.json");
  const testing::CliRun stale = testing::runCli({"batch", manifest, "--models", models, "--status"});
  EXPECT_NE(stale.out.find("2 done, 0 failed, 1 stale, 0 missing"), std::string::npos) << stale.out;
  const testing::CliRun again = testing::runCli({"batch", manifest, "--models", models});
  EXPECT_NE(again.out.find("3 jobs: 1 done, 2 up to date, 0 failed"), std::string::npos) << again.out;
}

TEST(BatchVerb, AFailedJobIsNamedAndTheRunExitsOneAfterTheOthers) {
  const std::string folder = testing::outputDir("batch_verb_failure");
  std::ofstream(folder + "/broken.bvh") << "HIERARCHY\nROOT Hips\n{\n";
  const std::string manifest = writeManifest(folder, R"({"rigforge": "batch", "version": 1, "jobs": [
    {"name": "glb", "convert": {"inputs": ["broken.bvh", "{models}/BVH/01_03.bvh"], "output": "glb/{input}.glb"}}]})");
  const testing::CliRun run = testing::runCli({"batch", manifest, "--models", testing::modelPath("")});
  EXPECT_EQ(run.exitCode, 1);
  EXPECT_NE(run.err.find("failed: glb: broken: " + folder + "/broken.bvh"), std::string::npos) << run.err;
  EXPECT_NE(run.err.find("1 of 2 jobs failed"), std::string::npos) << run.err;
  EXPECT_TRUE(fs::exists(folder + "/glb/01_03.glb"));
  EXPECT_FALSE(fs::exists(folder + "/glb/broken.glb"));
}

TEST(BatchVerb, AGroupsImportSettingsReadItsFilesAsTheVerbsFlagsWould) {
  const std::string folder = testing::outputDir("batch_verb_import");
  const std::string manifest = writeManifest(folder, R"({"rigforge": "batch", "version": 1, "jobs": [
    {"name": "detected", "convert": {"inputs": ["{models}/BVH/01_03.bvh"], "output": "detected/{input}.glb"}},
    {"name": "metres", "convert": {"inputs": ["{models}/BVH/01_03.bvh"], "output": "metres/{input}.glb",
                                   "import": {"unit": "m"}}},
    {"name": "numeric", "convert": {"inputs": ["{models}/BVH/01_03.bvh"], "output": "numeric/{input}.glb",
                                    "import": {"unit": 0.0564, "up": "y"}}}]})");
  const testing::CliRun run = testing::runCli({"batch", manifest, "--models", testing::modelPath("")});
  ASSERT_EQ(run.exitCode, 0) << run.err;
  const auto height = [&](const std::string& file) {
    Result<Character> loaded = loadCharacter(folder + "/" + file);
    EXPECT_TRUE(loaded.ok()) << file;
    const int thigh = loaded ? loaded->skeletons[0].findJoint("LeftUpLeg") : -1;
    EXPECT_GE(thigh, 0) << file;
    return thigh >= 0 ? loaded->skeletons[0].restPose[static_cast<size_t>(thigh)].translation.norm() : 0.0f;
  };
  // CMU's BVH is detected as scaled inches (0.0564 m per unit); read as metres it is 1 / 0.0564 times taller.
  EXPECT_NEAR(height("metres/01_03.glb") / height("detected/01_03.glb"), 1.0f / 0.0564f, 0.05f);
  EXPECT_NEAR(height("numeric/01_03.glb") / height("detected/01_03.glb"), 1.0f, 1e-3f);
  const testing::CliRun bad = testing::runCli(
      {"batch", writeManifest(folder, R"({"rigforge": "batch", "version": 1, "jobs": [{"name": "c",
         "convert": {"inputs": ["{models}/BVH/01_03.bvh"], "output": "o/{input}.glb", "import": {"unit": "furlong"}}}]})"),
       "--models", testing::modelPath("")});
  EXPECT_EQ(bad.exitCode, 1);
  EXPECT_NE(bad.err.find("/jobs/0/convert/import/unit: expected m, cm"), std::string::npos) << bad.err;
}

}  // namespace
}  // namespace rigforge
