#include "rigforge/retarget/rest_alignment.hpp"

#include <gtest/gtest.h>

namespace rigforge {
namespace {

BodyFrame frameWith(const Vec3& up, const Vec3& forward) {
  BodyFrame frame;
  frame.up = up;
  frame.facing = forward;
  frame.left = up.cross(forward);
  return frame;
}

TEST(RestAlignment, EqualFramesAlignByIdentity) {
  const BodyFrame frame = frameWith(Vec3::UnitY(), Vec3::UnitZ());
  EXPECT_LT(alignBodyFrames(frame, frame).angularDistance(Quat::Identity()), 1e-6f);
}

TEST(RestAlignment, SnapsDetectionNoiseAndTurnsAnOppositeFacing) {
  const BodyFrame noisy =
      frameWith(Vec3(0.05f, 1.0f, 0.02f).normalized(), Vec3(0.1f, 0.0f, 1.0f).normalized());
  const BodyFrame upright = frameWith(Vec3::UnitY(), Vec3::UnitZ());
  EXPECT_LT(alignBodyFrames(noisy, upright).angularDistance(Quat::Identity()), 1e-6f);
  EXPECT_GT(alignBodyFrames(noisy, upright, false).angularDistance(Quat::Identity()), 0.05f);
  const BodyFrame backwards = frameWith(Vec3::UnitY(), -Vec3::UnitZ());
  const Quat turn = alignBodyFrames(backwards, upright);
  EXPECT_LT((turn * Vec3(-Vec3::UnitZ()) - Vec3::UnitZ()).norm(), 1e-5f);
  EXPECT_LT((turn * Vec3(Vec3::UnitY()) - Vec3::UnitY()).norm(), 1e-5f);
}

TEST(RestAlignment, MapsAZUpSourceOntoYUp) {
  const BodyFrame zUp = frameWith(Vec3::UnitZ(), -Vec3::UnitY());
  const BodyFrame yUp = frameWith(Vec3::UnitY(), Vec3::UnitZ());
  const Quat a = alignBodyFrames(zUp, yUp);
  EXPECT_LT((a * Vec3(Vec3::UnitZ()) - Vec3::UnitY()).norm(), 1e-5f);
  EXPECT_LT((a * Vec3(-Vec3::UnitY()) - Vec3::UnitZ()).norm(), 1e-5f);
}

TEST(RestAlignment, CorrectionTurnsAnAPoseArmOntoATPoseArmWithoutTwist) {
  const Vec3 aPose = Vec3(1.0f, -1.0f, 0.0f).normalized();
  const Vec3 tPose = Vec3::UnitX();
  const Quat c = restCorrection(aPose, tPose);
  EXPECT_LT((c * aPose - tPose).norm(), 1e-6f);
  // Minimal: the axis is perpendicular to both directions (here ±Z), so there is no twist about the bone.
  const Eigen::AngleAxisf axisAngle(c);
  EXPECT_NEAR(std::abs(axisAngle.axis().z()), 1.0f, 1e-5f);
  EXPECT_NEAR(axisAngle.angle(), 3.14159265f / 4.0f, 1e-5f);
  EXPECT_LT(restCorrection(Vec3::Zero(), tPose).angularDistance(Quat::Identity()), 1e-7f);
}

TEST(RestAlignment, JointsWithoutDirectionsInheritTheirParentsCorrection) {
  const std::vector<int> parents = {kNoParent, 0, 1};
  const std::vector<Vec3> target = {Vec3::UnitX(), Vec3(1.0f, -1.0f, 0.0f).normalized(), Vec3::Zero()};
  const std::vector<Vec3> source = {Vec3::UnitX(), Vec3::UnitX(), Vec3::UnitX()};
  std::vector<JointCorrespondence> joints(3);
  for (int j = 0; j < 3; ++j) joints[static_cast<size_t>(j)].source = {j, j, 0.0f};
  computeRestCorrections(parents, target, source, Quat::Identity(), true, joints);
  EXPECT_LT(joints[0].restCorrection.angularDistance(Quat::Identity()), 1e-6f);
  EXPECT_GT(joints[1].restCorrection.angularDistance(Quat::Identity()), 0.7f);
  EXPECT_LT(joints[2].restCorrection.angularDistance(joints[1].restCorrection), 1e-6f);
  computeRestCorrections(parents, target, source, Quat::Identity(), false, joints);
  EXPECT_LT(joints[1].restCorrection.angularDistance(Quat::Identity()), 1e-6f);
}

}  // namespace
}  // namespace rigforge
