#pragma once

#include <string>

#include "rigforge/core/character.hpp"
#include "rigforge/core/up_axis.hpp"

namespace rigforge {

// An affine change of a whole character: x' = translation + rotation · (scale ⊙ x), in model space.
struct CharacterTransform {
  Quat rotation = Quat::Identity();
  Vec3 scale = Vec3::Ones();        // uniform or per axis
  Vec3 translation = Vec3::Zero();  // metres, applied after rotation and scale
};

// Algorithm 3.11: applies `change` (x' = A·x, A = T·R·S, scale factors > 0) to the character so that meshes,
// skeletons, inverse bind matrices and every clip stay consistent: root rest transforms and root tracks are
// rotated and translated, every translation (rest and track) is scaled; joint rotations and scales are kept.
// Skinned vertices (bind space) become A·v with normals by A's inverse transpose, and inverse bind matrices
// D·IBM·A⁻¹ (D = S for uniform scale); rigid meshes hanging from a joint are scaled in that joint's space;
// rigid meshes at the origin become A·v; a mesh placed by instances that need different maps is duplicated.
// What holds afterwards:
// * Uniform scale: world-space joint positions and skinned and rigid vertices equal A applied to the old ones
//   in the rest pose and at every time of every clip (to float rounding); tracks keep their keys.
// * Per-axis scale is applied in the model frame through the joints' orientations: a non-root translation t
//   becomes L⁻¹·S·L·t with L the parent's model linear part. Rest pose: joints and all vertices exact. Clips:
//   a joint whose ancestors have rotation or scale tracks gets its translation track resampled (linear) at
//   the union of its own and those ancestors' key times, so joint positions are exact at every key time (and
//   linearly interpolated between keys); otherwise the track keeps its keys and is exact at all times. Bone
//   orientations are kept, so vertices in a posed frame are exact only where the joint's rotation from rest
//   commutes with S; elsewhere each body part keeps the scaling of its rest frame (approximate).
// Fails, leaving the character unchanged, on invalid input (see Character::validate) or a non-positive or
// non-finite change. Records a sentence in character.source.conversions.
Status applyCharacterTransform(Character& character, const CharacterTransform& change);

// Unit and axis conversion built on applyCharacterTransform: scales lengths by `metresPerUnit` and rotates so
// that `fromUp` becomes +Y (Z-up files: −90° about X, so +Z up becomes +Y up and −Y forward becomes +Z; −Z
// up: +90° about X, +Y forward becomes +Z; +X up: +90° about Z). Does nothing for 1 and kY. Records one
// sentence in character.source.conversions; source.metresPerUnit and detectedUp are left to the caller.
Status convertUnitsAndAxes(Character& character, float metresPerUnit, UpAxis fromUp);

}  // namespace rigforge
