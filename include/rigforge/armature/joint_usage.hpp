#pragma once

#include <vector>

#include "rigforge/core/character.hpp"

namespace rigforge {

// Which joints of one skeleton actually do something: deform a mesh (a non-zero weight in some skin) or
// move (a clip track whose values change). Chain extraction sets aside joints that do neither, as control and
// helper bones. The `has…` flags say whether the evidence exists at all. Only a skin makes usage decisive: a
// BVH motion has no skin, and a finger whose channels stay constant in one take is still a finger.
struct JointUsage {
  std::vector<bool> skinned;   // per joint: weight > 0 on at least one vertex of a skin of this skeleton
  std::vector<bool> animated;  // per joint: some clip of this skeleton has a track on it that changes
  bool hasSkin = false;       // the character has a skin over this skeleton with at least one weighted vertex
  bool hasAnimation = false;  // the character has a clip for this skeleton with at least one changing track

  // True when a skin exists and the joint neither deforms a vertex nor moves in any clip.
  bool unused(int joint) const;
};

// Computes the usage of skeleton `skeletonIndex` of `character`. A skin belongs to the skeleton when all its
// joints index it (skins hold skeleton joint indices); a track "changes" when two of its key values differ
// by more than 1e-5 (metres, quaternion components or scale factors). An out-of-range index gives all-false
// usage with both flags false.
JointUsage computeJointUsage(const Character& character, int skeletonIndex);

}  // namespace rigforge
