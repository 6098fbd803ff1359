#pragma once

#include <span>
#include <vector>

#include "rigforge/core/character.hpp"
#include "rigforge/eval/rig_metrics_joints.hpp"

namespace rigforge {

// Model-space matrices of a skeleton at bind time: for a joint some skin of `character` binds, the inverse
// of its inverse bind matrix; for any other joint, its rest-pose model matrix. This is where a skinned
// mesh's bind-space vertices say the joints are.
std::vector<Mat4> bindModelMatrices(const Character& character, int skeleton);

// Gives the `target` skeleton the motion of `reference` joint by joint: every paired target joint turns in
// model space by the same rotation, relative to bind time, as its reference joint (conjugated by
// `referenceToTarget`, the rotation between the two model spaces); unpaired joints keep their rest rotation
// relative to their parent; every translation and scale stays at rest (the motion plays in place). Used to
// play one motion on two rigs of the same mesh so their skins can be compared.
struct RotationTransfer {
  const Skeleton* reference = nullptr;
  std::vector<Quat> referenceBind;  // per reference joint: model rotation at bind time
  const Skeleton* target = nullptr;
  std::vector<Quat> targetRest;     // per target joint: model rotation at the rest pose
  std::vector<JointPairing> pairs;  // evaluated = target joint, reference = reference joint
  Quat referenceToTarget = Quat::Identity();

  // The target pose for reference pose `referencePose`.
  Pose apply(const Pose& referencePose) const;
};

// Builds a transfer from bind-time reference matrices and the target's rest pose.
RotationTransfer makeRotationTransfer(const Skeleton& reference, std::span<const Mat4> referenceBindModel,
                                      const Skeleton& target, std::vector<JointPairing> pairs,
                                      const Quat& referenceToTarget = Quat::Identity());

// The same pose with every local translation and scale put back to the rest pose (rotations only).
Pose rotationsOnly(const Skeleton& skeleton, const Pose& pose);

// Every vertex of `character` at `pose` of skeleton `skeleton`, in the order gatherCharacterMesh lists them:
// skinned instances skinned (linear blend), rigid ones moved with their node, unplaced meshes as they are.
// Fails when a skin's influences do not fit it.
Result<std::vector<Vec3>> posedCharacterPositions(const Character& character, int skeleton, const Pose& pose);

}  // namespace rigforge
