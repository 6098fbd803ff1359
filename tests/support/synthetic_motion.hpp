#pragma once

#include <cmath>
#include <random>
#include <vector>

#include "rigforge/core/animation.hpp"
#include "rigforge/core/skeleton.hpp"

namespace rigforge::testing {

// A seeded walk-like clip: every joint with children sways with smooth random sinusoids (amplitude ≤ 0.35
// rad), the root walks forward along +Z and bobs, at 60 fps for `frames` frames.
inline AnimationClip makeMotion(const Skeleton& skeleton, int frames, unsigned seed) {
  std::mt19937 random(seed);
  std::uniform_real_distribution<float> uniform(-1.0f, 1.0f);
  AnimationClip clip;
  clip.name = "synthetic_walk";
  std::vector<bool> hasChildren(static_cast<size_t>(skeleton.jointCount()), false);
  for (int parent : skeleton.parents) {
    if (parent != kNoParent) hasChildren[static_cast<size_t>(parent)] = true;
  }
  for (int j = 0; j < skeleton.jointCount(); ++j) {
    if (!hasChildren[static_cast<size_t>(j)]) continue;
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
