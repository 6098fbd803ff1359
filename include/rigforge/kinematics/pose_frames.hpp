#pragma once

#include <span>
#include <vector>

#include "rigforge/core/math.hpp"
#include "rigforge/core/skeleton.hpp"

namespace rigforge {

// Local poses of many frames that differ from one base pose only in their joint rotations and in one joint's
// translation: what a retarget makes (joint angles and root motion). Stored as frames × joints rotations and
// one translation per frame, 16 B per joint and frame instead of a whole Transform's 40 B, so that an hour of
// motion fits beside its baked clip. The rotations are kept in blocks of kBlockFrames frames, so that a bake
// can release the frames block by block as it fills the clip (bakeClip on an rvalue).
struct PoseFrames {
  static constexpr size_t kBlockFrames = 1024;

  std::vector<Transform> base;            // per joint: every frame's translation and scale (rotation unused)
  int movingJoint = -1;                   // the joint whose translation varies from frame to frame, or -1
  std::vector<std::vector<Quat>> blocks;  // kBlockFrames frames × joints each (the last fewer), frame-major
  std::vector<Vec3> translations;         // per frame: movingJoint's local translation, parent space, metres

  // `frames` frames of `base` (rotations and the moving joint's translation included).
  static PoseFrames repeat(std::span<const Transform> base, int movingJoint, size_t frames);

  size_t jointCount() const { return base.size(); }
  size_t frameCount() const { return translations.size(); }
  // Frame `frame`'s local rotations, one per joint.
  std::span<Quat> rotationsOf(size_t frame) {
    return {blocks[frame / kBlockFrames].data() + (frame % kBlockFrames) * base.size(), base.size()};
  }
  std::span<const Quat> rotationsOf(size_t frame) const {
    return {blocks[frame / kBlockFrames].data() + (frame % kBlockFrames) * base.size(), base.size()};
  }

  // Joint `joint`'s local transform at `frame`.
  Transform local(size_t frame, size_t joint) const;
  // Writes frame `frame` into `pose` (one entry per joint): its rotations and the moving joint's translation.
  // Other translations and scales are left as they are, so a pose that starts as `base` stays right.
  void load(size_t frame, Pose& pose) const;
  // The reverse of load: `pose`'s rotations and moving translation become frame `frame`.
  void store(size_t frame, const Pose& pose);
  // Every frame as whole local transforms, frames × joints.
  std::vector<Transform> toTransforms() const;
  // False when a rotation or translation is NaN or infinite.
  bool finite() const;
};

}  // namespace rigforge
