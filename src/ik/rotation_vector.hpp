#pragma once

#include <Eigen/Geometry>
#include <cmath>

// Conversions between unit quaternions and rotation vectors (axis × angle, radians), shared by the Jacobian
// solvers: their steps are rotation vectors, the pose holds quaternions; and the normalization every solver
// uses.
namespace rigforge::ik_detail {

// `q` scaled to unit length with one square root and one division (Eigen's normalized() divides each
// coefficient), on the solvers' hot paths.
inline Eigen::Quaterniond unitQuaternion(const Eigen::Quaterniond& q) {
  return Eigen::Quaterniond(q.coeffs() * (1.0 / std::sqrt(q.coeffs().squaredNorm())));
}

// The rotation vector of the unit quaternion `q`, the shortest way (angle in [0, π]).
inline Eigen::Vector3d toRotationVector(Eigen::Quaterniond q) {
  if (q.w() < 0.0) q.coeffs() = -q.coeffs();
  const double s = q.vec().norm();
  if (s < 1e-15) return 2.0 * q.vec();
  return q.vec() * (2.0 * std::atan2(s, q.w()) / s);
}

// The rotation by the rotation vector `v`.
inline Eigen::Quaterniond fromRotationVector(const Eigen::Vector3d& v) {
  const double angle = v.norm();
  if (angle < 1e-15) return Eigen::Quaterniond::Identity();
  return Eigen::Quaterniond(Eigen::AngleAxisd(angle, v / angle));
}

}  // namespace rigforge::ik_detail
