#include "rigforge/kinematics/motion_stats.hpp"

#include <algorithm>
#include <cmath>

#include "rigforge/kinematics/forward_kinematics.hpp"

namespace rigforge {

void AccelerationMean::add(std::span<const Vec3> points, float time) {
  if (frames_ >= 2) {
    const double before = middleTime_ - beforeTime_;
    const double after = time - middleTime_;
    if (before > 0.0 && after > 0.0) {
      for (size_t j = 0; j < points.size(); ++j) {
        const Eigen::Vector3d velocityIn = (middle_[j] - before_[j]).cast<double>() / before;
        const Eigen::Vector3d velocityOut = (points[j] - middle_[j]).cast<double>() / after;
        total_ += ((velocityOut - velocityIn) / (0.5 * (before + after))).norm();
        ++samples_;
      }
    }
  }
  std::swap(before_, middle_);
  middle_.assign(points.begin(), points.end());
  beforeTime_ = middleTime_;
  middleTime_ = time;
  ++frames_;
}

BoneLengthChange::BoneLengthChange(const Skeleton& skeleton, int translatedJoint)
    : parents_(skeleton.parents), restLengths_(skeleton.parents.size(), -1.0) {
  const std::vector<Vec3> rest = computeJointPositions(skeleton, Pose::rest(skeleton));
  for (size_t j = 0; j < parents_.size(); ++j) {
    const int parent = parents_[j];
    if (parent == kNoParent || static_cast<int>(j) == translatedJoint) continue;
    restLengths_[j] = (rest[j] - rest[static_cast<size_t>(parent)]).norm();
  }
}

void BoneLengthChange::add(std::span<const Vec3> joints) {
  for (size_t j = 0; j < parents_.size(); ++j) {
    if (restLengths_[j] < 0.0) continue;
    const double length = (joints[j] - joints[static_cast<size_t>(parents_[j])]).norm();
    worst_ = std::max(worst_, std::abs(length - restLengths_[j]));
  }
}

}  // namespace rigforge
