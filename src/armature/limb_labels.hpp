#pragma once

#include <optional>
#include <vector>

#include "rigforge/armature/body_frame.hpp"
#include "rigforge/armature/canonical_joint.hpp"
#include "rigforge/armature/limb.hpp"
#include "rigforge/core/skeleton.hpp"

namespace rigforge {

// Sets `label` on every limb of `set`. Geometry in the body frame decides first: the symmetric pairs are the
// legs and arms (left/right by the side of the body they hang on), limbs below an arm are fingers (thumb the
// most forward, then index … pinky), the centred upward path from the pelvis is the spine and its last limb
// the neck/head, a centred limb leaving the pelvis backwards or downwards is a tail, a lone side limb at the
// chest or pelvis is an arm or a leg. When `canonical` (per joint, from a matched name profile) is given and
// names a limb's joints, the names decide what the limb is; the side still comes from the geometry whenever
// the limb is clearly off-centre, so a skeleton with swapped Left/Right names is labelled by where its
// limbs are.
void labelLimbs(const Skeleton& skeleton, const std::vector<Vec3>& positions, const BodyFrame& frame,
                LimbSet& set, const std::vector<std::optional<CanonicalJoint>>& canonical = {});

}  // namespace rigforge
