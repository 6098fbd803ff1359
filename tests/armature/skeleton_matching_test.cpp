#include "rigforge/armature/skeleton_matching.hpp"

#include <gtest/gtest.h>

#include <map>

#include "armature_print.hpp"
#include "support/humanoid_skeleton.hpp"

namespace rigforge {
namespace {

using testing::HumanoidSpec;
using testing::Naming;

ArmatureAnalysis analyzeSpec(const HumanoidSpec& spec) {
  Result<ArmatureAnalysis> analysis = analyzeSkeleton(testing::makeHumanoid(spec));
  EXPECT_TRUE(analysis.ok());
  return *analysis;
}

// Source effector name → target effector name, the names without "mixamorig:".
std::map<std::string, std::string> effectorPairs(const ChainMap& map) {
  const auto strip = [](const std::string& name) {
    const size_t colon = name.find(':');
    return colon == std::string::npos ? name : name.substr(colon + 1);
  };
  std::map<std::string, std::string> pairs;
  for (const ChainPair& pair : map.pairs) pairs[strip(pair.sourceEffector)] = strip(pair.targetEffector);
  return pairs;
}

std::string dump(const ChainMap& map) {
  std::string text;
  for (const ChainPair& pair : map.pairs) {
    text += std::string(toString(pair.label)) + ": " + pair.sourceRoot + ".." + pair.sourceEffector + " -> " +
            pair.targetRoot + ".." + pair.targetEffector + " " + std::to_string(pair.score) + "\n";
  }
  return text;
}

// Same builder, same joint order: the chains must start at the same joint index. Without names, end sites
// are not recognised, so the target chain may run one joint further (to the end site).
void expectSameChain(const ChainPair& pair, const std::string& what) {
  ASSERT_FALSE(pair.sourceJoints.empty());
  EXPECT_EQ(pair.sourceJoints.front(), pair.targetJoints.front()) << what;
  const int extra = static_cast<int>(pair.targetJoints.size()) - static_cast<int>(pair.sourceJoints.size());
  EXPECT_TRUE(extra == 0 || extra == 1) << what;
  EXPECT_EQ(pair.targetJoints[pair.sourceJoints.size() - 1], pair.sourceJoints.back()) << what;
}

TEST(SkeletonMatching, SelfMatchIsTheIdentityWithFullScores) {
  const ArmatureAnalysis a = analyzeSpec({});
  const ChainMap map = matchSkeletons(a, a);
  ASSERT_EQ(map.pairs.size(), a.limbs.limbs.size());
  EXPECT_TRUE(map.unmatchedSource.empty());
  EXPECT_TRUE(map.unmatchedTarget.empty());
  for (const ChainPair& pair : map.pairs) {
    EXPECT_EQ(pair.sourceLimb, pair.targetLimb);
    EXPECT_EQ(pair.sourceJoints, pair.targetJoints);
    EXPECT_GT(pair.score, 0.9f);
    EXPECT_FLOAT_EQ(pair.terms.effector, 1.0f);
    EXPECT_FLOAT_EQ(pair.terms.name, 1.0f);
  }
}

TEST(SkeletonMatching, SurvivesOtherUpAxisFacingScaleAndNames) {
  const ArmatureAnalysis source = analyzeSpec({});
  HumanoidSpec zUp;
  zUp.seed = 21;
  zUp.orientation = testing::zUpOrientation();
  zUp.scale = 0.6f;
  zUp.naming = Naming::kMeaningless;
  HumanoidSpec facing;
  facing.seed = 22;
  facing.orientation = testing::facingMinusX();
  facing.scale = 1.3f;
  for (const HumanoidSpec& spec : {zUp, facing}) {
    const ArmatureAnalysis target = analyzeSpec(spec);
    const ChainMap map = matchSkeletons(source, target);
    for (const ChainPair& pair : map.pairs) {
      expectSameChain(pair, dump(map));
      EXPECT_GT(pair.score, 0.75f);
    }
    EXPECT_EQ(map.pairs.size(), source.limbs.limbs.size()) << dump(map);
  }
}

TEST(SkeletonMatching, MirroredBodyPairsLeftWithLeftWhateverTheNames) {
  const ArmatureAnalysis source = analyzeSpec({});
  HumanoidSpec mirrored;
  mirrored.seed = 23;
  mirrored.mirrored = true;
  const std::map<std::string, std::string> pairs =
      effectorPairs(matchSkeletons(source, analyzeSpec(mirrored)));
  // The mirror's joint called "RightHand" is on the left of its body.
  EXPECT_EQ(pairs.at("LeftHand"), "RightHand");
  EXPECT_EQ(pairs.at("RightToeBase"), "LeftToeBase");
  EXPECT_EQ(pairs.at("LeftHandThumb3"), "RightHandThumb3");
  EXPECT_EQ(pairs.at("Head"), "Head");
}

TEST(SkeletonMatching, DifferentSpinesMissingArmAndTail) {
  HumanoidSpec two;
  two.seed = 24;
  two.spineJoints = 2;
  HumanoidSpec four;
  four.seed = 25;
  four.spineJoints = 4;
  four.naming = Naming::kMeaningless;
  const ArmatureAnalysis a = analyzeSpec(two);
  const ArmatureAnalysis b = analyzeSpec(four);
  const ChainMap spines = matchSkeletons(a, b);
  const ChainPair* spine = nullptr;
  for (const ChainPair& pair : spines.pairs) {
    if (pair.sourceJoints.size() == 2 && pair.label == LimbLabel::kSpine) spine = &pair;
  }
  ASSERT_NE(spine, nullptr) << dump(spines);
  EXPECT_EQ(spine->targetJoints.size(), 4u);
  EXPECT_EQ(spines.pairs.size(), a.limbs.limbs.size()) << dump(spines);

  HumanoidSpec oneArm;
  oneArm.seed = 26;
  oneArm.leftArm = false;
  oneArm.tail = true;
  const ArmatureAnalysis full = analyzeSpec({});
  const ChainMap map = matchSkeletons(full, analyzeSpec(oneArm));
  const std::map<std::string, std::string> pairs = effectorPairs(map);
  EXPECT_EQ(pairs.count("LeftHand"), 0u) << dump(map);
  EXPECT_EQ(pairs.count("LeftHandThumb3"), 0u) << dump(map);
  EXPECT_EQ(pairs.at("RightHand"), "RightHand") << dump(map);
  EXPECT_EQ(pairs.at("RightHandPinky3"), "RightHandPinky3") << dump(map);
  EXPECT_EQ(pairs.at("LeftToeBase"), "LeftToeBase") << dump(map);
  EXPECT_EQ(map.unmatchedSource.size(), 6u);  // the left arm and its five fingers
  ASSERT_EQ(map.unmatchedTarget.size(), 1u);  // the tail
  EXPECT_EQ(map.unmatchedTarget[0].effector, "mixamorig:Tail4");
}

TEST(SkeletonMatching, ThesisEquationAloneStillPairsTheMainLimbs) {
  const ArmatureAnalysis source = analyzeSpec({});
  HumanoidSpec other;
  other.seed = 27;
  other.naming = Naming::kMeaningless;
  MatchOptions thesis;
  thesis.weights = MatchWeights{1.0f, 1.0f, 2.0f, 0.0f, 0.0f, 0.0f, 0.0f, 0.0f};
  thesis.distanceScale = 1.0f;
  thesis.threshold = 0.5f;
  const ChainMap map = matchSkeletons(source, analyzeSpec(other), thesis);
  for (const ChainPair& pair : map.pairs) {
    expectSameChain(pair, dump(map));
    EXPECT_EQ(pair.terms.name, -1.0f);
  }
  EXPECT_EQ(map.pairs.size(), source.limbs.limbs.size()) << dump(map);
}

TEST(SkeletonMatching, ScoresStayInRangeAndThresholdDropsPairs) {
  const ArmatureAnalysis a = analyzeSpec({});
  HumanoidSpec other;
  other.seed = 28;
  const ArmatureAnalysis b = analyzeSpec(other);
  for (size_t i = 0; i < a.limbs.limbs.size(); ++i) {
    for (size_t j = 0; j < b.limbs.limbs.size(); ++j) {
      const MatchTerms t = scoreChains(a, static_cast<int>(i), b, static_cast<int>(j));
      for (float value :
           {t.effector, t.root, t.direction, t.length, t.connectivity, t.symmetry, t.label, t.name}) {
        EXPECT_GE(value, 0.0f);
        EXPECT_LE(value, 1.0f);
      }
    }
  }
  MatchOptions strict;
  strict.threshold = 1.01f;
  const ChainMap none = matchSkeletons(a, b, strict);
  EXPECT_TRUE(none.pairs.empty());
  EXPECT_EQ(none.unmatchedSource.size(), a.limbs.limbs.size());
}

}  // namespace
}  // namespace rigforge
