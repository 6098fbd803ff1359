#include "chain_state.hpp"

#include <gtest/gtest.h>

#include <algorithm>

#include "ik_test_chains.hpp"
#include "rigforge/kinematics/forward_kinematics.hpp"

namespace rigforge {
namespace {

using Eigen::Quaterniond;
using Eigen::Vector3d;

TEST(ChainState, FramesMatchForwardKinematicsIncludingAncestorsAndScale) {
  const Skeleton skeleton = testing::makeChainSkeleton(5, 0.2f, 3, 2, Vec3(1.5f, 1.5f, 1.5f));
  const IkChain chain = testing::chainOf(skeleton);
  const Pose pose = testing::bentPose(skeleton, 9);
  ChainState state;
  ASSERT_TRUE(state.bind(skeleton, chain));
  state.load(pose);
  const std::vector<Mat4> model = computeModelMatrices(skeleton, pose);
  for (int i = 0; i < state.size(); ++i) {
    const Vec3 expected = model[chain.joints[i]].topRightCorner<3, 1>();
    EXPECT_NEAR((state.position(i).cast<float>() - expected).norm(), 0.0f, 1e-5f) << "joint " << i;
    const Mat3 rotation = model[chain.joints[i]].topLeftCorner<3, 3>() / 1.5f / std::pow(1.5f, i);
    EXPECT_NEAR(Quat(rotation).angularDistance(state.worldRotation(i).cast<float>()), 0.0f, 1e-4f);
  }
  EXPECT_NEAR(state.boneLength(0), 0.2 * 1.5, 1e-5);
  EXPECT_NEAR(state.reach(), 0.2 * (1.5 + 1.5 * 1.5 + std::pow(1.5, 3) + std::pow(1.5, 4)), 1e-5);
}

// A chain of 0.2 m bones under lead joints, bound, in a seeded bent pose; `gap` is the largest distance of a
// chain joint's position from forward kinematics of the whole skeleton, metres.
struct BoundChain {
  BoundChain(int joints, unsigned seed, int ancestors, unsigned poseSeed)
      : skeleton(testing::makeChainSkeleton(joints, 0.2f, seed, ancestors)),
        chain(testing::chainOf(skeleton)),
        pose(testing::bentPose(skeleton, poseSeed)) {
    EXPECT_TRUE(state.bind(skeleton, chain));
  }
  double gap() const {
    const std::vector<Vec3> positions = computeJointPositions(skeleton, pose);
    double largest = 0.0;
    for (int i = 0; i < state.size(); ++i) {
      largest = std::max(largest, (state.position(i) - positions[chain.joints[i]].cast<double>()).norm());
    }
    return largest;
  }

  Skeleton skeleton;
  IkChain chain;
  Pose pose;
  ChainState state;
};

TEST(ChainState, AChangedAncestorIsReadOnTheNextLoad) {
  BoundChain bound(4, 3, 3, 9);
  bound.state.load(bound.pose);
  EXPECT_LT(bound.gap(), 1e-6);
  const Vector3d before = bound.state.effectorPosition();
  bound.pose.local[1].rotation = Quat(Eigen::AngleAxisf(0.8f, Vec3::UnitX())) * bound.pose.local[1].rotation;
  bound.state.load(bound.pose);
  EXPECT_GT((bound.state.effectorPosition() - before).norm(), 0.05);
  EXPECT_LT(bound.gap(), 1e-6);
  bound.pose.local[0].translation += Vec3(0.3f, 0.0f, -0.2f);
  bound.pose.local[2].scale = Vec3::Constant(0.5f);
  bound.state.load(bound.pose);
  EXPECT_LT(bound.gap(), 1e-6);
  EXPECT_NEAR(bound.state.boneLength(0), 0.1, 1e-6);
}

TEST(ChainState, NonUniformScalesAboveAndInTheChainMatchForwardKinematics) {
  BoundChain bound(5, 4, 2, 5);
  ChainState& state = bound.state;
  Pose& pose = bound.pose;
  pose.local[bound.chain.joints[2]].scale = Vec3(1.0f, 1.6f, 0.7f);
  state.load(pose);
  EXPECT_LT(bound.gap(), 1e-6);
  pose.local[bound.chain.joints[2]].scale = Vec3::Ones();
  pose.local[1].scale = Vec3(1.3f, 0.8f, 1.0f);
  state.load(pose);
  EXPECT_LT(bound.gap(), 1e-6);
  const Vector3d pivot = state.position(1);
  const Vector3d before = state.effectorPosition();
  const Quaterniond delta(Eigen::AngleAxisd(0.4, Vector3d(0, 0, 1)));
  state.rotateWorld(1, delta);
  state.store(pose);
  EXPECT_LT(bound.gap(), 1e-6);
  EXPECT_GT((state.effectorPosition() - before).norm(), 0.01);
  EXPECT_NEAR((state.position(1) - pivot).norm(), 0.0, 1e-12);
}

TEST(ChainState, WorldRotationTurnsTheSubtreeAboutTheJoint) {
  const Skeleton skeleton = testing::makeChainSkeleton(4, 0.1f, 5);
  const IkChain chain = testing::chainOf(skeleton);
  Pose pose = testing::bentPose(skeleton, 2);
  ChainState state;
  ASSERT_TRUE(state.bind(skeleton, chain));
  state.load(pose);
  const Vector3d pivot = state.position(1);
  const Vector3d before = state.effectorPosition();
  const Quaterniond delta(Eigen::AngleAxisd(0.7, Vector3d(1, 2, 3).normalized()));
  state.rotateWorld(1, delta);
  EXPECT_NEAR((state.effectorPosition() - (pivot + delta * (before - pivot))).norm(), 0.0, 1e-9);
  EXPECT_NEAR((state.position(1) - pivot).norm(), 0.0, 1e-12);
  state.store(pose);
  const std::vector<Vec3> positions = computeJointPositions(skeleton, pose);
  EXPECT_NEAR((positions[chain.joints.back()] - state.effectorPosition().cast<float>()).norm(), 0.0f, 1e-5f);
}

TEST(ChainState, StoreWritesOnlyChainRotations) {
  const Skeleton skeleton = testing::makeChainSkeleton(3, 0.1f, 5, 2);
  const IkChain chain = testing::chainOf(skeleton);
  Pose pose = Pose::rest(skeleton);
  ChainState state;
  ASSERT_TRUE(state.bind(skeleton, chain));
  state.load(pose);
  state.rotateWorld(0, Quaterniond(Eigen::AngleAxisd(1.0, Vector3d::UnitZ())));
  const Pose before = pose;
  state.store(pose);
  EXPECT_TRUE(pose.local[0].rotation.isApprox(before.local[0].rotation));
  EXPECT_TRUE(pose.local[1].rotation.isApprox(before.local[1].rotation));
  EXPECT_FALSE(pose.local[chain.joints[0]].rotation.isApprox(before.local[chain.joints[0]].rotation));
  for (int joint = 0; joint < skeleton.jointCount(); ++joint) {
    EXPECT_EQ(pose.local[joint].translation, before.local[joint].translation);
  }
}

TEST(ChainState, MeasureReportsErrorsAndReach) {
  const Skeleton skeleton = testing::makeChainSkeleton(3, 0.5f, 1, 0);
  IkChain chain = testing::chainOf(skeleton);
  ChainState state;
  ASSERT_TRUE(state.bind(skeleton, chain));
  state.load(Pose::rest(skeleton));
  IkTarget target;
  const Vector3d inwards = (state.position(0) - state.effectorPosition()).normalized();
  target.position = (state.effectorPosition() + 0.3 * inwards).cast<float>();
  SolveResult result = state.measure(target, {}, 7);
  EXPECT_EQ(result.iterations, 7);
  EXPECT_NEAR(result.positionError, 0.3, 1e-6);
  EXPECT_FALSE(result.converged);
  EXPECT_TRUE(result.reachable);
  target.position = Vec3(0.0f, 5.0f, 0.0f);
  EXPECT_FALSE(state.measure(target, {}, 0).reachable);
  target.orientation = Quat(Eigen::AngleAxisf(0.5f, Vec3::UnitX())) * state.effectorRotation().cast<float>();
  EXPECT_NEAR(state.measure(target, {}, 0).orientationError, 0.5, 1e-5);
}

TEST(ChainState, CheckInputsRejectsBadPoseAndTargets) {
  const Skeleton skeleton = testing::makeChainSkeleton(3);
  ChainState state;
  IkTarget target;
  EXPECT_FALSE(state.checkInputs(Pose::rest(skeleton), target)) << "unbound";
  ASSERT_TRUE(state.bind(skeleton, testing::chainOf(skeleton)));
  EXPECT_TRUE(state.checkInputs(Pose::rest(skeleton), target));
  EXPECT_FALSE(state.checkInputs(Pose{}, target));
  target.position.x() = std::numeric_limits<float>::quiet_NaN();
  const Status nan = state.checkInputs(Pose::rest(skeleton), target);
  ASSERT_FALSE(nan);
  EXPECT_NE(nan.error().toString().find("finite target position"), std::string::npos);
  target.position = Vec3::Zero();
  target.orientation = Quat(0.0f, 0.0f, 0.0f, 0.0f);
  EXPECT_FALSE(state.checkInputs(Pose::rest(skeleton), target));
}

TEST(ChainState, ConstraintsAreProjectedAndMeasured) {
  const Skeleton skeleton = testing::makeChainSkeleton(3, 0.1f, 1, 0);
  IkChain chain = testing::chainOf(skeleton);
  JointConstraint hinge;
  hinge.joint = chain.joints[1];
  hinge.kind = ConstraintKind::kHinge;
  hinge.axis = Vec3::UnitX();
  hinge.minAngle = 0.0f;
  hinge.maxAngle = 1.0f;
  chain.constraints.push_back(hinge);
  ChainState state;
  ASSERT_TRUE(state.bind(skeleton, chain));
  state.load(Pose::rest(skeleton));
  EXPECT_TRUE(state.hasConstraints());
  EXPECT_NEAR(state.maxConstraintViolation(), 0.0, 1e-9);
  state.setLocalRotation(1, state.restRotation(1) * Quaterniond(Eigen::AngleAxisd(0.5, Vector3d::UnitZ())));
  EXPECT_NEAR(state.maxConstraintViolation(), 0.5, 1e-9);
  state.applyConstraints(1);
  EXPECT_NEAR(state.maxConstraintViolation(), 0.0, 1e-9);
}

}  // namespace
}  // namespace rigforge
