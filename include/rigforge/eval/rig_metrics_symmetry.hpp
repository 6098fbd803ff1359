#pragma once

#include <span>
#include <string>
#include <vector>

#include "rigforge/core/math.hpp"
#include "rigforge/core/skeleton.hpp"

namespace rigforge {

// A mirror plane: points p with normal · p = offset (normal unit length, model space).
struct MirrorPlane {
  Vec3 normal = Vec3::UnitX();
  float offset = 0.0f;  // metres
};

// The mirror error of one left/right pair.
struct SymmetryPairError {
  std::string left;
  std::string right;
  double error = 0.0;  // |left − mirror(right)|, metres
};

// Symmetry error of a skeleton: for every left/right pair of canonical joints (upperArm.L/upperArm.R, …,
// found by name through the best name profile), the distance between the left joint and the mirror image of
// its right partner.
struct SymmetryError {
  int pairs = 0;
  double mean = 0.0;  // metres
  double max = 0.0;   // metres
  double meanPercent = 0.0;
  double maxPercent = 0.0;  // of the height
  std::vector<SymmetryPairError> perPair;
};

// Measures symmetry of joint positions (model space, metres, one per joint) across `plane`; `height`
// (metres) scales the percentages. RigForge's frame after rigCharacter puts the body's plane at x = 0.
SymmetryError symmetryError(const Skeleton& skeleton, std::span<const Vec3> positions, float height,
                            const MirrorPlane& plane = {});

// The plane x = c that best fits the pairs' midpoints (c their mean x), for skeletons not centred on x = 0.
MirrorPlane fitMirrorPlaneX(const Skeleton& skeleton, std::span<const Vec3> positions);

}  // namespace rigforge
