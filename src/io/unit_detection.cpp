#include "unit_detection.hpp"

#include <cmath>
#include <cstdio>
#include <limits>

#include "rigforge/core/length_unit.hpp"

namespace rigforge {

namespace {

// Joints stop short of the top of the head and of the soles: the figure is about this much taller than the
// extent of its joints.
constexpr float kJointExtentToHeight = 1.08f;

std::string formatFloat(float value) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.4g", static_cast<double>(value));
  return buffer;
}

// Extent of `points` along each axis (0 when empty or non-finite).
Vec3 extentOf(std::span<const Vec3> points) {
  Vec3 low = Vec3::Constant(std::numeric_limits<float>::infinity());
  Vec3 high = -low;
  for (const Vec3& p : points) {
    if (!p.allFinite()) continue;
    low = low.cwiseMin(p);
    high = high.cwiseMax(p);
  }
  const Vec3 extent = high - low;
  return extent.allFinite() ? extent : Vec3::Zero();
}

float extentAlong(const Vec3& extent, UpAxis axis) {
  switch (axis) {
    case UpAxis::kY:
      return extent.y();
    case UpAxis::kZ:
    case UpAxis::kNegZ:
      return extent.z();
    case UpAxis::kX:
      return extent.x();
  }
  return extent.y();
}

// The unit giving a plausible human height closest to 1.7 m; when none is plausible, the one closest to
// 1.7 m by ratio.
const LengthUnit& pickUnit(float heightUnits, bool* plausible) {
  const LengthUnit* best = humanHeightUnit(heightUnits, true);
  *plausible = best != nullptr;
  if (best != nullptr) return *best;
  float bestDistance = std::numeric_limits<float>::infinity();
  for (const LengthUnit& unit : lengthUnits()) {
    const float distance = std::abs(std::log(heightUnits * unit.metres / kTypicalHumanHeight));
    if (distance < bestDistance) {
      bestDistance = distance;
      best = &unit;
    }
  }
  return *best;
}

std::string unitNameFor(float metresPerUnit) {
  const LengthUnit* unit = lengthUnitOfSize(metresPerUnit);
  return unit != nullptr ? std::string(unit->name) : "custom";
}

}  // namespace

UnitDetection detectUnitsAndUp(std::span<const Vec3> points, bool pointsAreJoints,
                               const ImportOptions& options) {
  UnitDetection detection;
  const Vec3 extent = extentOf(points);

  std::string upReason;
  if (options.up) {
    detection.up = *options.up;
    detection.upForced = true;
    upReason = std::string("up axis ") + toString(detection.up) + " set by the import options";
  } else {
    detection.up = extent.z() > extent.y() ? UpAxis::kZ : UpAxis::kY;
    upReason = std::string("up axis ") + toString(detection.up) + " because the Y extent " +
               formatFloat(extent.y()) + " is " + (detection.up == UpAxis::kZ ? "smaller" : "not smaller") +
               " than the Z extent " + formatFloat(extent.z());
  }

  const float measured = extentAlong(extent, detection.up);
  const float heightUnits = pointsAreJoints ? measured * kJointExtentToHeight : measured;
  std::string unitReason;
  if (options.metresPerUnit) {
    detection.metresPerUnit = *options.metresPerUnit;
    detection.unit = unitNameFor(detection.metresPerUnit);
    detection.unitForced = true;
    unitReason = "unit " + detection.unit + " (" + formatFloat(detection.metresPerUnit) +
                 " m) set by the import options";
  } else if (!(heightUnits > 0.0f) || !std::isfinite(heightUnits)) {
    unitReason = "unit m kept because the figure has no height to measure";
  } else {
    bool plausible = false;
    const LengthUnit& unit = pickUnit(heightUnits, &plausible);
    detection.metresPerUnit = unit.metres;
    detection.unit = unit.name;
    unitReason = "unit " + detection.unit + " because a height of " + formatFloat(heightUnits) + " units (" +
                 (pointsAreJoints ? "joint extent " + formatFloat(measured) + " plus head and feet, " : "") +
                 formatFloat(heightUnits * unit.metres) + " m) is " +
                 (plausible ? "the plausible human height (1.4-2.1 m) closest to 1.7 m"
                            : "no plausible human height in any unit, so the closest to 1.7 m was taken");
  }
  detection.reason = unitReason + "; " + upReason + ".";
  return detection;
}

}  // namespace rigforge
