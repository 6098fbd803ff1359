#pragma once

#include "rigforge/armature/limb_label.hpp"
#include "rigforge/core/humanoid_joint.hpp"

namespace rigforge {

// What a canonical joint (rigforge/core/humanoid_joint.hpp) means for limbs and chains.

// The limb label a canonical joint belongs to: kUpperArmL → arm.L, kIndex2R → index.R, kNeck → neck,
// kHips and kSpine* → spine, kEye* and kJaw → neck (face bones hang from the head), kRoot → other.
LimbLabel limbLabelOf(CanonicalJoint joint);

// True for the joints that must stay chain members whatever hangs off them: knees, elbows, ankles, wrists.
bool isKeyJoint(CanonicalJoint joint);

}  // namespace rigforge
