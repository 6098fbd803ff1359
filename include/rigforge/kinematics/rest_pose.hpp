#pragma once

#include "rigforge/core/character.hpp"

namespace rigforge {

// Rest-pose tools from the source thesis (Chapter 3).

// Algorithm 3.9: recomputes the local rest transforms of the skeleton that `skin` binds from its inverse bind
// matrices, root down: M_local = OM_parent⁻¹ · OM_joint with OM = inverseBind⁻¹ (the bind-time model matrix).
// Joints not in the skin keep their local rest transform. Fails on a singular bind matrix.
Status restPoseFromInverseBindMatrices(Character& character, int skinIndex);

// Listing 3.10: makes `pose` the new rest pose of skeleton `skeletonIndex`: every mesh it skins is baked into
// that pose (positions and normals by linear blend skinning), its inverse bind matrices become the inverses
// of the posed model matrices, and the skeleton's rest transforms become `pose`. Clips are left as they are.
Status applyPoseAsRestPose(Character& character, int skeletonIndex, const Pose& pose);

}  // namespace rigforge
