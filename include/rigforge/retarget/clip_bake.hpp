#pragma once

#include <string>
#include <vector>

#include "rigforge/core/animation.hpp"
#include "rigforge/core/character.hpp"

namespace rigforge {

// The frame times a retarget runs at: the key times of the clip's densest track (the source's frames), or
// start + k/fps up to the clip's end (the last frame landing on it) when fps > 0. A clip without keys gives
// one frame at 0.
std::vector<float> retargetFrameTimes(const AnimationClip& clip, float fps);

// The target character with the new clip: everything of `target` (rest pose, meshes, skins and bind
// matrices, materials) kept, its clips replaced by `clip` (or `clip` appended with keepTargetClips; a clip of
// the same name is then replaced). A note is added to source.conversions.
Character withRetargetedClip(Character target, AnimationClip clip, bool keepTargetClips);

}  // namespace rigforge
