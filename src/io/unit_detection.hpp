#pragma once

#include <span>
#include <string>

#include "rigforge/core/math.hpp"
#include "rigforge/io/options.hpp"

namespace rigforge {

// What an importer concluded about a file's length unit and up axis, and why (for SourceInfo and `info`).
struct UnitDetection {
  float metresPerUnit = 1.0f;  // metres per file unit
  std::string unit = "m";      // "m", "cm", "mm", "inch", "cmu" (0.0564 m, CMU mocap), "dm", "ft"
  UpAxis up = UpAxis::kY;      // the file's up axis
  bool unitForced = false;     // true when ImportOptions::metresPerUnit set it
  bool upForced = false;       // true when ImportOptions::up set it
  std::string reason;          // one sentence: the measured height and the rule that picked the unit
};

// Detects the up axis (the larger of the Y and Z extents of `points`, file units) and the unit that makes the
// figure's height a plausible human height (1.4–2.1 m, closest to 1.7 m), honouring the overrides in
// `options`. `points` are joint rest positions in model space or mesh vertices; `pointsAreJoints` allows for
// joints stopping short of the top of the head.
UnitDetection detectUnitsAndUp(std::span<const Vec3> points, bool pointsAreJoints,
                               const ImportOptions& options);

}  // namespace rigforge
