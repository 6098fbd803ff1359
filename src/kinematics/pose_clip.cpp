#include "rigforge/kinematics/pose_clip.hpp"

#include <algorithm>
#include <cmath>
#include <malloc.h>
#include <vector>

namespace rigforge {

namespace {

bool rotationDiffers(const Quat& a, const Quat& b) { return 1.0f - std::abs(a.dot(b)) > 1e-6f; }

// Which channels of one joint bakeClip keys.
struct JointChannels {
  bool rotates = false;
  bool moves = false;
  bool scales = false;
  bool any() const { return rotates || moves || scales; }
};

// The channels of joint `j` that leave its rest value at some frame (all of them with kEvery).
template <typename LocalAt>
JointChannels channelsOf(const Skeleton& skeleton, LocalAt&& localAt, size_t j, size_t frames,
                         BakedTracks tracks) {
  const Transform& rest = skeleton.restPose[j];
  const bool every = tracks == BakedTracks::kEvery;
  JointChannels channels{every, every, every};
  for (size_t f = 0; f < frames; ++f) {
    const Transform local = localAt(f, j);
    channels.rotates = channels.rotates || rotationDiffers(local.rotation, rest.rotation);
    channels.moves = channels.moves || (local.translation - rest.translation).norm() > 1e-6f;
    channels.scales = channels.scales || (local.scale - rest.scale).norm() > 1e-6f;
  }
  return channels;
}

// Empty tracks for every joint that gets one, with their key times and room for their values.
template <typename LocalAt>
AnimationClip emptyTracks(const Skeleton& skeleton, LocalAt&& localAt, std::span<const float> times,
                          const std::string& name, int skeletonIndex, BakedTracks tracks) {
  AnimationClip clip;
  clip.name = name;
  clip.skeleton = skeletonIndex;
  const size_t frames = times.size();
  for (size_t j = 0; j < static_cast<size_t>(skeleton.jointCount()); ++j) {
    const JointChannels channels = channelsOf(skeleton, localAt, j, frames, tracks);
    if (!channels.any()) continue;
    JointTracks joint;
    joint.joint = static_cast<int>(j);
    const std::vector<float> keyTimes(times.begin(), times.end());
    if (channels.moves) {
      joint.translation.times = keyTimes;
      joint.translation.values.reserve(frames);
    }
    if (channels.rotates) {
      joint.rotation.times = keyTimes;
      joint.rotation.values.reserve(frames);
    }
    if (channels.scales) {
      joint.scale.times = keyTimes;
      joint.scale.values.reserve(frames);
    }
    clip.tracks.push_back(std::move(joint));
  }
  return clip;
}

// Appends frames [first, end) to every track of `clip`, rotations kept in one hemisphere from frame to frame.
template <typename LocalAt>
void appendKeys(LocalAt&& localAt, size_t first, size_t end, AnimationClip& clip) {
  for (JointTracks& joint : clip.tracks) {
    const size_t j = static_cast<size_t>(joint.joint);
    for (size_t f = first; f < end; ++f) {
      const Transform local = localAt(f, j);
      if (!joint.translation.times.empty()) joint.translation.values.push_back(local.translation);
      if (!joint.scale.times.empty()) joint.scale.values.push_back(local.scale);
      if (joint.rotation.times.empty()) continue;
      Quat value = local.rotation.normalized();
      const std::vector<Quat>& values = joint.rotation.values;
      const Quat previous = values.empty() ? local.rotation : values.back();
      if (value.dot(previous) < 0.0f) value.coeffs() = -value.coeffs();
      joint.rotation.values.push_back(value);
    }
  }
}

}  // namespace

AnimationClip bakeClip(const Skeleton& skeleton, std::span<const Transform> locals,
                       std::span<const float> times, const std::string& name, int skeletonIndex,
                       BakedTracks tracks) {
  const size_t joints = static_cast<size_t>(skeleton.jointCount());
  const auto localAt = [&](size_t f, size_t j) -> const Transform& { return locals[f * joints + j]; };
  AnimationClip clip = emptyTracks(skeleton, localAt, times, name, skeletonIndex, tracks);
  appendKeys(localAt, 0, times.size(), clip);
  return clip;
}

AnimationClip bakeClip(const Skeleton& skeleton, const PoseFrames& frames, std::span<const float> times,
                       const std::string& name, int skeletonIndex, BakedTracks tracks) {
  const auto localAt = [&](size_t f, size_t j) { return frames.local(f, j); };
  AnimationClip clip = emptyTracks(skeleton, localAt, times, name, skeletonIndex, tracks);
  appendKeys(localAt, 0, times.size(), clip);
  return clip;
}

AnimationClip bakeClip(const Skeleton& skeleton, PoseFrames&& frames, std::span<const float> times,
                       const std::string& name, int skeletonIndex, BakedTracks tracks) {
  const auto localAt = [&](size_t f, size_t j) { return frames.local(f, j); };
  AnimationClip clip = emptyTracks(skeleton, localAt, times, name, skeletonIndex, tracks);
  for (size_t b = 0; b < frames.blocks.size(); ++b) {
    const size_t first = b * PoseFrames::kBlockFrames;
    appendKeys(localAt, first, std::min(times.size(), first + PoseFrames::kBlockFrames), clip);
    std::vector<Quat>().swap(frames.blocks[b]);
    malloc_trim(0);
  }
  frames.blocks.clear();
  return clip;
}

}  // namespace rigforge
