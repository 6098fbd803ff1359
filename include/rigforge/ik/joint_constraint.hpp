#pragma once

#include <Eigen/Geometry>
#include <numbers>
#include <optional>
#include <string_view>

#include "rigforge/core/math.hpp"
#include "rigforge/core/result.hpp"

namespace rigforge {

// The kinds of joint limit the solvers enforce.
enum class ConstraintKind {
  kBallSocket,  // the bone may swing inside a cone around `axis` (default: its rest direction)
  kHinge,       // the joint turns only about `axis`, between `minAngle` and `maxAngle`
  kTwist,       // the twist about the bone's own direction stays between `minAngle` and `maxAngle`
};

// The names armature files and the bindings use: "ball-socket", "hinge", "twist".
const char* toString(ConstraintKind kind);
// Parses a name given by `toString`; nullopt when unknown.
std::optional<ConstraintKind> parseConstraintKind(std::string_view name);

// One limit on one joint's rotation. Every limit is expressed relative to the joint's rest rotation: the
// "relative rotation" is rest⁻¹·local, a rotation in the joint's rest frame, so a joint at rest satisfies any
// sensible limit. The bone direction of a joint is the direction to its chain child in its own space
// (the child's local translation), +Y for an effector or a zero-length bone. A joint may carry several
// limits (a cone and a twist range); they are applied in the order given.
struct JointConstraint {
  int joint = -1;  // skeleton joint index
  ConstraintKind kind = ConstraintKind::kBallSocket;
  Vec3 axis = Vec3::Zero();  // in the joint's rest frame; zero = the bone direction
                             // (cone axis for ball-socket; required for a hinge; unused for twist)
  float coneAngle = std::numbers::pi_v<float> / 2;  // ball-socket half-angle of the cone, radians, [0, π]
  float minAngle = -std::numbers::pi_v<float>;      // hinge/twist lower limit, radians, ≥ -π
  float maxAngle = std::numbers::pi_v<float>;       // hinge/twist upper limit, radians, ≤ π, ≥ minAngle
};

// Rejects non-finite values, a zero hinge axis, angles out of range and min > max, naming the field.
Status validateConstraint(const JointConstraint& constraint);

// Splits `rotation` into swing·twist, where `twist` turns about `axis` (unit) and `swing` turns about an axis
// perpendicular to it. Stable near 180° swings (the twist is then taken as identity).
void swingTwistDecompose(const Eigen::Quaterniond& rotation, const Eigen::Vector3d& axis,
                         Eigen::Quaterniond& swing, Eigen::Quaterniond& twist);

// The relative rotation closest to `relative` that satisfies `constraint`, for a joint whose bone direction
// is `boneAxis` (unit, in the rest frame). Rotations that already satisfy it come back unchanged.
Eigen::Quaterniond projectOntoConstraint(const JointConstraint& constraint, const Eigen::Vector3d& boneAxis,
                                         const Eigen::Quaterniond& relative);

// How far `relative` is outside `constraint`, radians (0 when inside).
double constraintViolation(const JointConstraint& constraint, const Eigen::Vector3d& boneAxis,
                           const Eigen::Quaterniond& relative);

}  // namespace rigforge
