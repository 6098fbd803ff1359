#pragma once

#include <algorithm>
#include <string>
#include <vector>

#include "rigforge/core/character.hpp"
#include "rigforge/io/options.hpp"
#include "rigforge/kinematics/clip_sampler.hpp"
#include "rigforge/kinematics/forward_kinematics.hpp"

namespace rigforge::testing {

// Import options that keep a synthetic file's numbers as they are: metres, +Y up, nothing detected.
inline ImportOptions asWritten() {
  ImportOptions options;
  options.metresPerUnit = 1.0f;
  options.up = UpAxis::kY;
  return options;
}

// Model-space joint positions of `character`'s first clip at `time`, keyed by joint name order of `names`.
inline std::vector<Vec3> positionsByName(const Character& character, float time,
                                         const std::vector<std::string>& names) {
  const Skeleton& skeleton = character.skeletons[0];
  const Pose pose =
      character.clips.empty() ? Pose::rest(skeleton) : samplePose(skeleton, character.clips[0], time);
  const std::vector<Vec3> positions = computeJointPositions(skeleton, pose);
  std::vector<Vec3> out;
  out.reserve(names.size());
  for (const std::string& name : names) {
    const int joint = skeleton.findJoint(name);
    out.push_back(joint >= 0 ? positions[joint] : Vec3::Constant(1e9f));
  }
  return out;
}

// Largest distance between the joint positions of two characters (matched by name) over `frames` instants
// `frameTime` apart.
inline float maxPositionError(const Character& a, const Character& b, int frames, float frameTime) {
  const std::vector<std::string>& names = a.skeletons[0].jointNames;
  float worst = 0.0f;
  for (int f = 0; f < frames; ++f) {
    const float t = static_cast<float>(f) * frameTime;
    const std::vector<Vec3> pa = positionsByName(a, t, names);
    const std::vector<Vec3> pb = positionsByName(b, t, names);
    for (size_t j = 0; j < pa.size(); ++j) worst = std::max(worst, (pa[j] - pb[j]).norm());
  }
  return worst;
}

}  // namespace rigforge::testing
