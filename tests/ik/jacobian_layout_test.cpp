#include "jacobian_layout.hpp"

#include <gtest/gtest.h>

#include "jacobian_test_util.hpp"

namespace rigforge {
namespace {

using Eigen::AngleAxisd;
using Eigen::Quaterniond;
using Eigen::Vector3d;

Vector3d rotationVector(Quaterniond q) {
  if (q.w() < 0.0) q.coeffs() = -q.coeffs();
  const AngleAxisd aa(q);
  return aa.axis() * aa.angle();
}

// Each analytic column against central differences of the chain's forward kinematics: turn the joint by ±h
// about the column's axis and watch the effector's position and orientation move.
void expectColumnsMatchFiniteDifferences(const Skeleton& skeleton, const IkChain& chain, unsigned seed) {
  ChainState state;
  ASSERT_TRUE(state.bind(skeleton, chain));
  const Pose pose = testing::bentPose(skeleton, seed, 1.0f);
  state.load(pose);
  JacobianLayout layout;
  layout.build(state, skeleton);
  layout.loadScales(pose);
  JacobianMatrix jacobian(6, layout.columns());
  const Eigen::VectorXi dropped = Eigen::VectorXi::Zero(layout.columns());
  layout.fill(state, 6, 1.0, 1.0, dropped, jacobian);
  const double h = 1e-6;
  for (int i = 0; i < state.size(); ++i) {
    for (int c = 0; c < layout.joint(i).columnCount; ++c) {
      const Vector3d axis = layout.axis(state, i, c);
      ChainState plus = state;
      ChainState minus = state;
      plus.rotateWorld(i, Quaterniond(AngleAxisd(h, axis)));
      minus.rotateWorld(i, Quaterniond(AngleAxisd(-h, axis)));
      const Vector3d dPosition = (plus.effectorPosition() - minus.effectorPosition()) / (2 * h);
      const Vector3d dOrientation =
          rotationVector(plus.effectorRotation() * minus.effectorRotation().conjugate()) / (2 * h);
      const int column = layout.joint(i).firstColumn + c;
      EXPECT_NEAR((jacobian.col(column).head<3>() - dPosition).norm(), 0.0, 1e-5)
          << "joint " << i << " column " << c;
      EXPECT_NEAR((jacobian.col(column).tail<3>() - dOrientation).norm(), 0.0, 1e-5)
          << "joint " << i << " column " << c;
    }
  }
}

TEST(JacobianLayout, ColumnsEqualFiniteDifferencesOfForwardKinematics) {
  const Skeleton skeleton = testing::makeChainSkeleton(6, 0.15f, 4, 2);
  expectColumnsMatchFiniteDifferences(skeleton, testing::chainOf(skeleton), 11);
}

TEST(JacobianLayout, ColumnsEqualFiniteDifferencesWithUniformScaleAndHinges) {
  const Skeleton skeleton = testing::makeChainSkeleton(5, 0.2f, 6, 1, Vec3(1.7f, 1.7f, 1.7f));
  IkChain chain = testing::chainOf(skeleton);
  JointConstraint hinge;
  hinge.joint = chain.joints[1];
  hinge.kind = ConstraintKind::kHinge;
  hinge.axis = Vec3(1.0f, 0.5f, 0.0f);
  hinge.minAngle = -2.0f;
  hinge.maxAngle = 2.0f;
  chain.constraints.push_back(hinge);
  hinge.joint = chain.joints[3];
  hinge.axis = Vec3(0.0f, 0.0f, 1.0f);
  chain.constraints.push_back(hinge);
  ChainState state;
  ASSERT_TRUE(state.bind(skeleton, chain));
  JacobianLayout layout;
  layout.build(state, skeleton);
  EXPECT_EQ(layout.columns(), 3 + 1 + 3 + 1 + 3);
  EXPECT_TRUE(layout.isHinge(1));
  EXPECT_FALSE(layout.isHinge(2));
  expectColumnsMatchFiniteDifferences(skeleton, chain, 23);
}

TEST(JacobianLayout, ColumnsEqualFiniteDifferencesWithNonUniformScales) {
  Skeleton skeleton = testing::makeChainSkeleton(5, 0.2f, 7, 2, Vec3(1.0f, 1.6f, 0.7f));
  skeleton.restPose[0].scale = Vec3(0.8f, 1.3f, 1.1f);
  expectColumnsMatchFiniteDifferences(skeleton, testing::chainOf(skeleton), 29);
}

TEST(JacobianLayout, HingeStepMovesTheHingeAngleByTheStep) {
  const Skeleton skeleton = testing::makeChainSkeleton(3, 0.2f, 2);
  IkChain chain = testing::chainOf(skeleton);
  JointConstraint hinge;
  hinge.joint = chain.joints[0];
  hinge.kind = ConstraintKind::kHinge;
  hinge.axis = Vec3(0.0f, 0.0f, 1.0f);
  chain.constraints.push_back(hinge);
  ChainState state;
  ASSERT_TRUE(state.bind(skeleton, chain));
  state.load(Pose::rest(skeleton));
  JacobianLayout layout;
  layout.build(state, skeleton);
  Eigen::VectorXd step = Eigen::VectorXd::Zero(layout.columns());
  step[0] = 0.25;
  const double before = layout.hingeAngle(state, 0);
  layout.apply(state, step);
  EXPECT_NEAR(layout.hingeAngle(state, 0) - before, 0.25, 1e-12);
}

TEST(JacobianLayout, SmallStepsMoveTheEffectorAsTheJacobianPredicts) {
  const Skeleton skeleton = testing::makeChainSkeleton(8, 0.1f, 9);
  const IkChain chain = testing::chainOf(skeleton);
  ChainState state;
  ASSERT_TRUE(state.bind(skeleton, chain));
  state.load(testing::bentPose(skeleton, 3));
  JacobianLayout layout;
  layout.build(state, skeleton);
  JacobianMatrix jacobian(6, layout.columns());
  layout.fill(state, 6, 1.0, 1.0, Eigen::VectorXi::Zero(layout.columns()), jacobian);
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  Eigen::VectorXd step(layout.columns());
  for (int c = 0; c < step.size(); ++c) step[c] = 1e-4 * u(rng);
  const Vector3d before = state.effectorPosition();
  const Quaterniond orientationBefore = state.effectorRotation();
  layout.apply(state, step);
  const Eigen::Matrix<double, 6, 1> predicted = jacobian * step;
  EXPECT_NEAR((state.effectorPosition() - before - predicted.head<3>()).norm(), 0.0, 1e-7);
  EXPECT_NEAR(
      (rotationVector(state.effectorRotation() * orientationBefore.conjugate()) - predicted.tail<3>()).norm(),
      0.0, 1e-7);
}

TEST(JacobianLayout, WeightsScaleRowsAndDroppedColumnsAreZero) {
  const Skeleton skeleton = testing::makeChainSkeleton(4, 0.1f, 9);
  const IkChain chain = testing::chainOf(skeleton);
  ChainState state;
  ASSERT_TRUE(state.bind(skeleton, chain));
  state.load(testing::bentPose(skeleton, 3));
  JacobianLayout layout;
  layout.build(state, skeleton);
  JacobianMatrix unit(6, layout.columns());
  JacobianMatrix weighted(6, layout.columns());
  Eigen::VectorXi dropped = Eigen::VectorXi::Zero(layout.columns());
  layout.fill(state, 6, 1.0, 1.0, dropped, unit);
  dropped[4] = 1;
  layout.fill(state, 6, 2.0, 0.5, dropped, weighted);
  EXPECT_TRUE(weighted.col(0).head<3>().isApprox(2.0 * unit.col(0).head<3>()));
  EXPECT_TRUE(weighted.col(0).tail<3>().isApprox(0.5 * unit.col(0).tail<3>()));
  EXPECT_TRUE(weighted.col(4).isZero(0.0));
  layout.fill(state, 3, 1.0, 1.0, Eigen::VectorXi::Zero(layout.columns()), weighted);
  EXPECT_TRUE(weighted.bottomRows<3>().isZero(0.0));
}

TEST(JacobianLayout, TaskErrorIsClampedAndWeighted) {
  const Skeleton skeleton = testing::makeChainSkeleton(3, 0.1f, 9);
  const IkChain chain = testing::chainOf(skeleton);
  ChainState state;
  ASSERT_TRUE(state.bind(skeleton, chain));
  state.load(Pose::rest(skeleton));
  IkTarget target;
  target.position = (state.effectorPosition() + Vector3d(3.0, 0.0, 4.0)).cast<float>();
  target.positionWeight = 2.0f;
  TaskVector error;
  EXPECT_EQ(taskError(state, target, 0.5, 1.0, error), 3);
  EXPECT_NEAR((error.head<3>() - Vector3d(0.6, 0.0, 0.8)).norm(), 0.0, 1e-6);
  EXPECT_TRUE(error.tail<3>().isZero(0.0));
  target.orientation =
      (state.effectorRotation() * Quaterniond(AngleAxisd(0.4, Vector3d::UnitX()))).cast<float>();
  target.orientationWeight = 3.0f;
  EXPECT_EQ(taskError(state, target, 0.5, 0.3, error), 6);
  EXPECT_NEAR(error.tail<3>().norm(), 0.9, 1e-5);
}

TEST(JacobianLayout, StraightenLaysEveryBoneAlongTheRootToPointLine) {
  const Skeleton skeleton = testing::makeChainSkeleton(7, 0.1f, 9);
  const IkChain chain = testing::chainOf(skeleton);
  ChainState state;
  ASSERT_TRUE(state.bind(skeleton, chain));
  state.load(testing::bentPose(skeleton, 8, 1.5f));
  const Vector3d point = state.position(0) + Vector3d(-2.0, 1.0, 0.5);
  straightenTowards(state, point);
  const Vector3d direction = (point - state.position(0)).normalized();
  for (int i = 1; i < state.size(); ++i) {
    const Vector3d offset = state.position(i) - state.position(0);
    EXPECT_NEAR((offset - offset.dot(direction) * direction).norm(), 0.0, 1e-9) << "joint " << i;
    EXPECT_GT(offset.dot(direction), 0.0);
  }
  EXPECT_NEAR((state.effectorPosition() - state.position(0)).norm(), state.reach(), 1e-9);
}

}  // namespace
}  // namespace rigforge
