#pragma once

#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "rigforge/core/character.hpp"

namespace rigforge {

// A skin bound at the rest pose: its joints and, for each, the inverse of the joint's rest model matrix, so
// that skinning at the rest pose leaves the model-space mesh where it is. Fails on an invalid skeleton, a
// joint out of range or a rest matrix that cannot be inverted.
Result<Skin> makeRestPoseSkin(const Skeleton& skeleton, int skeletonIndex, std::span<const int> joints,
                              std::string name);

// Rewrites influences whose joints are skeleton joint indices into indices into `skin.joints`. Fails when a
// used joint is not in the skin.
Status remapInfluencesToSkin(VertexInfluences& influences, const Skin& skin);

// Weights of the original (un-welded) mesh from those of the welded mesh: original vertex i takes the
// influences of welded vertex originalToWelded[i]. Fails on an index outside the welded mesh.
Result<VertexInfluences> transferInfluences(const VertexInfluences& welded,
                                            std::span<const std::uint32_t> originalToWelded);

// Attaches a skin to mesh instance `instance`: appends `skin` to character.skins (or reuses the slot the
// instance already had), sets every primitive's influences from `perPrimitive` (indices into skin.joints,
// one entry per primitive of the instance's mesh, vertex counts matching) and marks the instance skinned.
// The primitives' positions must already be in model space at the skeleton's rest pose. Fails, changing
// nothing, on mismatched sizes or joints.
Status attachSkin(Character& character, int instance, Skin skin, std::vector<VertexInfluences> perPrimitive);

}  // namespace rigforge
