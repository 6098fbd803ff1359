#pragma once

#include <Eigen/Geometry>
#include <cmath>

#include "rotation_vector.hpp"

namespace rigforge::heuristic {

// A cap on the angle of one corrective rotation (CCD's damping), with the trigonometry precomputed once at
// bind time so that the solve loop needs no trigonometric call.
struct TurnLimit {
  double cosMax = -1.0;  // cosine of the largest angle; -1 means no cap (π)
  double cosHalf = 0.0;  // cos(maxAngle / 2)
  double sinHalf = 1.0;  // sin(maxAngle / 2)

  static TurnLimit of(double maxAngle) {
    if (!(maxAngle < 3.14159265358979)) return {};
    return {std::cos(maxAngle), std::cos(maxAngle / 2), std::sin(maxAngle / 2)};
  }
};

// Lengths below this are treated as zero (coincident joints, a target on a joint), metres.
inline constexpr double kTinyLength = 1e-10;

// A unit vector perpendicular to the unit vector `v`, chosen deterministically.
inline Eigen::Vector3d anyPerpendicular(const Eigen::Vector3d& v) {
  const Eigen::Vector3d other = std::abs(v.x()) < 0.9 ? Eigen::Vector3d::UnitX() : Eigen::Vector3d::UnitY();
  return v.cross(other).normalized();
}

// The shortest rotation that turns direction `from` onto direction `to` (neither needs unit length), its
// angle capped by `limit`. Identity when either vector is (nearly) zero; a half turn about a deterministic
// perpendicular axis when they point in opposite directions. Uncapped, it is (|a||b| + a·b, a × b)
// normalized, so both lengths cost one square root.
inline Eigen::Quaterniond limitedTurn(const Eigen::Vector3d& from, const Eigen::Vector3d& to,
                                      const TurnLimit& limit = {}) {
  const double fromSquared = from.squaredNorm();
  const double toSquared = to.squaredNorm();
  constexpr double kTinySquared = kTinyLength * kTinyLength;
  if (fromSquared < kTinySquared || toSquared < kTinySquared) return Eigen::Quaterniond::Identity();
  const double lengths = std::sqrt(fromSquared * toSquared);
  const double dot = from.dot(to);
  const double c = dot / lengths;
  const Eigen::Vector3d axis = from.cross(to);
  if (c >= limit.cosMax) {
    if (c < -1.0 + 1e-12) {
      const Eigen::Vector3d half = anyPerpendicular(from / std::sqrt(fromSquared));
      return Eigen::Quaterniond(0.0, half.x(), half.y(), half.z());
    }
    return ik_detail::unitQuaternion(Eigen::Quaterniond(lengths + dot, axis.x(), axis.y(), axis.z()));
  }
  const double s = axis.norm();
  const Eigen::Vector3d unit =
      s > 1e-12 * lengths ? Eigen::Vector3d(axis / s) : anyPerpendicular(from / std::sqrt(fromSquared));
  const Eigen::Vector3d v = limit.sinHalf * unit;
  return Eigen::Quaterniond(limit.cosHalf, v.x(), v.y(), v.z());
}

}  // namespace rigforge::heuristic
