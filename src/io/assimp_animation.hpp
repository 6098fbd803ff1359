#pragma once

#include "assimp_context.hpp"

namespace rigforge::assimp_detail {

// Turns every aiAnimation into an AnimationClip of skeleton 0 (needs the skeleton built): each aiNodeAnim's
// position, rotation and scaling keys become LINEAR translation, rotation and scale tracks of the joint of
// the node it names. Key times are converted from ticks to seconds with mTicksPerSecond (25 when the file
// gives 0); keys at a time already seen replace the earlier key, and keys going back in time or holding
// non-finite values are dropped, so key times strictly increase. Clip names are made unique. Mesh and morph
// channels are not imported (warned).
void buildClips(ImportContext& context);

}  // namespace rigforge::assimp_detail
