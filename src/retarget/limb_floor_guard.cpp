#include "limb_floor_guard.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

namespace rigforge {

namespace {

constexpr float kStep = std::numbers::pi_v<float> / 72.0f;  // 2.5° between the angles the search tries
constexpr int kSteps = 72;                                  // up to ±180°
constexpr int kBisections = 16;                             // then to 2.5° / 2¹⁶ ≈ 0.002°

}  // namespace

void LimbFloorGuard::bind(const BodyHull& hull, std::span<const int> parents, std::span<const int> joints) {
  hull_ = &hull;
  joints_.assign(joints.begin(), joints.end());
  rootParent_ = joints_.empty() ? kNoParent : parents[static_cast<size_t>(joints_.front())];
  chainIndex_.assign(parents.size(), -1);
  points_.clear();
  reach_.assign(joints_.size(), 0.0f);
  for (size_t i = 0; i < joints_.size(); ++i) {
    chainIndex_[static_cast<size_t>(joints_[i])] = static_cast<int>(i);
    if (i + 1 == joints_.size() || joints_[i] >= hull.jointCount()) continue;
    for (int p = hull.offsets[static_cast<size_t>(joints_[i])];
         p < hull.offsets[static_cast<size_t>(joints_[i]) + 1]; ++p) {
      points_.push_back(p);
      for (const Vec3& local : hull.points[static_cast<size_t>(p)].local)
        reach_[i] = std::max(reach_[i], local.norm());
    }
  }
  chainWorld_.resize(joints_.size());
  sinusoids_.resize(points_.size());
}

float LimbFloorGuard::lowestAt(float angle) const {
  const float cosine = std::cos(angle), sine = std::sin(angle);
  float lowest = std::numeric_limits<float>::max();
  for (const Sinusoid& s : sinusoids_) lowest = std::min(lowest, s.k + s.b * cosine + s.c * sine);
  return lowest;
}

float LimbFloorGuard::apply(Pose& pose, std::span<const Transform> world, const Vec3& up, float floor) {
  const size_t n = joints_.size();
  if (n < 3 || points_.empty()) return 0.0f;
  const Transform parent = rootParent_ == kNoParent ? Transform{} : world[static_cast<size_t>(rootParent_)];
  for (size_t i = 0; i < n; ++i)
    chainWorld_[i] = (i == 0 ? parent : chainWorld_[i - 1]) * pose.local[static_cast<size_t>(joints_[i])];
  // Nothing can be under the floor when every swivelled joint stands higher than its points reach (a point
  // carried by several joints lies between where they put it).
  bool clear = true;
  for (size_t i = 0; i + 1 < n && clear; ++i) {
    const Transform& joint = chainWorld_[i];
    clear = joint.translation.dot(up) - joint.scale.cwiseAbs().maxCoeff() * reach_[i] >= floor;
  }
  if (clear) return 0.0f;
  const Vec3 root = chainWorld_.front().translation;
  const Vec3 line = chainWorld_.back().translation - root;
  if (line.norm() < 1e-6f) return 0.0f;
  const Vec3 axis = line.normalized();
  const Vec3 across = axis.cross(up);
  const float axisUp = axis.dot(up), rootUp = root.dot(up);
  for (size_t i = 0; i < points_.size(); ++i) {
    const BodyHull::Point& point = hull_->points[static_cast<size_t>(points_[i])];
    Sinusoid s;
    for (size_t k = 0; k < 4; ++k) {
      const float weight = point.weights[k];
      if (weight <= 0.0f) continue;
      const int index = chainIndex_[static_cast<size_t>(point.joints[k])];
      if (index >= 0 && static_cast<size_t>(index) + 1 < n) {
        // Carried by a swivelled joint: p + R_θ·v about the line, so its height is p·up + v·R_θᵀ·up.
        const Vec3 v = chainWorld_[static_cast<size_t>(index)].apply(point.local[k]) - root;
        const float along = axisUp * axis.dot(v);
        s.k += weight * (rootUp + along);
        s.b += weight * (v.dot(up) - along);
        s.c -= weight * v.dot(across);
      } else {
        const Transform& carrier = index >= 0 ? chainWorld_[static_cast<size_t>(index)]
                                              : world[static_cast<size_t>(point.joints[k])];
        s.k += weight * carrier.apply(point.local[k]).dot(up);
      }
    }
    sinusoids_[i] = s;
  }
  const float start = lowestAt(0.0f);
  if (start >= floor) return 0.0f;
  float angle = 0.0f;
  float best = start;
  for (int step = 1; step <= kSteps && best < floor; ++step) {
    for (const float sign : {1.0f, -1.0f}) {
      const float trial = sign * static_cast<float>(step) * kStep;
      const float lowest = lowestAt(trial);
      if (lowest < floor) {
        if (lowest > best) best = lowest, angle = trial;
        continue;
      }
      // Bisect between the last angle under the floor on this side and the first one above it.
      float under = sign * static_cast<float>(step - 1) * kStep, above = trial;
      for (int b = 0; b < kBisections; ++b) {
        const float middle = 0.5f * (under + above);
        (lowestAt(middle) >= floor ? above : under) = middle;
      }
      if (best < floor || std::abs(above) < std::abs(angle)) angle = above;
      best = floor;
    }
  }
  if (angle == 0.0f) return 0.0f;
  const Quat turn(Eigen::AngleAxisf(angle, axis));
  Quat& rootLocal = pose.local[static_cast<size_t>(joints_.front())].rotation;
  rootLocal = (parent.rotation.conjugate() * turn * parent.rotation * rootLocal).normalized();
  const Quat& aboveEffector = chainWorld_[n - 2].rotation;
  Quat& effectorLocal = pose.local[static_cast<size_t>(joints_.back())].rotation;
  effectorLocal = (aboveEffector.conjugate() * turn.conjugate() * aboveEffector * effectorLocal).normalized();
  return angle;
}

}  // namespace rigforge
