#include "rigforge/kinematics/clip_sampler.hpp"

#include <algorithm>
#include <cmath>

#include "fast_slerp.hpp"

namespace rigforge {

namespace {

// Index k of the key interval [times[k], times[k+1]) holding `time`, for a track of at least two keys and a
// time strictly inside its range. Tries the cursor and its successor first (forward playback), then bisects.
EIGEN_ALWAYS_INLINE int findInterval(const std::vector<float>& times, float time, int& cursor) {
  const int last = static_cast<int>(times.size()) - 2;
  int k = std::clamp(cursor, 0, last);
  if (times[k] <= time) {
    if (time < times[k + 1]) return cursor = k;
    if (k + 1 <= last && time < times[k + 2]) return cursor = k + 1;
  }
  const auto upper = std::upper_bound(times.begin(), times.end(), time);
  k = static_cast<int>(upper - times.begin()) - 1;
  return cursor = std::clamp(k, 0, last);
}

// A key value as it goes into a pose: vectors unchanged, quaternions normalized (identity for a zero key).
EIGEN_ALWAYS_INLINE Vec3 poseValue(const Vec3& value) { return value; }

EIGEN_ALWAYS_INLINE Quat poseValue(const Quat& value) {
  const float norm = value.norm();
  return norm > 0.0f && std::isfinite(norm) ? Quat(value.coeffs() / norm) : Quat::Identity();
}

EIGEN_ALWAYS_INLINE Vec3 interpolateLinear(const Vec3& a, const Vec3& b, float u) { return a + (b - a) * u; }
EIGEN_ALWAYS_INLINE Quat interpolateLinear(const Quat& a, const Quat& b, float u) {
  return detail::slerpShortestFast(a, b, u);
}

// glTF 2.0 Appendix C cubic Hermite spline: p = (2u³−3u²+1)·v0 + (u³−2u²+u)·Δ·b0 + (−2u³+3u²)·v1 +
// (u³−u²)·Δ·a1, with b0 the out-tangent of key k, a1 the in-tangent of key k+1 and Δ the key interval in
// seconds.
EIGEN_ALWAYS_INLINE Vec3 hermite(const Vec3& v0, const Vec3& b0, const Vec3& v1, const Vec3& a1, float u,
                                 float delta) {
  const float u2 = u * u, u3 = u2 * u;
  return (2.0f * u3 - 3.0f * u2 + 1.0f) * v0 + ((u3 - 2.0f * u2 + u) * delta) * b0 +
         (-2.0f * u3 + 3.0f * u2) * v1 + ((u3 - u2) * delta) * a1;
}

EIGEN_ALWAYS_INLINE Quat hermite(const Quat& v0, const Quat& b0, const Quat& v1, const Quat& a1, float u,
                                 float delta) {
  const float u2 = u * u, u3 = u2 * u;
  const Vec4 coeffs = (2.0f * u3 - 3.0f * u2 + 1.0f) * v0.coeffs() +
                      ((u3 - 2.0f * u2 + u) * delta) * b0.coeffs() + (-2.0f * u3 + 3.0f * u2) * v1.coeffs() +
                      ((u3 - u2) * delta) * a1.coeffs();
  return poseValue(Quat(coeffs));
}

// The value of `track` at `time`, clamped to the track's first and last key.
template <typename Value>
EIGEN_ALWAYS_INLINE Value evaluate(const Track<Value>& track, float time, int& cursor) {
  const int keys = track.keyCount();
  if (keys == 1 || !(time > track.times.front())) return poseValue(track.keyValue(0));
  if (time >= track.times.back()) return poseValue(track.keyValue(keys - 1));
  const int k = findInterval(track.times, time, cursor);
  const float t0 = track.times[k];
  const float delta = track.times[k + 1] - t0;
  const float u = std::clamp((time - t0) / delta, 0.0f, 1.0f);
  switch (track.interpolation) {
    case Interpolation::kStep:
      return poseValue(track.values[k]);
    case Interpolation::kLinear:
      return interpolateLinear(track.values[k], track.values[k + 1], u);
    case Interpolation::kCubicSpline:
      return hermite(track.values[3 * k + 1], track.values[3 * k + 2], track.values[3 * k + 4],
                     track.values[3 * k + 3], u, delta);
  }
  return track.keyValue(k);
}

}  // namespace

ClipSampler::ClipSampler(const Skeleton& skeleton, const AnimationClip& clip)
    : skeleton_(&skeleton), clip_(&clip), cursors_(3 * clip.tracks.size(), 0) {}

void ClipSampler::sample(float timeSeconds, Pose& pose) {
  const size_t jointCount = std::min(pose.local.size(), skeleton_->restPose.size());
  std::copy_n(skeleton_->restPose.begin(), jointCount, pose.local.begin());
  // NaN times are treated as the clip's start, so a bad clock never produces a NaN pose.
  const float time = std::isnan(timeSeconds) ? clip_->startTime() : timeSeconds;
  int* cursor = cursors_.data();
  for (const JointTracks& tracks : clip_->tracks) {
    if (tracks.joint < 0 || static_cast<size_t>(tracks.joint) >= jointCount) {
      cursor += 3;
      continue;
    }
    Transform& local = pose.local[tracks.joint];
    if (!tracks.translation.empty()) local.translation = evaluate(tracks.translation, time, cursor[0]);
    if (!tracks.rotation.empty()) local.rotation = evaluate(tracks.rotation, time, cursor[1]);
    if (!tracks.scale.empty()) local.scale = evaluate(tracks.scale, time, cursor[2]);
    cursor += 3;
  }
}

Pose samplePose(const Skeleton& skeleton, const AnimationClip& clip, float timeSeconds) {
  Pose pose = Pose::rest(skeleton);
  ClipSampler sampler(skeleton, clip);
  sampler.sample(timeSeconds, pose);
  return pose;
}

}  // namespace rigforge
