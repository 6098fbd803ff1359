#include "rigforge/retarget/clip_bake.hpp"

#include <algorithm>
#include <cmath>

namespace rigforge {

std::vector<float> retargetFrameTimes(const AnimationClip& clip, float fps) {
  if (fps > 0.0f) {
    const float start = clip.startTime();
    const float duration = clip.duration();
    const int count = static_cast<int>(std::ceil(duration * fps - 1e-4f)) + 1;
    std::vector<float> times(static_cast<size_t>(std::max(count, 1)));
    for (int k = 0; k < count; ++k)
      times[static_cast<size_t>(k)] = std::min(start + static_cast<float>(k) / fps, start + duration);
    return times;
  }
  const std::vector<float>* densest = nullptr;
  for (const JointTracks& tracks : clip.tracks) {
    for (const std::vector<float>* times :
         {&tracks.translation.times, &tracks.rotation.times, &tracks.scale.times}) {
      if (!densest || times->size() > densest->size()) densest = times;
    }
  }
  if (!densest || densest->empty()) return {0.0f};
  return *densest;
}

namespace {

bool rotationDiffers(const Quat& a, const Quat& b) { return 1.0f - std::abs(a.dot(b)) > 1e-6f; }

}  // namespace

AnimationClip bakeClip(const Skeleton& skeleton, std::span<const Transform> locals,
                       std::span<const float> times, const std::string& name, int skeletonIndex) {
  AnimationClip clip;
  clip.name = name;
  clip.skeleton = skeletonIndex;
  const size_t joints = static_cast<size_t>(skeleton.jointCount());
  const size_t frames = times.size();
  for (size_t j = 0; j < joints; ++j) {
    const Transform& rest = skeleton.restPose[j];
    bool rotates = false;
    bool moves = false;
    bool scales = false;
    for (size_t f = 0; f < frames; ++f) {
      const Transform& local = locals[f * joints + j];
      rotates = rotates || rotationDiffers(local.rotation, rest.rotation);
      moves = moves || (local.translation - rest.translation).norm() > 1e-6f;
      scales = scales || (local.scale - rest.scale).norm() > 1e-6f;
    }
    if (!rotates && !moves && !scales) continue;
    JointTracks tracks;
    tracks.joint = static_cast<int>(j);
    const std::vector<float> keyTimes(times.begin(), times.end());
    if (rotates) {
      tracks.rotation.times = keyTimes;
      tracks.rotation.values.reserve(frames);
      Quat previous = locals[j].rotation;
      for (size_t f = 0; f < frames; ++f) {
        Quat value = locals[f * joints + j].rotation.normalized();
        if (value.dot(previous) < 0.0f) value.coeffs() = -value.coeffs();
        tracks.rotation.values.push_back(value);
        previous = value;
      }
    }
    if (moves) {
      tracks.translation.times = keyTimes;
      for (size_t f = 0; f < frames; ++f)
        tracks.translation.values.push_back(locals[f * joints + j].translation);
    }
    if (scales) {
      tracks.scale.times = keyTimes;
      for (size_t f = 0; f < frames; ++f) tracks.scale.values.push_back(locals[f * joints + j].scale);
    }
    clip.tracks.push_back(std::move(tracks));
  }
  return clip;
}

Character withRetargetedClip(Character target, AnimationClip clip, bool keepTargetClips) {
  const std::string name = clip.name;
  const std::string skeletonName = target.skeletons[static_cast<size_t>(clip.skeleton)].name;
  if (keepTargetClips) {
    const int existing = target.findClip(name);
    if (existing >= 0) {
      target.clips[static_cast<size_t>(existing)] = std::move(clip);
    } else {
      target.clips.push_back(std::move(clip));
    }
  } else {
    target.clips.clear();
    target.clips.push_back(std::move(clip));
  }
  target.source.conversions.push_back("Retargeted clip '" + name + "' onto skeleton '" + skeletonName + "'.");
  return target;
}

}  // namespace rigforge
