#pragma once

#include <span>
#include <string>
#include <vector>

#include "rigforge/core/animation.hpp"
#include "rigforge/core/character.hpp"
#include "rigforge/core/skeleton.hpp"

namespace rigforge {

// The frame times a retarget runs at: the key times of the clip's densest track (the source's frames), or
// start + k/fps up to the clip's end (the last frame landing on it) when fps > 0. A clip without keys gives
// one frame at 0.
std::vector<float> retargetFrameTimes(const AnimationClip& clip, float fps);

// Step 8: a clip on `skeleton` from one local pose per frame (`locals`, frames × joints, row-major) at
// `times`: a linear rotation track for every joint whose rotation leaves its rest value (by more than 1e-6)
// at some frame, a linear translation track for every joint whose translation does, and a scale track where
// scale does. Joints that never move get no track and keep the rest pose, as the target's own file has it.
AnimationClip bakeClip(const Skeleton& skeleton, std::span<const Transform> locals,
                       std::span<const float> times, const std::string& name, int skeletonIndex);

// The target character with the new clip: everything of `target` (rest pose, meshes, skins and bind
// matrices, materials) kept, its clips replaced by `clip` (or `clip` appended with keepTargetClips; a clip of
// the same name is then replaced). A note is added to source.conversions.
Character withRetargetedClip(Character target, AnimationClip clip, bool keepTargetClips);

}  // namespace rigforge
