#pragma once

#include <span>

#include "rigforge/core/math.hpp"

namespace rigforge {

// Step 7: zero-phase Gaussian smoothing of one joint's IK corrections over time. `corrections` holds one
// local rotation per frame (solved · imitated⁻¹); each is replaced by the normalized, hemisphere-aligned,
// Gaussian-weighted mean of its neighbours within ±3 sigma frames, computed from the unfiltered values
// (`scratch` has one entry per frame and is overwritten). A non-positive sigma leaves the values unchanged.
void smoothRotations(std::span<Quat> corrections, std::span<Quat> scratch, float sigma);

}  // namespace rigforge
