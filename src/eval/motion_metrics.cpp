#include "motion_metrics.hpp"

#include <algorithm>
#include <cmath>

#include "rigforge/kinematics/forward_kinematics.hpp"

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
  double total = 0.0;
  size_t samples = 0;
  for (size_t f = 1; f + 1 < frames; ++f) {
    const double before = times[f] - times[f - 1];
    const double after = times[f + 1] - times[f];
    if (before <= 0.0 || after <= 0.0) continue;
    for (size_t j = 0; j < n; ++j) {
      const Eigen::Vector3d velocityIn =
          (positions[f * n + j] - positions[(f - 1) * n + j]).cast<double>() / before;
      const Eigen::Vector3d velocityOut =
          (positions[(f + 1) * n + j] - positions[f * n + j]).cast<double>() / after;
      total += ((velocityOut - velocityIn) / (0.5 * (before + after))).norm();
      ++samples;
    }
  }
  return samples > 0 ? total / static_cast<double>(samples) : 0.0;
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
  const std::vector<Vec3> rest = computeJointPositions(skeleton, Pose::rest(skeleton));
  double worst = 0.0;
  for (size_t j = 0; j < n; ++j) {
    const int parent = skeleton.parents[j];
    if (parent == kNoParent || static_cast<int>(j) == translatedJoint) continue;
    const double restLength = (rest[j] - rest[static_cast<size_t>(parent)]).norm();
    for (size_t f = 0; f < frames; ++f) {
      const double length = (positions[f * n + j] - positions[f * n + static_cast<size_t>(parent)]).norm();
      worst = std::max(worst, std::abs(length - restLength));
    }
  }
  return worst;
}

}  // namespace rigforge
