#include "rigforge/rig/rig_placement.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>

namespace rigforge {
namespace {

// The quarter or half turn taking the input axis nearest to `up` onto +Y, and that axis's name.
Mat3 axisTurn(const Vec3& up, std::string& name) {
  int axis = 0;
  up.cwiseAbs().maxCoeff(&axis);
  const bool negative = up[axis] < 0.0f;
  Mat3 turn = Mat3::Identity();
  if (axis == 1) {
    if (negative) turn(1, 1) = turn(2, 2) = -1.0f;  // 180° about X
  } else if (axis == 2) {
    turn << 1, 0, 0, 0, 0, 1, 0, -1, 0;  // −90° about X: +Z → +Y
    if (negative) turn << 1, 0, 0, 0, 0, -1, 0, 1, 0;
  } else {
    turn << 0, -1, 0, 1, 0, 0, 0, 0, 1;  // +90° about Z: +X → +Y
    if (negative) turn << 0, 1, 0, -1, 0, 0, 0, 0, 1;
  }
  name = std::string(negative ? "-" : "+") + "XYZ"[axis];
  return turn;
}

double toDegrees(double radians) { return radians * 180.0 / std::numbers::pi; }

}  // namespace

Vec3 RigPlacement::toOutput(const Vec3& point) const {
  return normalized ? toCanonical.apply(point) : Vec3(metresPerUnit * (axes * point));
}

Mat3 RigPlacement::directionsToOutput() const {
  return normalized ? toCanonical.rotation.toRotationMatrix() : axes;
}

std::string RigPlacement::sentence() const {
  char where[256];
  std::snprintf(where, sizeof where,
                "the body (%s up in the input) stands at (%.3f, %.3f, %.3f) m facing %.1f° from +Z about +Y "
                "(up tilted %.1f°)",
                upAxis.c_str(), standing.x(), standing.y(), standing.z(), turnDegrees, tiltDegrees);
  return normalized ? std::string("normalized: ") + where + ", moved to the origin and turned to face +Z"
                    : std::string("rigged in place: ") + where +
                          "; the skeleton was fitted there (--normalize moves it to the origin facing +Z)";
}

RigPlacement placeRig(const MeshBodyFrame& frame, bool normalize) {
  RigPlacement placement;
  placement.normalized = normalize;
  placement.axes = axisTurn(frame.up, placement.upAxis);
  placement.metresPerUnit = frame.metresPerUnit;
  placement.toCanonical = frame.meshToCanonical();
  Mat3 canonicalToConverted;
  canonicalToConverted.col(0) = placement.axes * frame.left;
  canonicalToConverted.col(1) = placement.axes * frame.up;
  canonicalToConverted.col(2) = placement.axes * frame.facing;
  placement.standing = frame.metresPerUnit * (placement.axes * frame.origin);
  const Vec3 facing = canonicalToConverted.col(2);
  placement.turnDegrees = float(toDegrees(std::atan2(double(facing.x()), double(facing.z()))));
  placement.tiltDegrees =
      float(toDegrees(std::acos(std::clamp(double(canonicalToConverted(1, 1)), -1.0, 1.0))));
  if (!normalize) {
    placement.canonicalToOutput.rotation = Quat(canonicalToConverted).normalized();
    placement.canonicalToOutput.translation = placement.standing;
  }
  return placement;
}

}  // namespace rigforge
