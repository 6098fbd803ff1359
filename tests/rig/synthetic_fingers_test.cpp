#include <gtest/gtest.h>

#include "mesh_test_util.hpp"
#include "rigforge/kinematics/forward_kinematics.hpp"
#include "rigforge/rig/synthetic_humanoid.hpp"
#include "synthetic_hands.hpp"

namespace rigforge {
namespace {

using testing::humanoidWithHands;

// The skeleton of a humanoid with fingers: the 23 joints, then five fingers of four joints per hand with
// Mixamo's names, the rest pose at the ground truth, every finger joint inside the (watertight) mesh but the
// ends, which lie just inside the tips.
TEST(SyntheticFingers, SpreadFingersHaveMixamoNamedJointsInsideTheMesh) {
  const SyntheticHumanoid humanoid = humanoidWithHands(SyntheticFingers::kSpread);
  const Skeleton& skeleton = humanoid.skeleton;
  ASSERT_TRUE(skeleton.validate().ok());
  ASSERT_EQ(skeleton.jointCount(), kHumanoidJointCount + 2 * kHandFingerJointCount);
  ASSERT_EQ(humanoid.fingerJoints.size(), static_cast<size_t>(2 * kHandFingerJointCount));
  EXPECT_EQ(testing::countBadEdges(humanoid.mesh.indices), 0);
  const int index1 = skeleton.findJoint("LeftHandIndex1");
  ASSERT_EQ(index1, kHumanoidJointCount + fingerJointIndex(true, 1, 0));
  EXPECT_EQ(skeleton.parents[index1], static_cast<int>(HumanoidJoint::kLeftHand));
  EXPECT_EQ(skeleton.findJoint("RightHandPinky4"), kHumanoidJointCount + fingerJointIndex(false, 4, 3));
  const std::vector<Mat4> model = computeModelMatrices(skeleton, Pose::rest(skeleton));
  for (int f = 0; f < 2 * kHandFingerJointCount; ++f) {
    const int j = kHumanoidJointCount + f;
    const Vec3 position = model[j].topRightCorner<3, 1>();
    EXPECT_LT((position - humanoid.fingerJoints[f]).norm(), 1e-4f) << skeleton.jointNames[j];
    EXPECT_GT(testing::windingNumber(humanoid.mesh.positions, humanoid.mesh.indices, position), 0.5)
        << skeleton.jointNames[j] << " is outside the mesh";
  }
  // Thumbs forward, fingers beyond the wrist, the index finger ahead of the pinky on both hands.
  const auto at = [&](bool left, int finger, int joint) {
    return humanoid.fingerJoints[fingerJointIndex(left, finger, joint)];
  };
  for (const bool left : {true, false}) {
    const Vec3 wrist =
        humanoid
            .jointPositions[static_cast<int>(left ? HumanoidJoint::kLeftHand : HumanoidJoint::kRightHand)];
    EXPECT_GT(at(left, 0, 3).z(), wrist.z() + 0.03f);
    EXPECT_GT(at(left, 1, 0).z(), at(left, 4, 0).z() + 0.03f);
    EXPECT_GT(std::abs(at(left, 2, 3).x()), std::abs(wrist.x()) + 0.12f) << "the middle finger's end";
  }
}

// The reference skin moves each finger's middle with its own joint alone.
TEST(SyntheticFingers, ReferenceSkinWeighsEachPhalanxByItsJoint) {
  const SyntheticHumanoid humanoid = humanoidWithHands(SyntheticFingers::kSpread);
  const VertexInfluences& skin = humanoid.referenceSkin;
  for (int finger = 0; finger < kFingersPerHand; ++finger) {
    for (int joint = 0; joint < 3; ++joint) {
      const Vec3 middle = 0.5f * (humanoid.fingerJoints[fingerJointIndex(true, finger, joint)] +
                                  humanoid.fingerJoints[fingerJointIndex(true, finger, joint + 1)]);
      int nearest = 0;
      float best = 1e9f;
      for (int v = 0; v < skin.vertexCount(); ++v) {
        const float d = (humanoid.mesh.positions[v] - middle).norm();
        if (d < best) {
          best = d;
          nearest = v;
        }
      }
      EXPECT_EQ(skin.joints[nearest * 4], kHumanoidJointCount + fingerJointIndex(true, finger, joint));
      EXPECT_GT(skin.weights[nearest * 4], 0.9f) << "finger " << finger << " joint " << joint;
    }
  }
}

// Fused fingers still carry their ground truth (a scan of a closed hand has finger bones too); a paddle hand
// has none; separate fingers need voxels fine enough to mesh them apart.
TEST(SyntheticFingers, FusedHandsKeepTheirJointsPaddlesHaveNoneCoarseVoxelsAreRefused) {
  EXPECT_EQ(humanoidWithHands(SyntheticFingers::kFused).skeleton.jointCount(),
            kHumanoidJointCount + 2 * kHandFingerJointCount);
  Result<SyntheticHumanoid> paddle = generateHumanoid(tPose());
  ASSERT_TRUE(paddle);
  EXPECT_TRUE(paddle->fingerJoints.empty());
  EXPECT_EQ(paddle->skeleton.jointCount(), kHumanoidJointCount);
  SyntheticHumanoidParams coarse = tPose();
  coarse.fingers = SyntheticFingers::kTogether;
  Result<SyntheticHumanoid> refused = generateHumanoid(coarse);
  ASSERT_FALSE(refused);
  EXPECT_EQ(refused.error().location, "SyntheticHumanoidParams.voxelSize");
  EXPECT_NE(refused.error().message.find("separate fingers"), std::string::npos);
  for (const SyntheticFingers fingers : {SyntheticFingers::kNone, SyntheticFingers::kSpread,
                                         SyntheticFingers::kTogether, SyntheticFingers::kFused})
    EXPECT_EQ(parseSyntheticFingers(toString(fingers)), fingers);
  EXPECT_FALSE(parseSyntheticFingers("webbed"));
}

}  // namespace
}  // namespace rigforge
