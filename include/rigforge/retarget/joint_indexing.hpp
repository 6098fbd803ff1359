#pragma once

#include <array>
#include <optional>
#include <span>
#include <utility>
#include <vector>

#include "rigforge/armature/body_frame.hpp"
#include "rigforge/armature/canonical_joint.hpp"
#include "rigforge/armature/limb.hpp"
#include "rigforge/retarget/retarget_options.hpp"

namespace rigforge {

// Where on a source chain a target joint takes its motion from: the source joints `a` and `b` (skeleton
// indices) and the blend `t` between their rotations (0 = all `a`). `a == -1` means no source joint: the
// target joint keeps its rest pose.
struct JointSample {
  int a = -1;
  int b = -1;
  float t = 0.0f;  // in [0, 1]

  bool valid() const { return a >= 0; }
};

// The two-bone core of an arm or a leg: positions (indices into limb.joints, increasing) of the upper joint
// (hip, shoulder), the middle joint (knee, elbow) and the end joint (ankle, wrist). Names decide first:
// `canonical` (per skeleton joint, from a name profile; may be empty) naming the upper, lower and end joint
// of an arm or a leg on one limb. Otherwise geometry: an arm ends at its last joint (the hand, where the
// fingers branch off), starts after the clavicle (its second joint when it has four or more) and bends at
// the joint nearest the middle of its rest arc length; a leg takes the two longest consecutive bones (the
// bone to limb.tip counts as the last bone), which skips a hip-offset bone above and the toes below. The
// positions need not be consecutive when twist joints sit between them. nullopt for fewer than three joints.
std::optional<std::array<int, 3>> findTwoBoneCore(
    const Limb& limb, std::span<const Vec3> restPositions,
    const std::vector<std::optional<CanonicalJoint>>& canonical = {});

// The rest geometry of one limb that joint indexing reads.
struct ChainGeometry {
  const Limb* limb = nullptr;
  std::span<const Vec3> restPositions;  // per skeleton joint, model space, metres
  const BodyFrame* frame = nullptr;     // the skeleton's body frame (for kNearest)
};

// Algorithm 3.20's joint-indexing function: for every joint of target.limb (same order) the source
// sample it imitates. `anchors` are (source position, target position) pairs of limb-joint indices that
// must map onto each other, increasing on both sides (the chain ends are added when missing); the mapping
// runs segment by segment between anchors. A target joint in a segment whose source side has no bone is
// left unmatched, except at the segment's anchors.
std::vector<JointSample> mapChainJoints(const ChainGeometry& source, const ChainGeometry& target,
                                        JointIndexing indexing,
                                        std::vector<std::pair<int, int>> anchors = {});

}  // namespace rigforge
