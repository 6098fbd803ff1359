// The bad-input corpus (tests/data/bad/, one damaged file per way a file can be wrong) through every verb
// that reads each kind of file, in-process: each run must exit 1 with one line on stderr naming the file and
// the place in it, and leave no output file behind. A file's role comes from its name's prefix.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <string>
#include <vector>

#include "cli_run.hpp"
#include "rigforge/armature/name_profile.hpp"
#include "rigforge/document/atomic_file.hpp"
#include "support/test_paths.hpp"

namespace rigforge {
namespace {

namespace fs = std::filesystem;

// What a corpus file is read as.
enum class Role { kCharacter, kChainMap, kArmature, kRiggerConfig, kNameProfile };

Role roleOf(const std::string& name) {
  if (name.starts_with("chainmap_")) return Role::kChainMap;
  if (name.starts_with("armature_")) return Role::kArmature;
  if (name.starts_with("config_")) return Role::kRiggerConfig;
  if (name.starts_with("profile_")) return Role::kNameProfile;
  return Role::kCharacter;
}

std::string corpusDir() { return testing::sourcePath("tests/data/bad"); }

// Every corpus file (the generator script aside), sorted by name.
std::vector<std::string> corpusNames() {
  std::vector<std::string> names;
  for (const fs::directory_entry& entry : fs::directory_iterator(corpusDir())) {
    if (entry.path().extension() != ".py") names.push_back(entry.path().filename().string());
  }
  std::sort(names.begin(), names.end());
  return names;
}

// The corpus files that are (`profiles` true) or are not name profiles.
std::vector<std::string> corpusNames(bool profiles) {
  std::vector<std::string> names = corpusNames();
  std::erase_if(names, [&](const std::string& n) { return (roleOf(n) == Role::kNameProfile) != profiles; });
  return names;
}

// One verb run on a corpus file: the arguments and the output it would write if it wrongly succeeded.
struct VerbRun {
  std::string verb;
  std::vector<std::string> arguments;
  std::string output;
};

// The runs for one corpus file, each writing into its own folder under `dir`; valid companions come from
// Debian's assimp test models.
std::vector<VerbRun> runsFor(const std::string& file, Role role, const std::string& dir) {
  const std::string motion = testing::modelPath("BVH/01_01.bvh");
  const std::string character = testing::modelPath("X/BCN_Epileptic.X");
  const std::string mesh = testing::modelPath("OBJ/box.obj");
  std::vector<VerbRun> runs;
  const auto add = [&](const std::string& verb, std::vector<std::string> arguments, const std::string& name) {
    const std::string out = dir + "/" + verb + "/" + name;
    fs::create_directories(dir + "/" + verb);
    for (std::string& argument : arguments) {
      if (argument == "OUT") argument = out;
    }
    arguments.insert(arguments.begin(), verb);
    runs.push_back({verb, std::move(arguments), out});
  };
  switch (role) {
    case Role::kCharacter:
      add("info", {file}, "none");
      add("convert", {file, "OUT"}, "out.glb");
      add("rig", {file, "-o", "OUT"}, "out.glb");
      add("weights", {file, "-o", "OUT"}, "out.glb");
      add("retarget", {"--source", motion, "--target", file, "-o", "OUT"}, "out.glb");
      add("match", {file, motion, "-o", "OUT"}, "map.json");
      add("ik", {file, "--chain", "Hips:Head", "--target", "0,1,0", "-o", "OUT"}, "out.glb");
      add("render", {file, "-o", "OUT"}, "sheet.png");
      break;
    case Role::kChainMap:
      add("retarget", {"--source", motion, "--target", character, "--map", file, "-o", "OUT"}, "out.glb");
      break;
    case Role::kArmature:
      add("ik", {motion, "--armature", file, "--target", "0,1,0", "-o", "OUT"}, "out.glb");
      break;
    case Role::kRiggerConfig:
      add("rig", {mesh, "--rigger", "rignet", "--config", file, "-o", "OUT"}, "out.glb");
      break;
    case Role::kNameProfile:
      break;  // no verb reads a profile file (the built-in ones are compiled in): see BadNameProfile below
  }
  return runs;
}

// True when `line` is `rigforge: <file>:<place>: <message>` with a non-empty place.
bool namesFileAndPlace(const std::string& line, const std::string& file) {
  const std::string head = "rigforge: " + file + ":";
  return line.starts_with(head) && line.size() > head.size() && line[head.size()] != ' ';
}

class BadInput : public ::testing::TestWithParam<std::string> {};
class BadNameProfile : public ::testing::TestWithParam<std::string> {};

TEST(BadInputCorpus, HasAtLeastFortyFilesCoveringEveryReader) {
  const std::vector<std::string> names = corpusNames();
  EXPECT_GE(names.size(), 40u);
  for (const char* prefix : {"gltf_", "glb_", "bvh_", "obj_", "ply_", "off_", "dae_", "stl_", "x_",
                             "chainmap_", "armature_", "config_", "profile_"}) {
    EXPECT_TRUE(
        std::any_of(names.begin(), names.end(), [&](const std::string& n) { return n.starts_with(prefix); }))
        << "no corpus file for " << prefix;
  }
}

TEST_P(BadInput, EveryVerbExitsOneWithOneLineNamingTheFileAndLeavesNoOutput) {
  const std::string name = GetParam();
  const std::string file = corpusDir() + "/" + name;
  const std::string dir = testing::outputDir("bad_input/" + fs::path(name).stem().string());
  for (const VerbRun& run : runsFor(file, roleOf(name), dir)) {
    SCOPED_TRACE(run.verb);
    const testing::CliRun result = testing::runCli(run.arguments);
    EXPECT_EQ(result.exitCode, 1) << result.err;
    EXPECT_EQ(std::count(result.err.begin(), result.err.end(), '\n'), 1) << result.err;
    EXPECT_EQ(result.err.find('\r'), std::string::npos) << result.err;
    EXPECT_TRUE(namesFileAndPlace(result.err, file)) << result.err;
    EXPECT_FALSE(fs::exists(run.output)) << run.output;
    EXPECT_TRUE(fs::is_empty(fs::path(run.output).parent_path())) << "files left in the output folder";
  }
}

TEST_P(BadNameProfile, ParsingFailsWithOneLineNamingTheFileAndPlace) {
  const std::string name = GetParam();
  const std::string file = corpusDir() + "/" + name;
  const Result<std::string> text = readFileText(file);
  ASSERT_TRUE(text.ok()) << text.error().toString();
  const Result<NameProfileFile> profile = parseNameProfile(*text, file);
  ASSERT_FALSE(profile.ok());
  EXPECT_EQ(profile.error().file, file);
  EXPECT_FALSE(profile.error().location.empty()) << profile.error().toString();
  EXPECT_EQ(profile.error().toString().find('\n'), std::string::npos) << profile.error().toString();
}

std::string testName(const ::testing::TestParamInfo<std::string>& info) {
  std::string id = info.param;
  std::replace(id.begin(), id.end(), '.', '_');
  return id;
}

INSTANTIATE_TEST_SUITE_P(Corpus, BadInput, ::testing::ValuesIn(corpusNames(false)), testName);
INSTANTIATE_TEST_SUITE_P(Corpus, BadNameProfile, ::testing::ValuesIn(corpusNames(true)), testName);

}  // namespace
}  // namespace rigforge
