#include "rigforge/kinematics/clip_resample.hpp"

#include <cmath>

#include "rigforge/kinematics/clip_sampler.hpp"

namespace rigforge {

Result<AnimationClip> resampleClip(const Skeleton& skeleton, const AnimationClip& clip, float fps) {
  if (!std::isfinite(fps) || fps <= 0.0f) {
    return makeError(ErrorCode::kUsage, "expected a positive frame rate, found " + std::to_string(fps));
  }
  const float start = clip.startTime();
  const float duration = clip.duration();
  const int intervals = std::max(0, static_cast<int>(std::ceil(duration * fps - 1e-4f)));
  const int frames = intervals + 1;

  AnimationClip result;
  result.name = clip.name;
  result.skeleton = clip.skeleton;
  result.tracks.reserve(clip.tracks.size());
  for (const JointTracks& source : clip.tracks) {
    JointTracks tracks;
    tracks.joint = source.joint;
    const auto prepare = [frames](auto& track, bool present) {
      if (!present) return;
      track.interpolation = Interpolation::kLinear;
      track.times.reserve(frames);
      track.values.reserve(frames);
    };
    prepare(tracks.translation, !source.translation.empty());
    prepare(tracks.rotation, !source.rotation.empty());
    prepare(tracks.scale, !source.scale.empty());
    result.tracks.push_back(std::move(tracks));
  }

  ClipSampler sampler(skeleton, clip);
  Pose pose = Pose::rest(skeleton);
  for (int frame = 0; frame < frames; ++frame) {
    const float time = frame == intervals ? start + duration : start + static_cast<float>(frame) / fps;
    sampler.sample(time, pose);
    for (size_t t = 0; t < clip.tracks.size(); ++t) {
      const JointTracks& source = clip.tracks[t];
      JointTracks& target = result.tracks[t];
      const Transform& local = pose.local[source.joint];
      if (!source.translation.empty()) {
        target.translation.times.push_back(time);
        target.translation.values.push_back(local.translation);
      }
      if (!source.rotation.empty()) {
        target.rotation.times.push_back(time);
        target.rotation.values.push_back(local.rotation);
      }
      if (!source.scale.empty()) {
        target.scale.times.push_back(time);
        target.scale.values.push_back(local.scale);
      }
    }
  }
  return result;
}

}  // namespace rigforge
