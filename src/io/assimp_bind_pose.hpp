#pragma once

#include "assimp_context.hpp"

namespace rigforge::assimp_detail {

// Makes every skinned instance obey glTF's usual rule, whatever convention the source format used for aiBone
// offsets (DirectX .x files leave the mesh frame out of them, FBX puts it in): at the rest pose every skin
// matrix model(joint)·IBM is the identity, so the rest pose is the bind pose and the skinned vertex data are
// the bind-pose vertices in model space (the instance's node transform does not apply to a skinned mesh, as
// in glTF). Two repairs, each exact for every pose of every clip:
// - a skin whose joints' rest transforms differ from its bind pose joint by joint gets those rest transforms
//   set to the bind pose node·IBM⁻¹, and every clip gets constant tracks holding the old rest value for each
//   component it did not animate, so playback is unchanged;
// - when all skin matrices then agree on one transform D ≠ I (a change of mesh space), the vertices,
//   normals and tangents become D·v and each IBM becomes IBM·D⁻¹.
// Needs skeleton, meshes, skins and clips built; records what it did in character.source.
void alignRestPoseWithBindPose(ImportContext& context);

}  // namespace rigforge::assimp_detail
