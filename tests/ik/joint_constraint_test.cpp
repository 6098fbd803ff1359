#include "rigforge/ik/joint_constraint.hpp"

#include <gtest/gtest.h>

#include <random>

namespace rigforge {
namespace {

using Eigen::AngleAxisd;
using Eigen::Quaterniond;
using Eigen::Vector3d;

Quaterniond randomRotation(std::mt19937& rng) {
  std::normal_distribution<double> gauss(0.0, 1.0);
  Quaterniond q(gauss(rng), gauss(rng), gauss(rng), gauss(rng));
  return q.normalized();
}

TEST(SwingTwist, RecomposesAndSeparatesTheAxis) {
  std::mt19937 rng(4);
  const Vector3d axis = Vector3d(0.2, 1.0, -0.3).normalized();
  for (int i = 0; i < 200; ++i) {
    const Quaterniond q = randomRotation(rng);
    Quaterniond swing, twist;
    swingTwistDecompose(q, axis, swing, twist);
    EXPECT_NEAR((swing * twist).angularDistance(q), 0.0, 1e-9);
    EXPECT_NEAR(twist.vec().normalized().cross(axis).norm() * (twist.vec().norm() > 1e-9), 0.0, 1e-9);
    EXPECT_NEAR(swing.vec().dot(axis), 0.0, 1e-9);
  }
}

TEST(BallSocket, ClampsTheBoneDirectionToTheCone) {
  JointConstraint cone;
  cone.kind = ConstraintKind::kBallSocket;
  cone.coneAngle = 0.5f;
  const Vector3d bone = Vector3d::UnitY();
  std::mt19937 rng(7);
  for (int i = 0; i < 200; ++i) {
    const Quaterniond q = randomRotation(rng);
    const Quaterniond limited = projectOntoConstraint(cone, bone, q);
    EXPECT_LE(constraintViolation(cone, bone, limited), 1e-9);
    const double angle = std::acos(std::clamp((q * bone).dot(bone), -1.0, 1.0));
    if (angle <= 0.5) {
      EXPECT_NEAR(limited.angularDistance(q), 0.0, 1e-12);
    } else {
      EXPECT_NEAR(constraintViolation(cone, bone, q), angle - 0.5, 1e-9);
      EXPECT_NEAR(std::acos(std::clamp((limited * bone).dot(bone), -1.0, 1.0)), 0.5, 1e-6);
    }
  }
}

TEST(Hinge, KeepsOnlyTheAxisComponentWithinLimits) {
  JointConstraint hinge;
  hinge.kind = ConstraintKind::kHinge;
  hinge.axis = Vec3::UnitX();
  hinge.minAngle = -0.2f;
  hinge.maxAngle = 1.5f;
  const Vector3d bone = Vector3d::UnitY();
  EXPECT_NEAR(constraintViolation(hinge, bone, Quaterniond(AngleAxisd(1.0, Vector3d::UnitX()))), 0.0, 1e-9);
  EXPECT_NEAR(constraintViolation(hinge, bone, Quaterniond(AngleAxisd(2.0, Vector3d::UnitX()))), 0.5, 1e-6);
  const Quaterniond off =
      Quaterniond(AngleAxisd(0.3, Vector3d::UnitZ())) * AngleAxisd(0.8, Vector3d::UnitX());
  const Quaterniond limited = projectOntoConstraint(hinge, bone, off);
  EXPECT_NEAR(limited.vec().normalized().dot(Vector3d::UnitX()), 1.0, 1e-9);
  EXPECT_LE(constraintViolation(hinge, bone, limited), 1e-9);
  const Quaterniond below =
      projectOntoConstraint(hinge, bone, Quaterniond(AngleAxisd(-1.0, Vector3d::UnitX())));
  EXPECT_NEAR(below.angularDistance(Quaterniond(AngleAxisd(-0.2, Vector3d::UnitX()))), 0.0, 1e-6);
}

TEST(Twist, LimitsTwistAndKeepsSwing) {
  JointConstraint twist;
  twist.kind = ConstraintKind::kTwist;
  twist.minAngle = -0.3f;
  twist.maxAngle = 0.3f;
  const Vector3d bone = Vector3d::UnitY();
  const Quaterniond swing(AngleAxisd(0.6, Vector3d::UnitX()));
  const Quaterniond q = swing * AngleAxisd(1.0, bone);
  EXPECT_NEAR(constraintViolation(twist, bone, q), 0.7, 1e-6);
  const Quaterniond limited = projectOntoConstraint(twist, bone, q);
  EXPECT_NEAR(limited.angularDistance(swing * AngleAxisd(0.3, bone)), 0.0, 1e-6);
  EXPECT_NEAR(((limited * bone) - (q * bone)).norm(), 0.0, 1e-9) << "the bone direction is kept";
}

TEST(ValidateConstraint, RejectsBadValuesNamingTheField) {
  JointConstraint hinge;
  hinge.kind = ConstraintKind::kHinge;
  const Status zeroAxis = validateConstraint(hinge);
  ASSERT_FALSE(zeroAxis);
  EXPECT_EQ(zeroAxis.error().location, "constraint.axis");
  hinge.axis = Vec3::UnitZ();
  EXPECT_TRUE(validateConstraint(hinge));
  hinge.minAngle = 1.0f;
  hinge.maxAngle = 0.5f;
  EXPECT_FALSE(validateConstraint(hinge));
  JointConstraint cone;
  cone.coneAngle = -0.1f;
  EXPECT_FALSE(validateConstraint(cone));
  cone.coneAngle = std::numeric_limits<float>::infinity();
  EXPECT_FALSE(validateConstraint(cone));
}

}  // namespace
}  // namespace rigforge
