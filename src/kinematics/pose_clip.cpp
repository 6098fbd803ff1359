#include "rigforge/kinematics/pose_clip.hpp"

#include <cmath>
#include <vector>

namespace rigforge {

namespace {

bool rotationDiffers(const Quat& a, const Quat& b) { return 1.0f - std::abs(a.dot(b)) > 1e-6f; }

}  // namespace

AnimationClip bakeClip(const Skeleton& skeleton, std::span<const Transform> locals,
                       std::span<const float> times, const std::string& name, int skeletonIndex,
                       BakedTracks tracks) {
  AnimationClip clip;
  clip.name = name;
  clip.skeleton = skeletonIndex;
  const size_t joints = static_cast<size_t>(skeleton.jointCount());
  const size_t frames = times.size();
  const bool every = tracks == BakedTracks::kEvery;
  for (size_t j = 0; j < joints; ++j) {
    const Transform& rest = skeleton.restPose[j];
    bool rotates = every;
    bool moves = every;
    bool scales = every;
    for (size_t f = 0; f < frames; ++f) {
      const Transform& local = locals[f * joints + j];
      rotates = rotates || rotationDiffers(local.rotation, rest.rotation);
      moves = moves || (local.translation - rest.translation).norm() > 1e-6f;
      scales = scales || (local.scale - rest.scale).norm() > 1e-6f;
    }
    if (!rotates && !moves && !scales) continue;
    JointTracks joint;
    joint.joint = static_cast<int>(j);
    const std::vector<float> keyTimes(times.begin(), times.end());
    if (moves) {
      joint.translation.times = keyTimes;
      for (size_t f = 0; f < frames; ++f)
        joint.translation.values.push_back(locals[f * joints + j].translation);
    }
    if (rotates) {
      joint.rotation.times = keyTimes;
      joint.rotation.values.reserve(frames);
      Quat previous = locals[j].rotation;
      for (size_t f = 0; f < frames; ++f) {
        Quat value = locals[f * joints + j].rotation.normalized();
        if (value.dot(previous) < 0.0f) value.coeffs() = -value.coeffs();
        joint.rotation.values.push_back(value);
        previous = value;
      }
    }
    if (scales) {
      joint.scale.times = keyTimes;
      for (size_t f = 0; f < frames; ++f) joint.scale.values.push_back(locals[f * joints + j].scale);
    }
    clip.tracks.push_back(std::move(joint));
  }
  return clip;
}

}  // namespace rigforge
