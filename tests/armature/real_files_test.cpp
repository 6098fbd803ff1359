#include <gtest/gtest.h>

#include <map>

#include "armature_print.hpp"
#include "rigforge/armature/skeleton_matching.hpp"
#include "rigforge/io/character_file.hpp"
#include "support/test_paths.hpp"

namespace rigforge {
namespace {

Character load(const std::string& relative) {
  Result<Character> character = loadCharacter(testing::modelPath(relative));
  EXPECT_TRUE(character.ok()) << (character.ok() ? "" : character.error().toString());
  return character.ok() ? std::move(*character) : Character{};
}

ArmatureAnalysis analyzeFile(const std::string& relative) {
  const Character character = load(relative);
  Result<ArmatureAnalysis> analysis = analyzeArmature(character, mainSkeletonIndex(character));
  EXPECT_TRUE(analysis.ok());
  return analysis.ok() ? std::move(*analysis) : ArmatureAnalysis{};
}

// Source effector → (target effector, label).
std::map<std::string, std::pair<std::string, std::string>> pairsOf(const ChainMap& map) {
  std::map<std::string, std::pair<std::string, std::string>> pairs;
  for (const ChainPair& pair : map.pairs)
    pairs[pair.sourceEffector] = {pair.targetEffector, toString(pair.label)};
  return pairs;
}

using Expected = std::vector<std::tuple<std::string, std::string, std::string>>;

void expectPairs(const ChainMap& map, const Expected& expected, const std::string& context) {
  const auto pairs = pairsOf(map);
  for (const auto& [source, target, label] : expected) {
    ASSERT_TRUE(pairs.count(source)) << source << " unmatched\n" << context;
    EXPECT_EQ(pairs.at(source).first, target) << source << "\n" << context;
    EXPECT_EQ(pairs.at(source).second, label) << source << "\n" << context;
  }
}

class RealFiles : public ::testing::Test {
 protected:
  static void SetUpTestSuite() { cmu_ = new ArmatureAnalysis(analyzeFile("BVH/01_01.bvh")); }
  static void TearDownTestSuite() { delete cmu_; }
  static ArmatureAnalysis* cmu_;
};
ArmatureAnalysis* RealFiles::cmu_ = nullptr;

TEST_F(RealFiles, CmuLimbsLabelsAndFrame) {
  const ArmatureAnalysis& a = *cmu_;
  ASSERT_NE(a.profile.profile, nullptr);
  EXPECT_EQ(a.profile.profile->name, "cmu");
  EXPECT_GT(a.frame.up.dot(Vec3::UnitY()), 0.99f);
  EXPECT_GT(a.frame.facing.dot(Vec3::UnitZ()), 0.99f);
  EXPECT_TRUE(a.frame.facingDetected);
  EXPECT_NEAR(a.frame.height, 1.46f, 0.05f);
  ASSERT_EQ(a.limbs.limbs.size(), 11u) << testing::describe(a);
  const std::map<LimbLabel, std::vector<std::string>> expected = {
      {LimbLabel::kSpine, {"Hips"}},
      {LimbLabel::kLegL, {"LHipJoint", "LeftUpLeg", "LeftLeg", "LeftFoot", "LeftToeBase"}},
      {LimbLabel::kNeck, {"Neck", "Neck1", "Head"}},
      {LimbLabel::kArmR, {"RightShoulder", "RightArm", "RightForeArm", "RightHand"}},
      {LimbLabel::kIndexL, {"LeftFingerBase", "LFingers"}},
      {LimbLabel::kThumbR, {"RThumb"}}};
  for (const auto& [label, joints] : expected) {
    const int limb = a.limbs.find(label);
    ASSERT_GE(limb, 0) << toString(label) << "\n" << testing::describe(a);
    std::vector<std::string> names;
    for (int joint : a.limbs.limbs[static_cast<size_t>(limb)].joints) {
      names.push_back(a.jointNames[static_cast<size_t>(joint)]);
    }
    EXPECT_EQ(names, joints) << toString(label);
  }
  const Limb& head = a.limbs.limbs[static_cast<size_t>(a.limbs.find(LimbLabel::kNeck))];
  EXPECT_EQ(a.jointNames[static_cast<size_t>(head.tip)], "Head_End");
}

TEST_F(RealFiles, CmuOntoItself) {
  const ChainMap map = matchSkeletons(*cmu_, *cmu_);
  ASSERT_EQ(map.pairs.size(), 11u);
  for (const ChainPair& pair : map.pairs) {
    EXPECT_EQ(pair.sourceJoints, pair.targetJoints);
    EXPECT_GT(pair.score, 0.9f);
  }
}

TEST_F(RealFiles, CmuOntoBcnEpileptic) {
  const Character character = load("X/BCN_Epileptic.X");
  const ArmatureAnalysis bcn = *analyzeArmature(character, mainSkeletonIndex(character));
  const auto role = [&](const char* name) {
    const auto it = std::find(bcn.jointNames.begin(), bcn.jointNames.end(), name);
    return bcn.limbs.roles[static_cast<size_t>(it - bcn.jointNames.begin())];
  };
  EXPECT_EQ(bcn.profile.profile, nullptr);
  EXPECT_EQ(role("$dummy_root"), JointRole::kRootHelper);
  EXPECT_EQ(role("Torso"), JointRole::kHelper);  // mesh node: no weight, no motion
  EXPECT_EQ(role("B_Jaw"), JointRole::kStub);
  EXPECT_EQ(role("B_Eye_Left"), JointRole::kStub);
  EXPECT_EQ(role("B_PTail2"), JointRole::kChain);
  const ChainMap map = matchSkeletons(*cmu_, bcn);
  const std::string context = testing::describe(bcn);
  expectPairs(map,
              {{"Hips", "B_Root_Pelvis_L", "spine"},
               {"Spine1", "B_Spine4", "spine"},
               {"Head", "B_Neck", "neck"},
               {"LeftHand", "B_Hand_Left", "arm.L"},
               {"RightHand", "B_Hand_Right", "arm.R"},
               {"LeftToeBase", "B_Toe_Left", "leg.L"},
               {"RightToeBase", "B_Toe_Right", "leg.R"},
               {"LThumb", "B_Thumb2_Left", "thumb.L"},
               {"RThumb", "B_Thumb2_Right", "thumb.R"},
               {"LFingers", "B_Finger3_Left", "index.L"},
               {"RFingers", "B_Finger3_Right", "index.R"}},
              context);
  // The pelvis connector and the ponytail have no CMU counterpart.
  ASSERT_EQ(map.unmatchedTarget.size(), 2u);
  EXPECT_EQ(map.unmatchedTarget[0].root, "B_LowerPelvis");
  EXPECT_EQ(map.unmatchedTarget[1].root, "B_PTail1");
  EXPECT_TRUE(map.unmatchedSource.empty());
}

// Testwuson is a four-legged creature: its hind legs take the legs, its forelegs the arms, its front spine
// the spine and its neck the head; the back spine and the tail stay unmatched, and so do CMU's fingers.
TEST_F(RealFiles, CmuOntoTestwusonCreature) {
  const ArmatureAnalysis wuson = analyzeFile("X/Testwuson.X");
  EXPECT_GE(wuson.limbs.find(LimbLabel::kTail), 0) << testing::describe(wuson);
  const ChainMap map = matchSkeletons(*cmu_, wuson);
  expectPairs(map,
              {{"Hips", "Root", "spine"},
               {"LeftToeBase", "HindLeg_L_04", "leg.L"},
               {"RightToeBase", "HindLeg_R_04", "leg.R"},
               {"LeftHand", "ForeLeg_L_05", "arm.L"},
               {"RightHand", "ForeLeg_R_05", "arm.R"},
               {"Spine1", "Spine_Front03", "spine"},
               {"Head", "Neck", "neck"}},
              testing::describe(wuson));
  EXPECT_EQ(map.pairs.size(), 7u);
  EXPECT_EQ(map.unmatchedSource.size(), 4u);
  ASSERT_EQ(map.unmatchedTarget.size(), 2u);
  EXPECT_EQ(map.unmatchedTarget[1].effector, "Tail06");
}

TEST_F(RealFiles, CmuOntoBoxingToes) {
  const ArmatureAnalysis boxing = analyzeFile("BVH/Boxing_Toes.bvh");
  ASSERT_NE(boxing.profile.profile, nullptr);
  EXPECT_EQ(boxing.profile.profile->name, "biovision");
  const ChainMap map = matchSkeletons(*cmu_, boxing);
  expectPairs(map,
              {{"Hips", "Hips", "spine"},
               {"Spine1", "Chest", "spine"},
               {"Head", "Head", "neck"},
               {"LeftHand", "LeftWrist", "arm.L"},
               {"RightHand", "RightWrist", "arm.R"},
               {"LeftToeBase", "LeftToes", "leg.L"},
               {"RightToeBase", "RightToes", "leg.R"}},
              testing::describe(boxing));
  EXPECT_EQ(map.pairs.size(), 7u);
  EXPECT_TRUE(map.unmatchedTarget.empty());
}

TEST(JointUsage, SkinsAndChangingTracks) {
  const Character bcn = load("X/BCN_Epileptic.X");
  const JointUsage usage = computeJointUsage(bcn, 0);
  EXPECT_TRUE(usage.hasSkin);
  EXPECT_TRUE(usage.hasAnimation);
  const Skeleton& skeleton = bcn.skeletons[0];
  EXPECT_TRUE(usage.skinned[static_cast<size_t>(skeleton.findJoint("B_Hand_Left"))]);
  EXPECT_FALSE(usage.skinned[static_cast<size_t>(skeleton.findJoint("Torso"))]);
  EXPECT_TRUE(usage.unused(skeleton.findJoint("Torso")));
  EXPECT_FALSE(usage.unused(skeleton.findJoint("B_Knee_Left")));

  const Character cmu = load("BVH/01_01.bvh");
  const JointUsage motion = computeJointUsage(cmu, 0);
  EXPECT_FALSE(motion.hasSkin);
  EXPECT_TRUE(motion.hasAnimation);
  EXPECT_TRUE(motion.animated[static_cast<size_t>(cmu.skeletons[0].findJoint("LeftLeg"))]);
  EXPECT_FALSE(motion.animated[static_cast<size_t>(cmu.skeletons[0].findJoint("Head_End"))]);
  EXPECT_FALSE(motion.unused(cmu.skeletons[0].findJoint("Head_End")));  // no skin: usage decides nothing
  EXPECT_FALSE(computeJointUsage(cmu, 3).hasAnimation);
}

}  // namespace
}  // namespace rigforge
