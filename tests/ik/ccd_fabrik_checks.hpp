#pragma once

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <cstring>
#include <memory>
#include <vector>

#include "chain_state.hpp"
#include "ik_test_chains.hpp"
#include "rigforge/ik/chain_solver.hpp"
#include "rigforge/kinematics/forward_kinematics.hpp"
#include "support/test_math.hpp"

// Checks shared by the tests of the heuristic solvers (CCD, FABRIK, two-bone, hybrid): a solver bound to a
// chain, model-space measurements of a solved pose, and the robustness list every solver passes.
namespace rigforge::testing {

// One solver bound to one chain of one skeleton, with the start pose the tests solve from.
struct BoundSolver {
  Skeleton skeleton;
  IkChain chain;
  std::unique_ptr<ChainSolver> solver;
  Pose start;
};

inline BoundSolver bindSolver(SolverKind kind, const SolverSettings& settings, Skeleton skeleton,
                              IkChain chain, Pose start) {
  BoundSolver bound{std::move(skeleton), std::move(chain), createSolver(kind, settings), std::move(start)};
  EXPECT_NE(bound.solver, nullptr);
  const Status status = bound.solver->bind(bound.skeleton, bound.chain);
  EXPECT_TRUE(status.ok()) << status.error().toString();
  return bound;
}

// A chain of `joints` joints of `boneLength` under one lead joint, bound to `kind`, starting bent (seed).
inline BoundSolver bindChain(SolverKind kind, int joints, unsigned seed = 3,
                             const SolverSettings& settings = {}, float boneLength = 0.1f,
                             Vec3 scale = Vec3::Ones()) {
  Skeleton skeleton = makeChainSkeleton(joints, boneLength, seed, 1, scale);
  IkChain chain = chainOf(skeleton);
  Pose start = bentPose(skeleton, seed + 100);
  return bindSolver(kind, settings, std::move(skeleton), std::move(chain), std::move(start));
}

inline std::vector<Vec3> jointPositions(const BoundSolver& bound, const Pose& pose) {
  return computeJointPositions(bound.skeleton, pose);
}

inline Vec3 effectorOf(const BoundSolver& bound, const Pose& pose) {
  return jointPositions(bound, pose)[bound.chain.joints.back()];
}

inline Vec3 rootOf(const BoundSolver& bound, const Pose& pose) {
  return jointPositions(bound, pose)[bound.chain.joints.front()];
}

// Sum of the chain's bone lengths in `pose`, metres.
inline float reachOf(const BoundSolver& bound, const Pose& pose) {
  const std::vector<Vec3> positions = jointPositions(bound, pose);
  float reach = 0.0f;
  for (size_t i = 0; i + 1 < bound.chain.joints.size(); ++i) {
    reach += (positions[bound.chain.joints[i + 1]] - positions[bound.chain.joints[i]]).norm();
  }
  return reach;
}

// Model-space rotation of every joint (the product of local rotations from the skeleton root).
inline std::vector<Quat> worldRotations(const Skeleton& skeleton, const Pose& pose) {
  std::vector<Quat> world(static_cast<size_t>(skeleton.jointCount()));
  for (int joint = 0; joint < skeleton.jointCount(); ++joint) {
    const int parent = skeleton.parents[joint];
    world[joint] = (parent == kNoParent ? Quat::Identity() : world[parent]) * pose.local[joint].rotation;
    world[joint].normalize();
  }
  return world;
}

// The largest angle between a bone of the chain and the direction from the root to `goal`, radians.
inline double largestBendFrom(const BoundSolver& bound, const Pose& pose, const Vec3& goal) {
  const std::vector<Vec3> positions = jointPositions(bound, pose);
  const Eigen::Vector3d line = (goal - positions[bound.chain.joints.front()]).cast<double>().normalized();
  double worst = 0.0;
  for (size_t i = 0; i + 1 < bound.chain.joints.size(); ++i) {
    const Eigen::Vector3d bone =
        (positions[bound.chain.joints[i + 1]] - positions[bound.chain.joints[i]]).cast<double>();
    if (bone.norm() < 1e-7) continue;
    worst = std::max(worst, std::atan2(bone.cross(line).norm(), bone.dot(line)));
  }
  return worst;
}

inline bool samePose(const Pose& a, const Pose& b) {
  if (a.jointCount() != b.jointCount()) return false;
  for (int j = 0; j < a.jointCount(); ++j) {
    if (std::memcmp(a.local[j].rotation.coeffs().data(), b.local[j].rotation.coeffs().data(),
                    4 * sizeof(float)) != 0 ||
        a.local[j].translation != b.local[j].translation || a.local[j].scale != b.local[j].scale) {
      return false;
    }
  }
  return true;
}

// The largest limit violation of the bound chain in `pose`, radians.
inline double limitViolation(const BoundSolver& bound, const Pose& pose) {
  ChainState state;
  EXPECT_TRUE(state.bind(bound.skeleton, bound.chain).ok());
  state.load(pose);
  return state.maxConstraintViolation();
}

// Solves from the bound start pose; fails the test on an error.
inline SolveResult solveFromStart(BoundSolver& bound, const IkTarget& target, Pose& pose,
                                  const SolveParameters& parameters = {}) {
  pose = bound.start;
  Result<SolveResult> result = bound.solver->solve(pose, target, parameters);
  EXPECT_TRUE(result.ok()) << result.error().toString();
  return result.ok() ? result.value() : SolveResult{};
}

}  // namespace rigforge::testing

namespace rigforge::testing {

// Puts a mix of limits on every joint of `chain`: a 0.7 rad cone, a hinge about the rest X axis in
// [-0.3, 1.4] rad, a cone with a ±0.4 rad twist range, in turn.
inline void addMixedLimits(IkChain& chain) {
  for (size_t i = 0; i < chain.joints.size(); ++i) {
    JointConstraint constraint;
    constraint.joint = chain.joints[i];
    switch (i % 3) {
      case 0:
        constraint.kind = ConstraintKind::kBallSocket;
        constraint.coneAngle = 0.7f;
        break;
      case 1:
        constraint.kind = ConstraintKind::kHinge;
        constraint.axis = Vec3::UnitX();
        constraint.minAngle = -0.3f;
        constraint.maxAngle = 1.4f;
        break;
      default: {
        constraint.kind = ConstraintKind::kBallSocket;
        constraint.coneAngle = 0.9f;
        JointConstraint twist;
        twist.joint = chain.joints[i];
        twist.kind = ConstraintKind::kTwist;
        twist.minAngle = -0.4f;
        twist.maxAngle = 0.4f;
        chain.constraints.push_back(twist);
      }
    }
    chain.constraints.push_back(constraint);
  }
}

// A target the limited chain reaches: the effector of a random pose projected onto the chain's limits.
inline IkTarget limitedReachableTarget(const Skeleton& skeleton, const IkChain& chain, unsigned seed) {
  Pose pose = bentPose(skeleton, seed * 7919u + 13u, 1.2f);
  ChainState state;
  EXPECT_TRUE(state.bind(skeleton, chain).ok());
  state.load(pose);
  for (int i = 0; i < state.size(); ++i) state.applyConstraints(i);
  state.updateFrom(0);
  state.store(pose);
  IkTarget target;
  target.position = computeJointPositions(skeleton, pose)[chain.joints.back()];
  return target;
}

// Share of seeded reachable targets the solver meets within `parameters`, from the bound start pose.
inline double successRate(BoundSolver& bound, int targets, const SolveParameters& parameters,
                          double* meanIterations = nullptr) {
  int met = 0;
  long iterations = 0;
  Pose pose;
  for (int t = 0; t < targets; ++t) {
    const IkTarget target = reachableTarget(bound.skeleton, bound.chain, 1000u + static_cast<unsigned>(t));
    const SolveResult result = solveFromStart(bound, target, pose, parameters);
    if (result.converged && allFinite(pose)) ++met;
    iterations += result.iterations;
  }
  if (meanIterations) *meanIterations = static_cast<double>(iterations) / targets;
  return static_cast<double>(met) / targets;
}

}  // namespace rigforge::testing
