#pragma once

#include <span>

#include "rigforge/armature/body_frame.hpp"
#include "rigforge/armature/limb.hpp"
#include "rigforge/core/math.hpp"
#include "rigforge/retarget/retarget_options.hpp"

namespace rigforge {

// The pelvis height over the lowest rest joint of the legs (tips included), measured along the body's up,
// metres: the leg length that scales root motion. Falls back to the pelvis height over the lowest joint of
// the whole skeleton, then to the body height, when there are no legs or the value is not positive.
float hipHeight(const LimbSet& limbs, const BodyFrame& frame, std::span<const Vec3> restPositions,
                int pelvis);

// The factor applied to source root translations: lerp(1, targetHipHeight / sourceHipHeight, rootScale).
float rootTranslationScale(float sourceHipHeight, float targetHipHeight, const RootMotionOptions& options);

// Step 3 for one frame: the target pelvis's model position from the source pelvis's, x_t = A·x_s·scale;
// with `inPlace` the horizontal part (perpendicular to the target's up) is the target's rest pelvis's.
Vec3 targetRootPosition(const Vec3& sourceRoot, const Quat& alignment, float scale, const Vec3& targetUp,
                        const Vec3& targetRestRoot, bool inPlace);

}  // namespace rigforge
