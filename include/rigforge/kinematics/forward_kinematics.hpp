#pragma once

#include <span>
#include <vector>

#include "rigforge/core/math.hpp"
#include "rigforge/core/result.hpp"
#include "rigforge/core/skeleton.hpp"

namespace rigforge {

// Computes model-space matrices from local transforms for a skeleton in parent-before-child order: the job
// form of forward kinematics. It owns no memory: inputs and outputs are caller-owned spans of equal length,
// so a caller can run it every frame without allocating. Call `validate()` once when the inputs change
// shape, then `run()` as often as needed.
struct ForwardKinematicsJob {
  std::span<const int> parents;      // per joint, kNoParent or a smaller index
  std::span<const Transform> local;  // per joint, in the parent's space
  std::span<Mat4> model;             // output per joint: joint space → model space
  const Mat4* root = nullptr;        // optional transform placed above every root, nullptr for identity

  Status validate() const;
  // Fills `model`. Assumes `validate()` passed.
  void run() const;
};

// Model-space matrices of every joint of `skeleton` posed by `pose` (a convenience that allocates).
std::vector<Mat4> computeModelMatrices(const Skeleton& skeleton, const Pose& pose);

// Model-space positions of every joint (the translation column of each model matrix).
std::vector<Vec3> computeJointPositions(const Skeleton& skeleton, const Pose& pose);

// The same forward kinematics in TRS form, for frame loops that keep working on rotations (retargeting,
// hulls, metrics): each joint's model-space transform (translation in metres, rotation, accumulated scale)
// from local transforms, parents first. `world` has one entry per joint and is caller-owned, so a loop runs
// it without allocating. Exact for uniform scales (every humanoid RigForge reads); non-uniform parent scales
// follow Transform's composition rule, where the matrix job above is exact.
void computeWorldTransforms(std::span<const int> parents, std::span<const Transform> local,
                            std::span<Transform> world);

// The model-space rotation of `joint`'s parent frame (identity for a root) when the world transforms of all
// joints above it are already in `world`.
inline Quat parentWorldRotation(std::span<const int> parents, std::span<const Transform> world, int joint) {
  const int parent = parents[static_cast<size_t>(joint)];
  return parent == kNoParent ? Quat::Identity() : world[static_cast<size_t>(parent)].rotation;
}

}  // namespace rigforge
