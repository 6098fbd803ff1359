#pragma once

#include <vector>

#include "rigforge/armature/limb.hpp"
#include "rigforge/core/body_axes.hpp"
#include "rigforge/core/math.hpp"
#include "rigforge/core/skeleton.hpp"

namespace rigforge {

// A skeleton's own axes (model space), found from its rest geometry rather than assumed: where its up is
// (the spine direction), which way it faces (the toes point forward), and so where its left is. RigForge's
// convention is +Y up, facing +Z, left +X, but a BVH may be Z-up or face anywhere. `toBody` maps model space
// to the normalized body space that skeleton matching compares in: origin at the pelvis, axes (left, up,
// facing) → (+X, +Y, +Z), lengths divided by the height.
struct BodyFrame : BodyAxes {
  Vec3 origin = Vec3::Zero();    // model space, metres: the pelvis (the root chain's branch point)
  float height = 1.0f;           // metres: extent of the rest joint positions along `up` (> 0)
  int legs[2] = {-1, -1};        // limb indices of the leg pair found by symmetry, left first; -1 if none
  int arms[2] = {-1, -1};        // limb indices of the arm pair found by symmetry, left first; -1 if none
  bool upDetected = false;       // up came from the geometry (false: +Y assumed)
  bool facingDetected = false;  // facing came from the feet (false: from names, or +Z assumed)

  // Model-space point → normalized body space (see above).
  Vec3 toBody(const Vec3& point) const;
  // Model-space direction → body space (rotation only).
  Vec3 directionToBody(const Vec3& direction) const;
};

// Finds the body frame of `skeleton` from its limbs and the model-space rest positions of its joints
// (`positions`, one per joint). Pairs of sibling limbs with the same shape are the legs (the pair nearest the
// pelvis) and the arms; up points from the leg roots to the arm roots (to the rest of the body without
// arms); left-right is the pair axis; facing is the side the feet point to. `leftHint`, when non-empty,
// holds per joint +1 for a name saying left, -1 for right, 0 otherwise; it decides the facing when the
// feet point forward or back by less than 3 % of the skeleton's extent (flat-footed stick skeletons, a rig
// fitted to a mesh without feet). Without any pair, +Y up and facing +Z are assumed.
BodyFrame detectBodyFrame(const Skeleton& skeleton, const std::vector<Vec3>& positions, const LimbSet& limbs,
                          const std::vector<int>& leftHint = {});

}  // namespace rigforge
