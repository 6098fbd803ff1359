#pragma once

#include "rigforge/core/character.hpp"

namespace rigforge {

// Rest-pose tools from the source thesis (Chapter 3).

// Algorithm 3.9: recomputes the local rest transforms of the skeleton that `skin` binds from its inverse bind
// matrices, root down: M_local = OM_parent⁻¹ · OM_joint with OM = inverseBind⁻¹ (the bind-time model matrix).
// Joints not in the skin keep their local rest transform. Fails, changing nothing, on a singular bind matrix.
// A bind matrix with shear keeps the closest TRS and adds a sentence to character.source.warnings.
Status restPoseFromInverseBindMatrices(Character& character, int skinIndex);

// Listing 3.10: makes `pose` the new rest pose of skeleton `skeletonIndex`: every mesh it skins is baked into
// that pose (positions, normals and tangents by linear blend skinning), the inverse bind matrices of every
// skin on that skeleton become the inverses of the full posed model matrices (scale included, where the
// thesis keeps only position and rotation), and the skeleton's rest transforms become `pose`. Skinning at the
// new rest pose then reproduces the posed mesh exactly. Rigid meshes hanging from joints follow their joints;
// clips are left as they are (they keep their absolute local values). Fails, changing nothing, on a pose of
// the wrong size, a non-finite pose or a posed joint matrix that cannot be inverted.
Status applyPoseAsRestPose(Character& character, int skeletonIndex, const Pose& pose);

}  // namespace rigforge
