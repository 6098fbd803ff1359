#pragma once

#include <cmath>
#include <random>
#include <string>

#include "rigforge/core/animation.hpp"
#include "rigforge/core/skeleton.hpp"

namespace rigforge::testing {

// The shape of a generated humanoid: joint counts per chain, optional limbs, and proportions.
struct HumanoidShape {
  int spineJoints = 3;  // joints from the pelvis (exclusive) to the chest
  int armJoints = 4;    // clavicle, upper arm, forearm, hand (2 extra: twist joints in the forearm)
  int legJoints = 4;    // upper leg, lower leg, foot, toe (5: a hip-offset joint first, like CMU)
  bool leftArm = true;
  bool tail = false;
  bool fingers = false;    // five three-joint fingers on each hand
  float scale = 1.0f;      // all lengths
  float legLength = 1.0f;  // extra factor on the legs
};

// A T-pose humanoid, +Y up, facing +Z, left +X, standing on y = 0, with generic names (no name profile),
// so that limbs are found and labelled from geometry.
inline Skeleton makeHumanoid(const HumanoidShape& shape) {
  Skeleton skeleton;
  skeleton.name = "synthetic";
  const float s = shape.scale;
  const float leg = 0.92f * shape.legLength;
  const auto at = [&](float x, float y, float z) {
    Transform t;
    t.translation = Vec3(x, y, z) * s;
    return t;
  };
  const int pelvis = skeleton.addJoint("pelvis", kNoParent, at(0.0f, leg, 0.0f));
  int chest = pelvis;
  for (int i = 0; i < shape.spineJoints; ++i)
    chest = skeleton.addJoint("spine" + std::to_string(i), chest,
                              at(0.0f, 0.45f / static_cast<float>(shape.spineJoints), 0.0f));
  const int neck = skeleton.addJoint("neck", chest, at(0.0f, 0.12f, 0.0f));
  const int head = skeleton.addJoint("head", neck, at(0.0f, 0.1f, 0.01f));
  skeleton.addJoint("head_end", head, at(0.0f, 0.2f, 0.0f));
  for (int side = 0; side < 2; ++side) {
    const float x = side == 0 ? 1.0f : -1.0f;
    const std::string tag = side == 0 ? "_a" : "_b";
    if (side == 0 && !shape.leftArm) continue;
    int joint = skeleton.addJoint("clav" + tag, chest, at(x * 0.04f, 0.05f, 0.0f));
    joint = skeleton.addJoint("upper" + tag, joint, at(x * 0.14f, 0.0f, 0.0f));
    const int extra = shape.armJoints - 4;
    joint = skeleton.addJoint("fore" + tag, joint, at(x * 0.28f, 0.0f, 0.0f));
    for (int i = 0; i < extra; ++i)
      joint = skeleton.addJoint("twist" + std::to_string(i) + tag, joint,
                                at(x * 0.25f / static_cast<float>(extra + 1), 0.0f, 0.0f));
    joint = skeleton.addJoint("hand" + tag, joint, at(x * 0.25f / static_cast<float>(extra + 1), 0.0f, 0.0f));
    if (!shape.fingers) {
      skeleton.addJoint("hand_end" + tag, joint, at(x * 0.08f, 0.0f, 0.0f));
      continue;
    }
    for (int finger = 0; finger < 5; ++finger) {
      const float z = 0.03f - 0.015f * static_cast<float>(finger);
      int bone = skeleton.addJoint("f" + std::to_string(finger) + "0" + tag, joint,
                                   at(x * (finger == 0 ? 0.02f : 0.08f), 0.0f, z));
      for (int k = 1; k < 3; ++k)
        bone = skeleton.addJoint("f" + std::to_string(finger) + std::to_string(k) + tag, bone,
                                 at(x * 0.025f, 0.0f, 0.0f));
    }
  }
  for (int side = 0; side < 2; ++side) {
    const float x = side == 0 ? 1.0f : -1.0f;
    const std::string tag = side == 0 ? "_a" : "_b";
    int joint = pelvis;
    if (shape.legJoints >= 5) joint = skeleton.addJoint("hipbone" + tag, joint, at(x * 0.02f, -0.02f, 0.0f));
    const float hipX = shape.legJoints >= 5 ? 0.07f : 0.09f;
    joint =
        skeleton.addJoint("thigh" + tag, joint, at(x * hipX, shape.legJoints >= 5 ? -0.03f : -0.05f, 0.0f));
    joint = skeleton.addJoint("shin" + tag, joint, at(0.0f, -0.42f * shape.legLength, 0.0f));
    joint = skeleton.addJoint("foot" + tag, joint, at(0.0f, -0.40f * shape.legLength, 0.0f));
    joint = skeleton.addJoint("toe" + tag, joint, at(0.0f, -0.05f, 0.12f));
    skeleton.addJoint("toe_end" + tag, joint, at(0.0f, 0.0f, 0.06f));
  }
  if (shape.tail) {
    int joint = skeleton.addJoint("tail0", pelvis, at(0.0f, -0.02f, -0.1f));
    for (int i = 1; i < 4; ++i)
      joint = skeleton.addJoint("tail" + std::to_string(i), joint, at(0.0f, -0.04f, -0.12f));
  }
  return skeleton;
}

// A seeded walk-like clip: every non-end joint sways with smooth random sinusoids (amplitude ≤ 0.35 rad),
// the pelvis walks forward along +Z and bobs, at 60 fps for `frames` frames.
inline AnimationClip makeMotion(const Skeleton& skeleton, int frames, unsigned seed) {
  std::mt19937 random(seed);
  std::uniform_real_distribution<float> uniform(-1.0f, 1.0f);
  AnimationClip clip;
  clip.name = "synthetic_walk";
  for (int j = 0; j < skeleton.jointCount(); ++j) {
    if (skeleton.jointNames[static_cast<size_t>(j)].find("_end") != std::string::npos) continue;
    JointTracks tracks;
    tracks.joint = j;
    const Vec3 axis = Vec3(uniform(random), uniform(random), uniform(random)).normalized();
    const float amplitude = 0.35f * std::abs(uniform(random));
    const float frequency = 0.5f + std::abs(uniform(random));
    const float phase = 3.0f * uniform(random);
    for (int f = 0; f < frames; ++f) {
      const float t = static_cast<float>(f) / 60.0f;
      tracks.rotation.times.push_back(t);
      const Quat sway(Eigen::AngleAxisf(amplitude * std::sin(6.2831853f * frequency * t + phase), axis));
      tracks.rotation.values.push_back(
          (skeleton.restPose[static_cast<size_t>(j)].rotation * sway).normalized());
      if (j == 0) {
        tracks.translation.times.push_back(t);
        tracks.translation.values.push_back(skeleton.restPose[0].translation +
                                            Vec3(0.0f, 0.03f * std::sin(12.0f * t), 1.2f * t));
      }
    }
    clip.tracks.push_back(std::move(tracks));
  }
  return clip;
}

}  // namespace rigforge::testing
