#pragma once

#include <gtest/gtest.h>

#include <algorithm>
#include <string>

#include "rigforge/core/character.hpp"
#include "rigforge/kinematics/clip_sampler.hpp"

namespace rigforge::testing {

// The largest angle (radians) between joint `name`'s sampled local rotation and its rest rotation in the
// character's first clip, over frames 0, step, 2·step, … below `frames` at `fps`.
inline float largestTurnFromRest(const Character& character, const std::string& name, int frames, float fps,
                                 int step) {
  const Skeleton& skeleton = character.skeletons.at(0);
  const int joint = skeleton.findJoint(name);
  EXPECT_GE(joint, 0) << name;
  if (joint < 0) return -1.0f;
  float largest = 0.0f;
  for (int frame = 0; frame < frames; frame += step) {
    const Pose pose = samplePose(skeleton, character.clips.at(0), static_cast<float>(frame) / fps);
    largest = std::max(largest, pose.local[static_cast<size_t>(joint)].rotation.angularDistance(
                                    skeleton.restPose[static_cast<size_t>(joint)].rotation));
  }
  return largest;
}

}  // namespace rigforge::testing
