#pragma once

#include <optional>
#include <string>
#include <string_view>

namespace rigforge {

// The humanoid vocabulary, in one place for every layer: the canonical joints that name profiles, skeleton
// matching and the retargeter speak (CanonicalJoint), and the joints of RigForge's own fitted and synthetic
// humanoid skeleton (HumanoidJoint), which is a subset of them.

// The humanoid joints every name profile maps onto (one shared vocabulary, so a Mixamo "LeftForeArm", a CMU
// "LeftForeArm", a VRM "leftLowerArm" and an Unreal "lowerarm_l" are all kLowerArmL). Spine joints count up
// from the hips (kSpine0 is the lowest); fingers count out from the palm (1 proximal … 3 distal). The text
// form is the one profile files use: "hips", "spine0", "upperArm.L", "index2.R", …
enum class CanonicalJoint {
  kRoot,
  kHips,
  kSpine0,
  kSpine1,
  kSpine2,
  kSpine3,
  kNeck,
  kNeck1,
  kHead,
  kHeadTop,
  kJaw,
  kEyeL,
  kEyeR,
  kHipL,
  kUpperLegL,
  kLowerLegL,
  kFootL,
  kToesL,
  kShoulderL,
  kUpperArmL,
  kLowerArmL,
  kHandL,
  kPalmL,
  kThumb1L,
  kThumb2L,
  kThumb3L,
  kIndex1L,
  kIndex2L,
  kIndex3L,
  kMiddle1L,
  kMiddle2L,
  kMiddle3L,
  kRing1L,
  kRing2L,
  kRing3L,
  kPinky1L,
  kPinky2L,
  kPinky3L,
  kHipR,
  kUpperLegR,
  kLowerLegR,
  kFootR,
  kToesR,
  kShoulderR,
  kUpperArmR,
  kLowerArmR,
  kHandR,
  kPalmR,
  kThumb1R,
  kThumb2R,
  kThumb3R,
  kIndex1R,
  kIndex2R,
  kIndex3R,
  kMiddle1R,
  kMiddle2R,
  kMiddle3R,
  kRing1R,
  kRing2R,
  kRing3R,
  kPinky1R,
  kPinky2R,
  kPinky3R,
  kCount,  // number of canonical joints, not a joint
};

inline constexpr int kCanonicalJointCount = static_cast<int>(CanonicalJoint::kCount);

// Whether a canonical joint is one of a finger's (thumb1.L … pinky3.R).
bool isFingerJoint(CanonicalJoint joint);

// Text form ("upperArm.L").
const char* toString(CanonicalJoint joint);
// Parses the text form, case-sensitively; nullopt for an unknown text.
std::optional<CanonicalJoint> parseCanonicalJoint(std::string_view text);

// The 23 joints of the humanoid skeleton RigForge fits to a mesh and generates with its synthetic humanoids,
// in skeleton order (parent before child): a subset of the canonical joints (see canonicalJointOf). Names
// follow Mixamo without its "mixamorig:" prefix, so a fitted rig with the default profile compares name to
// name.
enum class HumanoidJoint : int {
  kHips,
  kSpine,
  kSpine1,
  kSpine2,
  kNeck,
  kHead,
  kHeadTop,
  kLeftShoulder,
  kLeftArm,
  kLeftForeArm,
  kLeftHand,
  kRightShoulder,
  kRightArm,
  kRightForeArm,
  kRightHand,
  kLeftUpLeg,
  kLeftLeg,
  kLeftFoot,
  kLeftToeBase,
  kRightUpLeg,
  kRightLeg,
  kRightFoot,
  kRightToeBase,
  kCount
};

inline constexpr int kHumanoidJointCount = static_cast<int>(HumanoidJoint::kCount);

// Name of a fitted-skeleton joint ("Hips", "LeftForeArm", …).
std::string_view humanoidJointName(HumanoidJoint joint);

// Parent of a fitted-skeleton joint, HumanoidJoint::kCount for the root.
HumanoidJoint humanoidJointParent(HumanoidJoint joint);

// The canonical joint a fitted-skeleton joint is (kLeftForeArm → kLowerArmL, kHeadTop → kHeadTop).
CanonicalJoint canonicalJointOf(HumanoidJoint joint);

// The fingers of RigForge's fitted and synthetic hands: thumb, index, middle, ring and pinky (finger 0 … 4),
// each three joints from the palm out and an end at the tip (joint 0 … 3), named like Mixamo without its
// prefix ("LeftHandThumb1" … "LeftHandThumb4"). A skeleton with fingers holds them after its
// kHumanoidJointCount joints: the left hand's, then the right's, thumb to pinky, joint 0 to the end, each
// finger's first joint a child of its hand.
inline constexpr int kFingersPerHand = 5;
inline constexpr int kJointsPerFinger = 4;  // three joints and the end
inline constexpr int kHandFingerJointCount = kFingersPerHand * kJointsPerFinger;

// Index of a finger joint among a skeleton's finger joints (0 … 2 × kHandFingerJointCount − 1).
inline constexpr int fingerJointIndex(bool left, int finger, int joint) {
  return (left ? 0 : kHandFingerJointCount) + finger * kJointsPerFinger + joint;
}

// In a skeleton with fingers (the kHumanoidJointCount joints, then the fingers'): the skeleton index of the
// parent of finger joint `fingerJoint` (0 … 2 × kHandFingerJointCount − 1: its hand for a finger's first
// joint, else the joint before it), and the finger joint a hand's +Y points at (the middle finger's first).
int fingerJointParent(int fingerJoint);
int handMainFingerJoint(bool left);

// Name of a finger joint ("LeftHandIndex1" for left, finger 1, joint 0; "RightHandPinky4" for an end).
std::string humanoidFingerJointName(bool left, int finger, int joint);

// The canonical joint of a finger joint (kIndex1L …); nullopt for the end at the tip, which has none.
std::optional<CanonicalJoint> canonicalFingerJoint(bool left, int finger, int joint);

}  // namespace rigforge
