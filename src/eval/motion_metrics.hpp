#pragma once

#include <cstdint>
#include <span>

#include "rigforge/core/math.hpp"
#include "rigforge/core/skeleton.hpp"

namespace rigforge {

// Generic measures of a motion given as model-space positions per frame. `positions` is frame-major
// (frames × count); `times` are seconds, one per frame.

// Foot sliding: mean horizontal displacement (perpendicular to `up`) of one point between consecutive frames
// that are both in contact, in centimetres per contact frame. 0 without two consecutive contact frames.
double footSlidingCm(std::span<const Vec3> point, std::span<const std::uint8_t> contact, const Vec3& up);

// Jitter: mean magnitude of the second finite difference of every point over time (metres per second²), over
// all interior frames and all `count` points.
double meanAcceleration(std::span<const Vec3> positions, int count, std::span<const float> times);

// Depth below the floor (height `floor`) of the body's lowest point at each frame (`lowestHeights`, one per
// frame, metres along up): the largest and the mean over frames (0 when never below), metres.
struct Penetration {
  double max = 0.0;
  double mean = 0.0;
};
Penetration floorPenetration(std::span<const float> lowestHeights, float floor);

// Largest change of any bone's length (parent → child distance) against the rest pose over all frames,
// metres: ~0 for a retarget that only rotates joints. The bone ending at `translatedJoint` (the joint whose
// translation is animated, e.g. the pelvis under a scene root) is not counted.
double maxBoneLengthChange(const Skeleton& skeleton, std::span<const Vec3> positions,
                           int translatedJoint = -1);

}  // namespace rigforge
