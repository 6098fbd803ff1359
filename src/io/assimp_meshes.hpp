#pragma once

#include "assimp_context.hpp"
#include "rigforge/core/result.hpp"

namespace rigforge::assimp_detail {

// Turns the aiMeshes each node references into Meshes, MeshInstances and Skins (needs the skeleton built).
// The aiMeshes of one node become the primitives of one Mesh hung from that node's joint; when a node mixes
// rigid and skinned aiMeshes, or skinned ones whose bones disagree on a bind matrix, it gets one Mesh per
// compatible group. Every skinned mesh instance gets its own Skin. Point and line meshes are dropped with a
// warning. Rigid meshes referenced by several nodes are shared.
Status buildMeshes(ImportContext& context);

}  // namespace rigforge::assimp_detail
