#pragma once

#include "rigforge/core/math.hpp"

namespace rigforge {

// The colour ramp of scalar fields such as skin weights: 0 blue, 0.25 cyan, 0.5 green, 0.75 yellow, 1 red
// (display RGBA, alpha 1). Values outside [0, 1] are clamped; NaN shows as 0.
Vec4 heatColor(float value);

}  // namespace rigforge
