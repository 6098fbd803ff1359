#pragma once

#include <span>

#include "rigforge/core/animation.hpp"
#include "rigforge/core/skeleton.hpp"

namespace rigforge {

// Evaluates an AnimationClip at any time into a Pose: each track by its own interpolation, rotations on the
// shortest path, times outside the clip clamped to its first or last key. Joints without a track keep their
// rest transform. The sampler keeps one cursor per track so that playing forward costs O(1) per track (random
// access bisects); it allocates only in its constructor. Linear rotations use an exact-to-float series slerp
// for keys less than about 91° apart and the trigonometric slerp beyond; cubic-spline values follow glTF 2.0
// Appendix C (tangents scaled by the key interval, quaternions normalized). A NaN time samples the start.
class ClipSampler {
 public:
  ClipSampler(const Skeleton& skeleton, const AnimationClip& clip);

  // Writes the pose at `timeSeconds` into `pose.local`, which must have one entry per skeleton joint.
  void sample(float timeSeconds, Pose& pose);

 private:
  const Skeleton* skeleton_;
  const AnimationClip* clip_;
  std::vector<int> cursors_;  // per track entry × 3 (translation, rotation, scale): last key index used
};

// Convenience: the pose of `clip` at `timeSeconds` (allocates the pose).
Pose samplePose(const Skeleton& skeleton, const AnimationClip& clip, float timeSeconds);

}  // namespace rigforge
