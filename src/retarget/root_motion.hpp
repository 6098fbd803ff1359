#pragma once

#include <span>

#include "rigforge/armature/body_frame.hpp"
#include "rigforge/armature/limb.hpp"
#include "rigforge/core/math.hpp"
#include "rigforge/retarget/retarget_options.hpp"

namespace rigforge {

// The leg length that scales root motion, metres, as it would stand straight: per leg (its two-bone core,
// findTwoBoneCore), the pelvis's height over the hip joint along the body's up, plus the thigh and shin
// lengths, plus the ankle's height over the foot's lowest joint (tip included); the mean over the legs. It
// does not change when a reference pose bends the knees. Falls back to the pelvis height over the lowest
// joint of the whole skeleton, then to the body height, when there are no legs or the value is not positive.
float hipHeight(const LimbSet& limbs, const BodyFrame& frame, std::span<const Vec3> restPositions,
                int pelvis);

// The body height as it would stand straight, metres: `hipHeight` plus the bone lengths from the pelvis
// up to the top of the head (the neck chain's tip or end, else the spine's end), so that a reference pose
// with bent knees or a bowed head measures the same as a rest pose. The body frame's height (the joints'
// extent along up) when there is no spine.
float standingHeight(const LimbSet& limbs, const BodyFrame& frame, std::span<const int> parents,
                     std::span<const Vec3> restPositions, int pelvis, float hipHeight);

// The factor applied to source root translations: lerp(1, targetHipHeight / sourceHipHeight, rootScale).
float rootTranslationScale(float sourceHipHeight, float targetHipHeight, const RootMotionOptions& options);

// Step 3 for one frame: the target pelvis's model position from the source pelvis's, x_t = A·x_s·scale;
// with `inPlace` the horizontal part (perpendicular to the target's up) is the target's rest pelvis's.
Vec3 targetRootPosition(const Vec3& sourceRoot, const Quat& alignment, float scale, const Vec3& targetUp,
                        const Vec3& targetRestRoot, bool inPlace);

}  // namespace rigforge
