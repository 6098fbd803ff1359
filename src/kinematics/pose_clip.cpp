#include "rigforge/kinematics/pose_clip.hpp"

#include <cmath>
#include <vector>

namespace rigforge {

namespace {

bool rotationDiffers(const Quat& a, const Quat& b) { return 1.0f - std::abs(a.dot(b)) > 1e-6f; }

// bakeClip over any storage: `localAt(f, j)` is joint j's local transform at frame f.
template <typename LocalAt>
AnimationClip bakeFrames(const Skeleton& skeleton, LocalAt&& localAt, std::span<const float> times,
                         const std::string& name, int skeletonIndex, BakedTracks tracks) {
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
      const Transform local = localAt(f, j);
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
      joint.translation.values.reserve(frames);
      for (size_t f = 0; f < frames; ++f) joint.translation.values.push_back(localAt(f, j).translation);
    }
    if (rotates) {
      joint.rotation.times = keyTimes;
      joint.rotation.values.reserve(frames);
      Quat previous = frames > 0 ? localAt(0, j).rotation : Quat::Identity();
      for (size_t f = 0; f < frames; ++f) {
        Quat value = localAt(f, j).rotation.normalized();
        if (value.dot(previous) < 0.0f) value.coeffs() = -value.coeffs();
        joint.rotation.values.push_back(value);
        previous = value;
      }
    }
    if (scales) {
      joint.scale.times = keyTimes;
      joint.scale.values.reserve(frames);
      for (size_t f = 0; f < frames; ++f) joint.scale.values.push_back(localAt(f, j).scale);
    }
    clip.tracks.push_back(std::move(joint));
  }
  return clip;
}

}  // namespace

AnimationClip bakeClip(const Skeleton& skeleton, std::span<const Transform> locals,
                       std::span<const float> times, const std::string& name, int skeletonIndex,
                       BakedTracks tracks) {
  const size_t joints = static_cast<size_t>(skeleton.jointCount());
  return bakeFrames(
      skeleton, [&](size_t f, size_t j) -> const Transform& { return locals[f * joints + j]; }, times, name,
      skeletonIndex, tracks);
}

AnimationClip bakeClip(const Skeleton& skeleton, const PoseFrames& frames, std::span<const float> times,
                       const std::string& name, int skeletonIndex, BakedTracks tracks) {
  return bakeFrames(
      skeleton, [&](size_t f, size_t j) { return frames.local(f, j); }, times, name, skeletonIndex, tracks);
}

}  // namespace rigforge
