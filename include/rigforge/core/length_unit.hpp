#pragma once

#include <optional>
#include <span>
#include <string_view>

namespace rigforge {

// A named length unit RigForge detects in files and meshes or accepts from users (`--unit cm`): one table
// for the importers, the mesh body frame and the command line.
struct LengthUnit {
  std::string_view name;  // "m", "cm", "mm", "inch", "cmu", "dm", "ft"
  float metres;           // metres per unit
  bool motionCapture;     // only motion capture uses it (CMU's scaled inches), never a mesh
};

// Every named unit, in the order detection tries them (ties go to the earlier one).
std::span<const LengthUnit> lengthUnits();

// The unit called `name` ("in" also names the inch), or nullptr.
const LengthUnit* findLengthUnit(std::string_view name);

// Metres per unit for what a user writes: a unit's name ("cm", "inch", "cmu") or a positive number of metres
// ("0.0254"); nullopt for anything else.
std::optional<float> parseMetresPerUnit(std::string_view text);

// The unit whose size is `metresPerUnit` to a relative 1e-4, or nullptr.
const LengthUnit* lengthUnitOfSize(float metresPerUnit);

// Heights a standing human may have, in metres.
inline constexpr float kMinHumanHeight = 1.4f;
inline constexpr float kMaxHumanHeight = 2.1f;
inline constexpr float kTypicalHumanHeight = 1.7f;

// The unit that makes `heightInUnits` a plausible human height (kMinHumanHeight to kMaxHumanHeight) closest
// to kTypicalHumanHeight, among lengthUnits() (the motion-capture ones only when `withMotionCaptureUnits`);
// nullptr when no unit gives a plausible height.
const LengthUnit* humanHeightUnit(float heightInUnits, bool withMotionCaptureUnits);

}  // namespace rigforge
