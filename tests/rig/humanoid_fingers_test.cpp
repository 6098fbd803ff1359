#include <gtest/gtest.h>

#include <algorithm>
#include <string>

#include "rigforge/rig/humanoid_fitter.hpp"
#include "rigforge/rig/native_rigger.hpp"
#include "rigforge/rig/synthetic_humanoid.hpp"
#include "synthetic_hands.hpp"

namespace rigforge {
namespace {

using testing::humanoidWithHands;

struct FingerErrors {
  float mean = 0.0f;  // fraction of the height
  float max = 0.0f;
  int outOfOrder = 0;  // fitted finger ends nearer another true finger's end than their own
};

FingerErrors fingerErrors(const std::vector<Vec3>& fitted, const SyntheticHumanoid& truth) {
  FingerErrors errors;
  for (size_t j = 0; j < fitted.size(); ++j) {
    const float e = (fitted[j] - truth.fingerJoints[j]).norm() / truth.height;
    errors.mean += e / static_cast<float>(fitted.size());
    errors.max = std::max(errors.max, e);
  }
  for (const bool left : {true, false}) {
    for (int finger = 0; finger < kFingersPerHand; ++finger) {
      const Vec3& end = fitted[fingerJointIndex(left, finger, 3)];
      const float own = (end - truth.fingerJoints[fingerJointIndex(left, finger, 3)]).norm();
      for (int other = 0; other < kFingersPerHand; ++other) {
        if (other != finger && (end - truth.fingerJoints[fingerJointIndex(left, other, 3)]).norm() < own)
          ++errors.outOfOrder;
      }
    }
  }
  return errors;
}

bool saysAboutHands(const HumanoidFit& fit, const std::string& words) {
  return std::count_if(fit.detected.begin(), fit.detected.end(), [&](const std::string& line) {
           return line.find("hand: ") != std::string::npos && line.find(words) != std::string::npos;
         }) == 2;
}

// Spread fingers in a T-pose and an A-pose: five per hand, in order, every joint near the truth.
TEST(HumanoidFingers, SpreadFingersAreFoundInOrderNearTheTruth) {
  for (const float armAngle : {90.0f, 45.0f}) {
    const SyntheticHumanoid truth = humanoidWithHands(SyntheticFingers::kSpread, armAngle);
    Result<HumanoidFit> fit = fitHumanoid(truth.mesh.positions, truth.mesh.indices);
    ASSERT_TRUE(fit) << fit.error().toString();
    ASSERT_EQ(fit->fingerJoints.size(), static_cast<size_t>(2 * kHandFingerJointCount)) << armAngle << "°";
    EXPECT_TRUE(saysAboutHands(*fit, "five fingers"));
    ASSERT_EQ(fit->foundFrom.size(), static_cast<size_t>(kHumanoidJointCount + 2 * kHandFingerJointCount));
    EXPECT_NE(fit->foundFrom[kHumanoidJointCount + fingerJointIndex(true, 1, 0)].find("behind its web"),
              std::string::npos);
    EXPECT_NE(
        fit->foundFrom[kHumanoidJointCount + fingerJointIndex(false, 0, 0)].find("middle finger's length"),
        std::string::npos);
    const FingerErrors errors = fingerErrors(fit->fingerJoints, truth);
    EXPECT_EQ(errors.outOfOrder, 0) << armAngle << "°";
    EXPECT_LT(errors.mean, 0.003f) << armAngle << "°";
    EXPECT_LT(errors.max, 0.01f) << armAngle << "°";
  }
}

// Fingers held together, a voxel and a half apart: still five, in order (the thumb is told by its direction,
// not by where it parts from the palm).
TEST(HumanoidFingers, FingersHeldTogetherAreFoundInOrder) {
  const SyntheticHumanoid truth = humanoidWithHands(SyntheticFingers::kTogether, 90.0f);
  Result<HumanoidFit> fit = fitHumanoid(truth.mesh.positions, truth.mesh.indices);
  ASSERT_TRUE(fit) << fit.error().toString();
  ASSERT_EQ(fit->fingerJoints.size(), static_cast<size_t>(2 * kHandFingerJointCount));
  const FingerErrors errors = fingerErrors(fit->fingerJoints, truth);
  EXPECT_EQ(errors.outOfOrder, 0);
  EXPECT_LT(errors.mean, 0.004f);
  EXPECT_LT(errors.max, 0.015f);
}

// Fused fingers and paddle hands: no finger joints, and the report says so for each hand.
TEST(HumanoidFingers, FusedFingersAndPaddlesGetNoFingerJoints) {
  const SyntheticHumanoid fused = humanoidWithHands(SyntheticFingers::kFused, 90.0f);
  Result<HumanoidFit> fit = fitHumanoid(fused.mesh.positions, fused.mesh.indices);
  ASSERT_TRUE(fit) << fit.error().toString();
  EXPECT_TRUE(fit->fingerJoints.empty());
  EXPECT_TRUE(saysAboutHands(*fit, "no separate fingers"));
  Result<SyntheticHumanoid> paddle = generateHumanoid(tPose());
  ASSERT_TRUE(paddle);
  Result<HumanoidFit> paddleFit = fitHumanoid(paddle->mesh.positions, paddle->mesh.indices);
  ASSERT_TRUE(paddleFit);
  EXPECT_TRUE(paddleFit->fingerJoints.empty());
  EXPECT_TRUE(saysAboutHands(*paddleFit, "no separate fingers"));
}

// The rig of a hand with fingers: Mixamo-named finger joints, and bone heat weighs each finger by its own
// joints (the vertices nearest each phalanx's middle follow that phalanx's joint most).
TEST(HumanoidFingers, RigWeighsEachFingerByItsOwnJoints) {
  const SyntheticHumanoid truth = humanoidWithHands(SyntheticFingers::kSpread, 90.0f);
  NativeHumanoidRigger rigger;
  Result<RigResult> rig = rigger.rig(RigMesh{truth.mesh.positions, truth.mesh.indices}, AutoRigOptions{});
  ASSERT_TRUE(rig) << rig.error().toString();
  ASSERT_EQ(rig->skeleton.jointCount(), kHumanoidJointCount + 2 * kHandFingerJointCount);
  ASSERT_TRUE(rig->skeleton.validate().ok());
  const int perVertex = rig->influences.perVertex;
  for (const bool left : {true, false}) {
    for (int finger = 0; finger < kFingersPerHand; ++finger) {
      for (int joint = 0; joint < 3; ++joint) {
        const std::string name = humanoidFingerJointName(left, finger, joint);
        const int expected = rig->skeleton.findJoint(name);
        ASSERT_GE(expected, 0) << name;
        const Vec3 middle = 0.5f * (truth.fingerJoints[fingerJointIndex(left, finger, joint)] +
                                    truth.fingerJoints[fingerJointIndex(left, finger, joint + 1)]);
        int nearest = 0;
        float best = 1e9f;
        for (int v = 0; v < truth.mesh.vertexCount(); ++v) {
          const float d = (truth.mesh.positions[v] - middle).norm();
          if (d < best) {
            best = d;
            nearest = v;
          }
        }
        EXPECT_EQ(rig->influences.joints[nearest * perVertex], expected) << name;
      }
    }
  }
}

}  // namespace
}  // namespace rigforge
