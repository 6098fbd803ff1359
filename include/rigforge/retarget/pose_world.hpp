#pragma once

#include <span>

#include "rigforge/core/math.hpp"
#include "rigforge/core/skeleton.hpp"

namespace rigforge {

// Forward kinematics in TRS form for the retarget loop: each joint's model-space transform (translation in
// metres, rotation, accumulated scale) from a pose's local transforms, parents first. `world` has one entry
// per joint and is caller-owned, so a frame loop runs it without allocating. Exact for uniform scales (the
// case of every humanoid RigForge reads); non-uniform parent scales follow Transform's composition rule.
void computeWorldTransforms(std::span<const int> parents, std::span<const Transform> local,
                            std::span<Transform> world);

// The model-space rotation of `joint`'s parent frame (identity for a root) when the world transforms of all
// joints above it are already in `world`.
inline Quat parentWorldRotation(std::span<const int> parents, std::span<const Transform> world, int joint) {
  const int parent = parents[static_cast<size_t>(joint)];
  return parent == kNoParent ? Quat::Identity() : world[static_cast<size_t>(parent)].rotation;
}

}  // namespace rigforge
