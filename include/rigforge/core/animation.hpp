#pragma once

#include <string>
#include <vector>

#include "rigforge/core/math.hpp"
#include "rigforge/core/result.hpp"

namespace rigforge {

// How a track's value varies between two keys (glTF's sampler interpolations).
enum class Interpolation {
  kStep,         // hold the earlier key's value
  kLinear,       // lerp for vectors, slerp on the shortest path for rotations
  kCubicSpline,  // cubic Hermite spline with per-key in- and out-tangents
};

const char* toString(Interpolation interpolation);

// Keyframes of one property of one joint. Key times are strictly increasing, in seconds. For kStep and
// kLinear, `values` holds one value per key. For kCubicSpline it holds three per key, in glTF's order:
// in-tangent, value, out-tangent (tangents in units per second).
template <typename Value>
struct Track {
  std::vector<float> times;   // seconds, strictly increasing
  std::vector<Value> values;  // one per key, or three per key for kCubicSpline
  Interpolation interpolation = Interpolation::kLinear;

  bool empty() const { return times.empty(); }
  int keyCount() const { return static_cast<int>(times.size()); }
  // The value of key `k` (the middle element of the triplet for cubic splines).
  const Value& keyValue(int k) const {
    return interpolation == Interpolation::kCubicSpline ? values[3 * k + 1] : values[k];
  }
};

// The animated properties of one joint: each track may be empty (the joint keeps that part of its rest pose).
struct JointTracks {
  int joint = 0;             // index into the clip's skeleton
  Track<Vec3> translation;   // in the parent's space, metres
  Track<Quat> rotation;      // unit quaternions, local
  Track<Vec3> scale;         // per-axis factors
};

// A named motion for one skeleton of a Character: a set of per-joint tracks with their own key times. A joint
// without tracks holds its rest pose. The clip's time range spans all keys of all tracks.
struct AnimationClip {
  std::string name;
  int skeleton = 0;                 // index into Character::skeletons
  std::vector<JointTracks> tracks;  // at most one entry per joint

  // Earliest and latest key time over all tracks, in seconds (0, 0 for a clip without keys).
  float startTime() const;
  float endTime() const;
  float duration() const { return endTime() - startTime(); }

  // Largest key count of any track.
  int maxKeyCount() const;
  // Frames per second implied by the median key spacing of the densest track, 0 without two keys.
  float estimatedFps() const;

  // The tracks of `joint`, or nullptr.
  const JointTracks* findTracks(int joint) const;
  JointTracks& tracksFor(int joint);

  // Checks increasing finite key times, value counts matching the interpolation, finite values and joint
  // indices below `jointCount`.
  Status validate(int jointCount) const;
};

}  // namespace rigforge
