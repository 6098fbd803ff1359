#include "rigforge/armature/chain_map_file.hpp"

#include <gtest/gtest.h>

#include <fstream>

#include "rigforge/armature/skeleton_matching.hpp"
#include "support/humanoid_skeleton.hpp"
#include "support/test_paths.hpp"

namespace rigforge {
namespace {

struct Fixture {
  ArmatureAnalysis source;
  ArmatureAnalysis target;
  ChainMap map;
};

Fixture makeFixture() {
  Fixture f;
  f.source = *analyzeSkeleton(testing::makeHumanoid({}));
  testing::HumanoidSpec other;
  other.seed = 31;
  other.leftArm = false;
  f.target = *analyzeSkeleton(testing::makeHumanoid(other));
  f.map = matchSkeletons(f.source, f.target);
  return f;
}

// A minimal valid document with one pair whose parts can be replaced.
std::string document(const std::string& pair, const std::string& extra = "") {
  return R"({"rigforge": "chain-map", "version": 1, "chains": [)" + pair + "]" + extra + "}";
}
const char* kArmPair =
    R"({"label": "arm.R", "source": {"root": "mixamorig:RightShoulder", "effector": "mixamorig:RightHand"},
        "target": {"root": "mixamorig:RightShoulder", "effector": "mixamorig:RightHand"}})";

TEST(ChainMapFile, RoundTripKeepsPairsScoresAndUnmatched) {
  Fixture f = makeFixture();
  ASSERT_FALSE(f.map.pairs.empty());
  ASSERT_FALSE(f.map.unmatchedSource.empty());
  const std::string path = testing::outputDir("chain_map_round_trip") + "/map.json";
  ASSERT_TRUE(saveChainMap(f.map, path).ok());
  Result<ChainMapFile> file = loadChainMap(path);
  ASSERT_TRUE(file.ok()) << file.error().toString();
  EXPECT_TRUE(file->warnings.empty());
  ChainMap* loaded = &file->map;
  ASSERT_EQ(loaded->pairs.size(), f.map.pairs.size());
  EXPECT_EQ(loaded->unmatchedSource.size(), f.map.unmatchedSource.size());
  EXPECT_EQ(loaded->unmatchedTarget.size(), f.map.unmatchedTarget.size());
  EXPECT_EQ(loaded->source, "humanoid");
  ASSERT_TRUE(resolveChainMap(*loaded, f.source, f.target, path).ok());
  for (size_t i = 0; i < f.map.pairs.size(); ++i) {
    const ChainPair& a = f.map.pairs[i];
    const ChainPair& b = loaded->pairs[i];
    EXPECT_EQ(a.label, b.label);
    EXPECT_EQ(a.sourceJoints, b.sourceJoints);
    EXPECT_EQ(a.targetJoints, b.targetJoints);
    EXPECT_EQ(a.sourceLimb, b.sourceLimb);
    EXPECT_EQ(a.targetLimb, b.targetLimb);
    EXPECT_NEAR(a.score, b.score, 1e-6f);
    EXPECT_NEAR(a.terms.direction, b.terms.direction, 1e-6f);
    EXPECT_EQ(a.terms.name, b.terms.name);
  }
  EXPECT_EQ(*chainMapToText(*loaded), *chainMapToText(f.map));
}

TEST(ChainMapFile, BadValuesAreRejectedWithTheirJsonPath) {
  const auto location = [](const std::string& text) {
    Result<ChainMapFile> map = parseChainMap(text, "map.json");
    EXPECT_FALSE(map.ok());
    return map.ok() ? std::string("(parsed)") : map.error().location;
  };
  EXPECT_EQ(location(R"({"rigforge": "chain-map", "version": 1})"), "/chains");
  EXPECT_EQ(location(R"({"rigforge": "chain-map", "version": 1, "chains": {}})"), "/chains");
  EXPECT_EQ(location(document(R"({"label": "arm.X", "source": {}, "target": {}})")), "/chains/0/label");
  EXPECT_EQ(location(document(R"({"label": "arm.L", "source": {"root": "a"}, "target": {}})")),
            "/chains/0/source/effector");
  EXPECT_EQ(location(document(R"({"label": "arm.L", "source": {"root": "a", "effector": ""},
                                  "target": {"root": "a", "effector": "b"}})")),
            "/chains/0/source/effector");
  EXPECT_EQ(location(document(std::string(kArmPair).replace(1, 0, R"("score": 1.5, )"))), "/chains/0/score");
  EXPECT_EQ(location(document(std::string(kArmPair).replace(1, 0, R"("terms": {"root": "high"}, )"))),
            "/chains/0/terms/root");
  EXPECT_EQ(location(document(kArmPair, R"(, "unmatched": {"source": [{"root": 3}]})")),
            "/unmatched/source/0/root");
  EXPECT_EQ(location(R"({"rigforge": "chain-map", "version": 7, "chains": []})"), "/version");
  EXPECT_EQ(location(R"({"rigforge": "armature", "version": 1, "chains": []})"), "/rigforge");
}

TEST(ChainMapFile, UnknownKeysAreWarned) {
  Result<ChainMapFile> map = parseChainMap(
      document(std::string(kArmPair).replace(1, 0, R"("colour": "red", )"), R"(, "comment": "edited")"),
      "map.json");
  ASSERT_TRUE(map.ok()) << map.error().toString();
  const std::vector<std::string>& warnings = map->warnings;
  ASSERT_EQ(warnings.size(), 2u);
  EXPECT_NE(warnings[0].find("/chains/0/colour"), std::string::npos);
  EXPECT_NE(warnings[1].find("/comment"), std::string::npos);
}

TEST(ChainMapFile, ResolvingChecksJointsAndChains) {
  const Fixture f = makeFixture();
  const auto resolve = [&](const std::string& pair) {
    Result<ChainMapFile> map = parseChainMap(document(pair), "map.json");
    EXPECT_TRUE(map.ok());
    return resolveChainMap(map->map, f.source, f.target, "map.json");
  };
  EXPECT_TRUE(resolve(kArmPair).ok());
  // The target has no left arm.
  std::string missing = kArmPair;
  missing.replace(missing.rfind("RightShoulder"), 13, "LeftShoulder");
  const Status absent = resolve(missing);
  ASSERT_FALSE(absent.ok());
  EXPECT_EQ(absent.error().location, "/chains/0/target/root");
  EXPECT_NE(absent.error().message.find("mixamorig:LeftShoulder"), std::string::npos);
  // An effector that does not descend from the root.
  std::string notChain = kArmPair;
  notChain.replace(notChain.find("RightHand"), 9, "LeftHand");
  const Status broken = resolve(notChain);
  ASSERT_FALSE(broken.ok());
  EXPECT_EQ(broken.error().location, "/chains/0/source/effector");
  // A chain used twice.
  const Status twice = resolve(std::string(kArmPair) + "," + kArmPair);
  ASSERT_FALSE(twice.ok());
  EXPECT_EQ(twice.error().location, "/chains/1/source");
  // An edited chain that is not an extracted limb still resolves, with limb index -1.
  Result<ChainMapFile> partialFile = parseChainMap(
      document(
          R"({"label": "arm.R", "source": {"root": "mixamorig:RightArm", "effector": "mixamorig:RightForeArm"},
                   "target": {"root": "mixamorig:RightArm", "effector": "mixamorig:RightHand"}})"),
      "map.json");
  ASSERT_TRUE(partialFile.ok());
  ChainMap* partial = &partialFile->map;
  ASSERT_TRUE(resolveChainMap(*partial, f.source, f.target).ok());
  EXPECT_EQ(partial->pairs[0].sourceJoints.size(), 2u);
  EXPECT_EQ(partial->pairs[0].targetJoints.size(), 3u);
  EXPECT_EQ(partial->pairs[0].sourceLimb, -1);
}

TEST(ChainMapFile, SavingIntoAMissingFolderFailsCleanly) {
  const Fixture f = makeFixture();
  const Status status =
      saveChainMap(f.map, testing::outputDir("chain_map_bad_path") + "/no/such/dir/map.json");
  EXPECT_FALSE(status.ok());
  EXPECT_EQ(loadChainMap(testing::outputDir("chain_map_missing") + "/absent.json").error().code,
            ErrorCode::kIo);
}

}  // namespace
}  // namespace rigforge
