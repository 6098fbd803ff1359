#pragma once

#include <Eigen/Geometry>
#include <cmath>
#include <random>
#include <string>
#include <vector>

#include "rigforge/core/skeleton.hpp"
#include "rigforge/ik/ik_chain.hpp"
#include "rigforge/ik/ik_target.hpp"
#include "rigforge/kinematics/forward_kinematics.hpp"

// Seeded chains and targets shared by the IK tests: a skeleton that is one unbranched chain (optionally under
// a few ancestor joints), a bent start pose, and reachable or unreachable targets.
namespace rigforge::testing {

// A skeleton of `ancestors` lead-in joints and then `jointCount` chain joints, bones of the given lengths
// along each joint's +Y (metres), with small seeded rest rotations so the chain is not planar.
inline Skeleton makeChainSkeleton(int jointCount, float boneLength = 0.1f, unsigned seed = 1,
                                  int ancestors = 1, Vec3 scale = Vec3::Ones()) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<float> angle(-0.3f, 0.3f);
  Skeleton skeleton;
  skeleton.name = "chain" + std::to_string(jointCount);
  int parent = kNoParent;
  for (int a = 0; a < ancestors; ++a) {
    Transform rest;
    rest.translation = Vec3(0.0f, a == 0 ? 1.0f : 0.1f, 0.0f);
    rest.rotation = Quat(Eigen::AngleAxisf(0.2f, Vec3::UnitZ()));
    parent = skeleton.addJoint("lead" + std::to_string(a), parent, rest);
  }
  for (int i = 0; i < jointCount; ++i) {
    Transform rest;
    rest.translation =
        i == 0 && ancestors > 0 ? Vec3(0.0f, 0.05f, 0.0f) : Vec3(0.0f, i == 0 ? 0.0f : boneLength, 0.0f);
    rest.rotation =
        Quat(Eigen::AngleAxisf(angle(rng), Vec3::UnitX()) * Eigen::AngleAxisf(angle(rng), Vec3::UnitZ()));
    rest.scale = scale;
    parent = skeleton.addJoint("j" + std::to_string(i), parent, rest);
  }
  return skeleton;
}

// The chain over every non-lead joint of `skeleton` (from "j0" to the last joint).
inline IkChain chainOf(const Skeleton& skeleton) {
  IkChain chain;
  chain.name = "test";
  for (int joint = 0; joint < skeleton.jointCount(); ++joint) {
    if (skeleton.jointNames[joint].rfind("j", 0) == 0) chain.joints.push_back(joint);
  }
  return chain;
}

// The rest pose with every chain joint bent by a seeded rotation of up to `maxAngle` radians: a cold start.
inline Pose bentPose(const Skeleton& skeleton, unsigned seed, float maxAngle = 0.6f) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<float> component(-1.0f, 1.0f);
  std::uniform_real_distribution<float> amount(0.0f, maxAngle);
  Pose pose = Pose::rest(skeleton);
  for (int joint = 0; joint < skeleton.jointCount(); ++joint) {
    if (skeleton.jointNames[joint].rfind("j", 0) != 0) continue;
    Vec3 axis(component(rng), component(rng), component(rng));
    if (axis.norm() < 1e-3f) axis = Vec3::UnitX();
    pose.local[joint].rotation =
        (pose.local[joint].rotation * Quat(Eigen::AngleAxisf(amount(rng), axis.normalized()))).normalized();
  }
  return pose;
}

// A target the chain reaches: the effector position of a random pose of the chain (every joint turned by up
// to `maxAngle`), so a solution exists.
inline IkTarget reachableTarget(const Skeleton& skeleton, const IkChain& chain, unsigned seed,
                                float maxAngle = 1.2f) {
  const Pose pose = bentPose(skeleton, seed * 7919u + 13u, maxAngle);
  IkTarget target;
  target.position = computeJointPositions(skeleton, pose)[chain.joints.back()];
  return target;
}

// A target at `factor` × the chain's reach from its root, in a seeded random direction (factor > 1: out of
// reach).
inline IkTarget targetAtDistance(const Vec3& chainRoot, float reach, float factor, unsigned seed) {
  std::mt19937 rng(seed);
  std::normal_distribution<float> gauss(0.0f, 1.0f);
  Vec3 direction(gauss(rng), gauss(rng), gauss(rng));
  if (direction.norm() < 1e-3f) direction = Vec3::UnitY();
  IkTarget target;
  target.position = chainRoot + direction.normalized() * reach * factor;
  return target;
}

}  // namespace rigforge::testing
