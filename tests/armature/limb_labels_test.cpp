#include <gtest/gtest.h>

#include <map>

#include "armature_print.hpp"
#include "rigforge/armature/armature_analysis.hpp"
#include "support/humanoid_skeleton.hpp"

namespace rigforge {
namespace {

using testing::HumanoidSpec;
using testing::makeHumanoid;
using testing::Naming;

ArmatureAnalysis analyze(const HumanoidSpec& spec, const ArmatureOptions& options = {}) {
  Result<ArmatureAnalysis> analysis = analyzeSkeleton(makeHumanoid(spec), {}, options);
  EXPECT_TRUE(analysis.ok());
  return *analysis;
}

// Label of the limb that contains the joint whose name ends with `suffix`.
std::string labelAt(const ArmatureAnalysis& analysis, const std::string& suffix) {
  for (size_t j = 0; j < analysis.jointNames.size(); ++j) {
    const std::string& name = analysis.jointNames[j];
    if (name.size() >= suffix.size() &&
        name.compare(name.size() - suffix.size(), suffix.size(), suffix) == 0) {
      const int limb = analysis.limbs.limbOfJoint[j];
      return limb < 0 ? "none" : toString(analysis.limbs.limbs[static_cast<size_t>(limb)].label);
    }
  }
  return "missing";
}

std::map<std::string, int> labelCounts(const ArmatureAnalysis& analysis) {
  std::map<std::string, int> counts;
  for (const Limb& limb : analysis.limbs.limbs) ++counts[toString(limb.label)];
  return counts;
}

// The labels of the standard humanoid: expected joint → label, with the joint order of HumanoidBuilder.
void expectStandardLabels(const ArmatureAnalysis& a, bool sidesSwapped = false) {
  const std::string l = sidesSwapped ? "R" : "L";
  const std::string r = sidesSwapped ? "L" : "R";
  EXPECT_EQ(labelAt(a, "Hips"), "spine") << testing::describe(a);
  EXPECT_EQ(labelAt(a, "Spine1"), "spine") << testing::describe(a);
  EXPECT_EQ(labelAt(a, "Head"), "neck") << testing::describe(a);
  EXPECT_EQ(labelAt(a, "LeftForeArm"), "arm." + l) << testing::describe(a);
  EXPECT_EQ(labelAt(a, "RightForeArm"), "arm." + r) << testing::describe(a);
  EXPECT_EQ(labelAt(a, "LeftLeg"), "leg." + l) << testing::describe(a);
  EXPECT_EQ(labelAt(a, "RightFoot"), "leg." + r) << testing::describe(a);
  EXPECT_EQ(labelAt(a, "LeftHandThumb2"), "thumb." + l) << testing::describe(a);
  EXPECT_EQ(labelAt(a, "LeftHandIndex2"), "index." + l) << testing::describe(a);
  EXPECT_EQ(labelAt(a, "RightHandMiddle3"), "middle." + r) << testing::describe(a);
  EXPECT_EQ(labelAt(a, "RightHandRing1"), "ring." + r) << testing::describe(a);
  EXPECT_EQ(labelAt(a, "LeftHandPinky1"), "pinky." + l) << testing::describe(a);
}

TEST(LimbLabels, StandardHumanoidByNamesAndByGeometry) {
  const ArmatureAnalysis named = analyze({});
  ASSERT_NE(named.profile.profile, nullptr);
  EXPECT_EQ(named.profile.profile->name, "mixamo");
  expectStandardLabels(named);
  ArmatureOptions geometryOnly;
  geometryOnly.useNames = false;
  expectStandardLabels(analyze({}, geometryOnly));
  EXPECT_EQ(labelCounts(named).at("arm.L"), 1);
  EXPECT_EQ(labelAt(named, "HeadTop_End"), "none");
}

TEST(LimbLabels, FrameDetectedForZUpAndOtherFacings) {
  HumanoidSpec zUp;
  zUp.seed = 3;
  zUp.orientation = testing::zUpOrientation();
  const ArmatureAnalysis a = analyze(zUp);
  EXPECT_GT(a.frame.up.dot(Vec3::UnitZ()), 0.99f) << testing::describe(a);
  EXPECT_GT(a.frame.facing.dot(-Vec3::UnitY()), 0.99f) << testing::describe(a);
  EXPECT_TRUE(a.frame.upDetected);
  EXPECT_TRUE(a.frame.facingDetected);
  expectStandardLabels(a);

  HumanoidSpec facing;
  facing.seed = 4;
  facing.orientation = testing::facingMinusX();
  facing.naming = Naming::kMeaningless;
  const ArmatureAnalysis b = analyze(facing);
  EXPECT_EQ(b.profile.profile, nullptr);
  EXPECT_GT(b.frame.facing.dot(-Vec3::UnitX()), 0.99f) << testing::describe(b);
  EXPECT_GT(b.frame.left.dot(Vec3::UnitZ()), 0.99f) << testing::describe(b);
  EXPECT_NEAR(b.frame.height, 1.87f, 0.2f);
}

TEST(LimbLabels, SidesComeFromTheBodyNotFromSwappedNames) {
  HumanoidSpec swapped;
  swapped.seed = 5;
  swapped.naming = Naming::kSwapped;
  const ArmatureAnalysis a = analyze(swapped);
  ASSERT_NE(a.profile.profile, nullptr);
  // "LeftForeArm" hangs on the right side of this body.
  expectStandardLabels(a, true);

  HumanoidSpec mirrored;
  mirrored.seed = 6;
  mirrored.mirrored = true;
  expectStandardLabels(analyze(mirrored), true);
}

// A rig fitted to a mesh without feet: the toe joints sit just above the ankles, a touch behind them, and the
// shins lean back. Such faint toes must not turn the body round; the names decide.
TEST(LimbLabels, FaintToesLeaveTheFacingToTheNames) {
  HumanoidSpec spec;
  spec.seed = 10;
  spec.endSites = false;
  Skeleton skeleton = makeHumanoid(spec);
  for (const char* side : {"Left", "Right"}) {
    const int toe = skeleton.findJoint("mixamorig:" + std::string(side) + "ToeBase");
    const int foot = skeleton.findJoint("mixamorig:" + std::string(side) + "Foot");
    ASSERT_GE(toe, 0);
    ASSERT_GE(foot, 0);
    skeleton.restPose[toe].translation = Vec3(0.0f, 0.03f, 0.003f);
    skeleton.restPose[foot].translation += Vec3(0.0f, 0.0f, -0.013f);
  }
  Result<ArmatureAnalysis> analysis = analyzeSkeleton(skeleton);
  ASSERT_TRUE(analysis.ok());
  EXPECT_GT(analysis->frame.facing.dot(Vec3::UnitZ()), 0.99f) << testing::describe(*analysis);
  EXPECT_FALSE(analysis->frame.facingDetected);
  expectStandardLabels(*analysis);
}

TEST(LimbLabels, MeaninglessNamesAreLabelledByGeometry) {
  for (unsigned seed : {7u, 8u, 9u}) {
    HumanoidSpec spec;
    spec.seed = seed;
    spec.naming = Naming::kMeaningless;
    spec.orientation = seed == 8 ? testing::zUpOrientation() : Quat::Identity();
    const ArmatureAnalysis a = analyze(spec);
    const std::map<std::string, int> counts = labelCounts(a);
    for (const char* label : {"arm.L", "arm.R", "leg.L", "leg.R", "neck", "thumb.L", "thumb.R", "pinky.L",
                              "pinky.R", "index.L", "middle.R", "ring.L"}) {
      EXPECT_EQ(counts.count(label) ? counts.at(label) : 0, 1) << label << "\n" << testing::describe(a);
    }
    // The left arm is on +X in the body frame.
    const Limb& armL = a.limbs.limbs[static_cast<size_t>(a.limbs.find(LimbLabel::kArmL))];
    EXPECT_GT(a.frame.toBody(a.restPositions[static_cast<size_t>(armL.effector())]).x(), 0.3f);
  }
}

TEST(LimbLabels, TailMissingArmAndSpineLengths) {
  HumanoidSpec tail;
  tail.seed = 10;
  tail.tail = true;
  tail.naming = Naming::kMeaningless;
  const ArmatureAnalysis a = analyze(tail);
  EXPECT_EQ(labelCounts(a)["tail"], 1) << testing::describe(a);
  EXPECT_EQ(labelCounts(a)["leg.L"], 1) << testing::describe(a);

  HumanoidSpec oneArm;
  oneArm.seed = 11;
  oneArm.leftArm = false;
  oneArm.naming = Naming::kMeaningless;
  const ArmatureAnalysis b = analyze(oneArm);
  std::map<std::string, int> counts = labelCounts(b);
  EXPECT_EQ(counts["arm.L"], 0) << testing::describe(b);
  EXPECT_EQ(counts["arm.R"], 1) << testing::describe(b);
  EXPECT_EQ(counts["thumb.R"], 1) << testing::describe(b);
  EXPECT_EQ(counts["neck"], 1) << testing::describe(b);
  EXPECT_GT(b.frame.up.dot(Vec3::UnitY()), 0.95f) << testing::describe(b);

  for (int spineJoints : {2, 4}) {
    HumanoidSpec spec;
    spec.seed = 12;
    spec.spineJoints = spineJoints;
    const ArmatureAnalysis c = analyze(spec);
    const Limb& spine = c.limbs.limbs[1];
    EXPECT_EQ(spine.label, LimbLabel::kSpine) << testing::describe(c);
    EXPECT_EQ(spine.jointCount(), spineJoints) << testing::describe(c);
    expectStandardLabels(c);
  }
}

}  // namespace
}  // namespace rigforge
