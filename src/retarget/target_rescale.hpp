#pragma once

#include "rigforge/core/math.hpp"

namespace rigforge {

// Step 4 (thesis Algorithm 3.21) for one chain and frame: the target chain's effector target is the target
// chain root plus the source limb vector (effector − root, already rotated into target model space) scaled by
// lerp(1, targetLength / sourceLength, limbScale). Lengths are rest chain lengths in metres; a non-positive
// source length keeps the vector unscaled.
Vec3 rescaleEffectorTarget(const Vec3& targetChainRoot, const Vec3& sourceLimbVector, float sourceLength,
                           float targetLength, float limbScale);

}  // namespace rigforge
