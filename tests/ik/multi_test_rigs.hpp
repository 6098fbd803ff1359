#pragma once

#include <cmath>
#include <initializer_list>
#include <random>
#include <string>

#include "rigforge/core/skeleton.hpp"
#include "rigforge/ik/ik_armature.hpp"
#include "rigforge/kinematics/forward_kinematics.hpp"
#include "support/test_math.hpp"

namespace rigforge::testing {

// A small humanoid upper body and one leg, in metres, +Y up: hips → spine → chest → neck → head, chest →
// {left, right} shoulder → arm → forearm → hand, hips → left up-leg → leg → foot. The arms hang out
// sideways along ±X so the elbows start bent a little (see `bentRest`).
inline Skeleton multiTestSkeleton(float legScale = 1.0f) {
  Skeleton s;
  s.name = "multi-test";
  const auto add = [&](const char* name, int parent, Vec3 t) {
    Transform rest;
    rest.translation = t;
    return s.addJoint(name, parent, rest);
  };
  const int hips = add("hips", kNoParent, {0.0f, 1.0f, 0.0f});
  const int spine = add("spine", hips, {0.0f, 0.12f, 0.0f});
  const int chest = add("chest", spine, {0.0f, 0.15f, 0.0f});
  const int neck = add("neck", chest, {0.0f, 0.2f, 0.0f});
  add("head", neck, {0.0f, 0.1f, 0.0f});
  for (const float side : {1.0f, -1.0f}) {
    const std::string prefix = side > 0 ? "left" : "right";
    const int shoulder = add((prefix + "Shoulder").c_str(), chest, {side * 0.05f, 0.15f, 0.0f});
    const int arm = add((prefix + "Arm").c_str(), shoulder, {side * 0.12f, 0.0f, 0.0f});
    const int fore = add((prefix + "ForeArm").c_str(), arm, {side * 0.28f, 0.0f, 0.02f});
    add((prefix + "Hand").c_str(), fore, {side * 0.25f, 0.0f, 0.0f});
  }
  const int upLeg = add("leftUpLeg", hips, {0.1f, -0.05f, 0.0f});
  s.restPose[upLeg].scale = Vec3::Constant(legScale);
  const int leg = add("leftLeg", upLeg, {0.0f, -0.42f, 0.01f});
  add("leftFoot", leg, {0.0f, -0.4f, 0.0f});
  return s;
}

inline IkChain chainOf(const Skeleton& skeleton, const char* root, const char* effector, const char* name,
                       SolverKind solver = SolverKind::kFabrik) {
  IkChain chain = makeChain(skeleton, root, effector).value();
  chain.name = name;
  chain.solver = solver;
  return chain;
}

// Two arms from the hips, sharing hips → spine → chest (a sub-base at the chest).
inline IkArmature twoArmArmature(const Skeleton& skeleton, ArmatureMode mode) {
  IkArmature armature;
  armature.name = "two-arms";
  armature.mode = mode;
  armature.chains.push_back({chainOf(skeleton, "hips", "leftHand", "left"), 0});
  armature.chains.push_back({chainOf(skeleton, "hips", "rightHand", "right"), 0});
  return armature;
}

// A pose with every joint turned by a random rotation of up to `maxAngle` radians (fixed seed).
inline Pose randomPose(const Skeleton& skeleton, unsigned seed, float maxAngle) {
  std::mt19937 random(seed);
  std::uniform_real_distribution<float> unit(-1.0f, 1.0f);
  Pose pose = Pose::rest(skeleton);
  for (Transform& local : pose.local) {
    Vec3 axis(unit(random), unit(random), unit(random));
    if (axis.norm() < 1e-3f) axis = Vec3::UnitX();
    local.rotation =
        (Quat(Eigen::AngleAxisf(maxAngle * unit(random), axis.normalized())) * local.rotation).normalized();
  }
  return pose;
}

// `pose` with the named joints back at their rest rotation (so that a limb's target, taken from the pose,
// stays reachable from the limb's root when the joints above it are left at rest).
inline Pose withRest(const Skeleton& skeleton, Pose pose, std::initializer_list<const char*> names) {
  for (const char* name : names) {
    const int joint = skeleton.findJoint(name);
    pose.local[joint].rotation = skeleton.restPose[joint].rotation;
  }
  return pose;
}

inline Vec3 jointPosition(const Skeleton& skeleton, const Pose& pose, const char* name) {
  return computeJointPositions(skeleton, pose)[skeleton.findJoint(name)];
}

}  // namespace rigforge::testing
