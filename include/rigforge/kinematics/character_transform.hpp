#pragma once

#include <string>

#include "rigforge/core/character.hpp"

namespace rigforge {

// An affine change of a whole character: x' = translation + rotation · (scale ⊙ x), in model space.
struct CharacterTransform {
  Quat rotation = Quat::Identity();
  Vec3 scale = Vec3::Ones();        // uniform or per axis
  Vec3 translation = Vec3::Zero();  // metres, applied after rotation and scale
};

// Algorithm 3.11: applies `change` to the character so that meshes, skeletons, inverse bind matrices and
// every clip stay consistent: root rest transforms and root tracks are rotated and translated, every
// translation (rest and track) is scaled; mesh vertices and bind matrices follow. Per-axis scale is applied
// in the model frame through the joints' rest orientations. Records a sentence in
// character.source.conversions.
Status applyCharacterTransform(Character& character, const CharacterTransform& change);

enum class UpAxis { kY, kZ, kNegZ, kX };

const char* toString(UpAxis axis);

// Unit and axis conversion built on applyCharacterTransform: scales lengths by `metresPerUnit` and rotates so
// that `fromUp` becomes +Y (Z-up files: −90° about X, so +Z up becomes +Y up and −Y forward becomes +Z).
Status convertUnitsAndAxes(Character& character, float metresPerUnit, UpAxis fromUp);

}  // namespace rigforge
