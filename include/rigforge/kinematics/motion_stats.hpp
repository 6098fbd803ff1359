#pragma once

#include <span>
#include <vector>

#include "rigforge/core/math.hpp"
#include "rigforge/core/skeleton.hpp"

namespace rigforge {

// Jitter of a motion fed one frame of points at a time (model positions, metres, the same count every frame,
// times in seconds and increasing): the mean magnitude of the second finite difference of every point over
// every interior frame, metres per second². Frames whose neighbours share its time are skipped. Holds two
// frames, so a clip of any length needs no per-frame storage.
class AccelerationMean {
 public:
  void add(std::span<const Vec3> points, float time);
  double mean() const { return samples_ > 0 ? total_ / static_cast<double>(samples_) : 0.0; }

 private:
  std::vector<Vec3> before_, middle_;  // the two frames before the one added
  float beforeTime_ = 0.0f, middleTime_ = 0.0f;
  int frames_ = 0;
  double total_ = 0.0;
  size_t samples_ = 0;
};

// The largest change of any bone's length (parent → child distance of model positions) against the rest pose
// of `skeleton`, fed one frame of joint positions at a time, metres; the bone into `translatedJoint` (the
// joint root motion moves, -1 for none) is left out.
class BoneLengthChange {
 public:
  BoneLengthChange(const Skeleton& skeleton, int translatedJoint);
  void add(std::span<const Vec3> joints);
  double worst() const { return worst_; }

 private:
  std::vector<int> parents_;
  std::vector<double> restLengths_;  // per joint: the bone into it at rest, metres; < 0 for none counted
  double worst_ = 0.0;
};

}  // namespace rigforge
