#pragma once

#include "assimp_context.hpp"

namespace rigforge::assimp_detail {

// Makes every skinned instance obey one rule, whatever convention the source format used for aiBone offsets
// (DirectX .x files leave the mesh frame out of them, FBX puts it in): skinning the rest pose with
// model(joint)·IBM gives the vertices as placed by the instance's node, so the rest pose is the bind pose and
// the vertex data is in the mesh node's space. Two repairs, each exact for every pose of every clip:
// - when the rest-pose skin matrices of all joints agree on one transform D (the rest pose is the bind pose
//   up to a change of mesh space), the vertices, normals and tangents are re-expressed as R·v with
//   R = node⁻¹·D and each IBM becomes IBM·R⁻¹;
// - otherwise (a bind pose that differs from the node transforms joint by joint) the skinned joints' rest
//   transforms are set to the bind pose node·IBM⁻¹, and every clip gets constant tracks holding the old
//   rest value for each component it did not animate, so playback is unchanged.
// Needs skeleton, meshes, skins and clips built; records what it did in character.source.
void alignRestPoseWithBindPose(ImportContext& context);

}  // namespace rigforge::assimp_detail
