#pragma once

#include <span>
#include <string>

#include "rigforge/core/animation.hpp"
#include "rigforge/core/math.hpp"
#include "rigforge/core/skeleton.hpp"
#include "rigforge/kinematics/pose_frames.hpp"

namespace rigforge {

// Which joints and channels bakeClip keys.
enum class BakedTracks {
  kMoving,  // a channel only where it leaves the joint's rest value (by more than 1e-6) at some frame
  kEvery,   // every joint, translation, rotation and scale, even at rest
};

// A clip on `skeleton` from one local pose per frame (`locals`, frames × joints, row-major) at `times`, with
// linear keys. With kMoving, joints that never move get no track and keep the rest pose, as the skeleton's
// own file has it; with kEvery, the clip alone gives the whole pose. Rotations are normalized and kept in
// one hemisphere from frame to frame. `skeletonIndex` is the skeleton's index in its Character.
AnimationClip bakeClip(const Skeleton& skeleton, std::span<const Transform> locals,
                       std::span<const float> times, const std::string& name, int skeletonIndex,
                       BakedTracks tracks = BakedTracks::kMoving);
// The same from compact frames (one per entry of `times`).
AnimationClip bakeClip(const Skeleton& skeleton, const PoseFrames& frames, std::span<const float> times,
                       const std::string& name, int skeletonIndex, BakedTracks tracks = BakedTracks::kMoving);
// The same, releasing the frames' rotation blocks as their keys go into the clip (`frames` is left with no
// rotations), so that the frames and the clip are not both whole in memory: the same clip as the copy's.
AnimationClip bakeClip(const Skeleton& skeleton, PoseFrames&& frames, std::span<const float> times,
                       const std::string& name, int skeletonIndex, BakedTracks tracks = BakedTracks::kMoving);

}  // namespace rigforge
