#include "rigforge/ik/joint_constraint.hpp"

#include <algorithm>
#include <cmath>
#include <string>

namespace rigforge {

const char* toString(ConstraintKind kind) {
  switch (kind) {
    case ConstraintKind::kBallSocket:
      return "ball-socket";
    case ConstraintKind::kHinge:
      return "hinge";
    case ConstraintKind::kTwist:
      return "twist";
  }
  return "ball-socket";
}

std::optional<ConstraintKind> parseConstraintKind(std::string_view name) {
  for (ConstraintKind kind : {ConstraintKind::kBallSocket, ConstraintKind::kHinge, ConstraintKind::kTwist}) {
    if (name == toString(kind)) return kind;
  }
  return std::nullopt;
}
namespace {

using Eigen::AngleAxisd;
using Eigen::Quaterniond;
using Eigen::Vector3d;

Status constraintError(const std::string& field, const std::string& message) {
  return makeError(ErrorCode::kUsage, message, {}, "constraint." + field);
}

// The angle of a rotation about `axis` (unit) given as a quaternion whose vector part is parallel to it,
// in [-π, π].
double signedAngleAbout(const Quaterniond& rotation, const Vector3d& axis) {
  Quaterniond q = rotation;
  if (q.w() < 0.0) q.coeffs() = -q.coeffs();
  return 2.0 * std::atan2(q.vec().dot(axis), q.w());
}

// A unit vector perpendicular to `v` (unit).
Vector3d anyPerpendicular(const Vector3d& v) {
  const Vector3d other = std::abs(v.x()) < 0.9 ? Vector3d::UnitX() : Vector3d::UnitY();
  return v.cross(other).normalized();
}

Vector3d coneAxis(const JointConstraint& constraint, const Vector3d& boneAxis) {
  const Vector3d axis = constraint.axis.cast<double>();
  return axis.squaredNorm() > 0.0 ? axis.normalized() : boneAxis;
}

double angleBetween(const Vector3d& a, const Vector3d& b) { return std::atan2(a.cross(b).norm(), a.dot(b)); }

}  // namespace

Status validateConstraint(const JointConstraint& constraint) {
  if (!constraint.axis.allFinite()) return constraintError("axis", "expected a finite axis");
  if (!std::isfinite(constraint.coneAngle) || constraint.coneAngle < 0.0f ||
      constraint.coneAngle > std::numbers::pi_v<float> + 1e-6f) {
    return constraintError("coneAngle", "expected a cone angle in [0, π] radians, found " +
                                            std::to_string(constraint.coneAngle));
  }
  const float limit = std::numbers::pi_v<float> + 1e-6f;
  if (!std::isfinite(constraint.minAngle) || constraint.minAngle < -limit) {
    return constraintError("minAngle", "expected a lower limit in [-π, π] radians, found " +
                                           std::to_string(constraint.minAngle));
  }
  if (!std::isfinite(constraint.maxAngle) || constraint.maxAngle > limit) {
    return constraintError("maxAngle", "expected an upper limit in [-π, π] radians, found " +
                                           std::to_string(constraint.maxAngle));
  }
  if (constraint.minAngle > constraint.maxAngle) {
    return constraintError("minAngle", "expected minAngle ≤ maxAngle, found " +
                                           std::to_string(constraint.minAngle) + " > " +
                                           std::to_string(constraint.maxAngle));
  }
  if (constraint.kind == ConstraintKind::kHinge && constraint.axis.squaredNorm() < 1e-12f) {
    return constraintError("axis", "expected a non-zero hinge axis, found zero");
  }
  return {};
}

void swingTwistDecompose(const Quaterniond& rotation, const Vector3d& axis, Quaterniond& swing,
                         Quaterniond& twist) {
  const Vector3d projected = rotation.vec().dot(axis) * axis;
  const Quaterniond candidate(rotation.w(), projected.x(), projected.y(), projected.z());
  const double norm = candidate.norm();
  twist = norm < 1e-9 ? Quaterniond::Identity() : Quaterniond(candidate.coeffs() / norm);
  swing = rotation * twist.conjugate();
  swing.normalize();
}

Quaterniond projectOntoConstraint(const JointConstraint& constraint, const Vector3d& boneAxis,
                                  const Quaterniond& relative) {
  switch (constraint.kind) {
    case ConstraintKind::kBallSocket: {
      const Vector3d axis = coneAxis(constraint, boneAxis);
      const Vector3d direction = (relative * boneAxis).normalized();
      const double cone = constraint.coneAngle;
      if (angleBetween(direction, axis) <= cone) return relative;
      Vector3d turnAxis = axis.cross(direction);
      turnAxis = turnAxis.norm() < 1e-12 ? anyPerpendicular(axis) : turnAxis.normalized();
      const Vector3d limited = AngleAxisd(cone, turnAxis) * axis;
      return (Quaterniond::FromTwoVectors(direction, limited) * relative).normalized();
    }
    case ConstraintKind::kHinge: {
      const Vector3d axis = constraint.axis.cast<double>().normalized();
      Quaterniond swing, twist;
      swingTwistDecompose(relative, axis, swing, twist);
      const double angle =
          std::clamp(signedAngleAbout(twist, axis), double(constraint.minAngle), double(constraint.maxAngle));
      return Quaterniond(AngleAxisd(angle, axis));
    }
    case ConstraintKind::kTwist: {
      Quaterniond swing, twist;
      swingTwistDecompose(relative, boneAxis, swing, twist);
      const double angle = signedAngleAbout(twist, boneAxis);
      const double limited = std::clamp(angle, double(constraint.minAngle), double(constraint.maxAngle));
      if (limited == angle) return relative;
      return (swing * Quaterniond(AngleAxisd(limited, boneAxis))).normalized();
    }
  }
  return relative;
}

double constraintViolation(const JointConstraint& constraint, const Vector3d& boneAxis,
                           const Quaterniond& relative) {
  switch (constraint.kind) {
    case ConstraintKind::kBallSocket: {
      const Vector3d direction = (relative * boneAxis).normalized();
      return std::max(0.0, angleBetween(direction, coneAxis(constraint, boneAxis)) - constraint.coneAngle);
    }
    case ConstraintKind::kHinge:
      return projectOntoConstraint(constraint, boneAxis, relative).angularDistance(relative);
    case ConstraintKind::kTwist: {
      Quaterniond swing, twist;
      swingTwistDecompose(relative, boneAxis, swing, twist);
      const double angle = signedAngleAbout(twist, boneAxis);
      return std::max({0.0, angle - constraint.maxAngle, constraint.minAngle - angle});
    }
  }
  return 0.0;
}

}  // namespace rigforge
