#pragma once

#include "rigforge/core/animation.hpp"
#include "rigforge/core/skeleton.hpp"

namespace rigforge {

// Resamples `clip` at a fixed frame rate: every track the clip has is replaced by LINEAR keys at
// start + k / fps for k = 0 … ceil(duration · fps), the last key landing exactly on the clip's end. Used by
// `convert --fps` and by exporters that need uniform frames (BVH). Fails on a non-positive or non-finite fps.
Result<AnimationClip> resampleClip(const Skeleton& skeleton, const AnimationClip& clip, float fps);

}  // namespace rigforge
