#pragma once

#include <array>
#include <vector>

#include "rigforge/core/humanoid_joint.hpp"
#include "rigforge/rig/synthetic_humanoid.hpp"
#include "synthetic_body_part.hpp"

namespace rigforge {

// A synthetic humanoid's hand with fingers: the parts of its palm (one metacarpal per finger, moved by the
// hand joint and fused with the body like the rest of it), of its thumb and of its fingers (phalanges joined
// to the palm over a short blend, so fingers apart stay apart), and the fingers' ground-truth joints.
struct SyntheticHand {
  std::vector<BodyPart> parts;
  std::array<Vec3, kHandFingerJointCount>
      joints{};  // model space, metres: thumb to pinky, joint 1 to the end
};

// Builds the hand of `params.fingers` (not kNone) at `wrist` (the hand joint, metres), its fingers pointing
// along the unit `along` (the forearm's direction) and the thumb forward (+Z, or up when the hand points
// forward). `handJoint` is the skeleton index of the hand joint, `firstFingerJoint` that of this hand's first
// finger joint (the thumb's first).
SyntheticHand syntheticHand(const SyntheticHumanoidParams& params, const Vec3& wrist, const Vec3& along,
                            int handJoint, int firstFingerJoint);

// The blend of the implicit surface between a finger and the rest (metres): short enough that fingers a
// voxel apart stay apart.
float fingerSurfaceBlend(const SyntheticHumanoidParams& params);

}  // namespace rigforge
