#pragma once

#include <span>
#include <vector>

#include "rigforge/armature/body_frame.hpp"
#include "rigforge/armature/limb.hpp"
#include "rigforge/core/math.hpp"
#include "rigforge/core/skeleton.hpp"
#include "rigforge/retarget/joint_indexing.hpp"

namespace rigforge {

// Step 1, the body part: the rotation that takes the source's model space to the target's so that the
// source's body frame (left, up, forward) lands on the target's. With `snapToAxes`, a frame axis within 25°
// of a principal axis is snapped onto it first, so two upright characters get an exact signed permutation
// (identity for two +Y-up, +Z-facing files) instead of a few degrees of detection noise.
Quat alignBodyFrames(const BodyFrame& source, const BodyFrame& target, bool snapToAxes = true);

// The body's unit up (model space) as the retargeter measures heights along it: `frame.up`, snapped onto the
// principal axis within 25° of it (so an imported +Y-up character's floor is y = const, whatever few degrees
// the detection leans), else as detected.
Vec3 snappedUp(const BodyFrame& frame);

// The rest "bone direction" of every joint of a skeleton: model-space unit direction from the joint to the
// next joint of its limb, or to the limb's tip for an effector; zero for joints outside limbs and for
// effectors without a tip. `restPositions` are model space, metres, one per joint.
std::vector<Vec3> restBoneDirections(const LimbSet& limbs, std::span<const Vec3> restPositions);

// Step 1, the joint part: the minimal rotation (no twist about the bone) turning the target's rest bone
// direction onto the aligned source rest direction, in target model space; identity when either is zero.
Quat restCorrection(const Vec3& targetDirection, const Vec3& alignedSourceDirection);

// What one target joint imitates: its source sample and its rest correction C, so that at every frame its
// model rotation is  A·D·A⁻¹ · C · R_rest  with D the source sample's model rotation relative to its rest
// (A = alignBodyFrames). Unmatched joints (source.a == −1) keep their local rest rotation.
struct JointCorrespondence {
  JointSample source;
  Quat restCorrection = Quat::Identity();  // target model space
};

// The source direction a sample stands for: its two joints' rest bone directions blended by t (normalized;
// zero when both are zero).
Vec3 sampleDirection(const JointSample& sample, std::span<const Vec3> sourceDirections);

// Rest corrections for a whole target skeleton: for each matched joint, restCorrection(target direction,
// A · source direction); a joint without a usable direction on either side inherits its parent's correction
// (identity at the top). `enabled == false` gives identity everywhere (pure world-delta transfer).
void computeRestCorrections(std::span<const int> targetParents, std::span<const Vec3> targetDirections,
                            std::span<const Vec3> sourceDirections, const Quat& alignment, bool enabled,
                            std::span<JointCorrespondence> correspondences);

}  // namespace rigforge
