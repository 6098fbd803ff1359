#include "motion_metrics.hpp"

#include <algorithm>
#include <cmath>

#include "rigforge/kinematics/forward_kinematics.hpp"
#include "rigforge/kinematics/motion_stats.hpp"

namespace rigforge {

double footSlidingCm(std::span<const Vec3> point, std::span<const std::uint8_t> contact, const Vec3& up) {
  const Vec3 unitUp = up.normalized();
  double total = 0.0;
  int count = 0;
  for (size_t f = 1; f < point.size() && f < contact.size(); ++f) {
    if (!contact[f] || !contact[f - 1]) continue;
    Vec3 step = point[f] - point[f - 1];
    step -= step.dot(unitUp) * unitUp;
    total += step.norm();
    ++count;
  }
  return count > 0 ? 100.0 * total / count : 0.0;
}

double meanAcceleration(std::span<const Vec3> positions, int count, std::span<const float> times) {
  const size_t n = static_cast<size_t>(count);
  const size_t frames = n > 0 ? positions.size() / n : 0;
  AccelerationMean jitter;
  for (size_t f = 0; f < frames; ++f) jitter.add(positions.subspan(f * n, n), times[f]);
  return jitter.mean();
}

Penetration floorPenetration(std::span<const float> lowestHeights, float floor) {
  Penetration result;
  if (lowestHeights.empty()) return result;
  double total = 0.0;
  for (float lowest : lowestHeights) {
    const double depth = std::max(0.0, static_cast<double>(floor - lowest));
    result.max = std::max(result.max, depth);
    total += depth;
  }
  result.mean = total / static_cast<double>(lowestHeights.size());
  return result;
}

double maxBoneLengthChange(const Skeleton& skeleton, std::span<const Vec3> positions, int translatedJoint) {
  const size_t n = static_cast<size_t>(skeleton.jointCount());
  const size_t frames = n > 0 ? positions.size() / n : 0;
  BoneLengthChange change(skeleton, translatedJoint);
  for (size_t f = 0; f < frames; ++f) change.add(positions.subspan(f * n, n));
  return change.worst();
}

}  // namespace rigforge
