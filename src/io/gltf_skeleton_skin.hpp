#pragma once

#include <vector>

#include "rigforge/core/character.hpp"

namespace rigforge::gltf {

// The skins a bare skeleton is written with, so that viewers import it as an armature: every skeleton that
// no skin and no mesh instance references gets one skin per root, over that root's whole subtree (in
// skeleton order, a common root as glTF requires), with inverse bind matrices from the rest pose. No mesh
// uses them. Empty when every skeleton has a skin or a mesh.
std::vector<Skin> bareSkeletonSkins(const Character& character);

// True when `character` (as read, with its skins and instances) is a bare skeleton whose skins are exactly
// the ones bareSkeletonSkins would write for it: the reader then drops them, so a written file reads back
// as the Character it came from.
bool hasOnlyBareSkeletonSkins(const Character& character);

}  // namespace rigforge::gltf
