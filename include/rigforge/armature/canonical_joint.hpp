#pragma once

#include <optional>
#include <string_view>

#include "rigforge/armature/limb_label.hpp"

namespace rigforge {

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

// Text form ("upperArm.L").
const char* toString(CanonicalJoint joint);
// Parses the text form, case-sensitively; nullopt for an unknown text.
std::optional<CanonicalJoint> parseCanonicalJoint(std::string_view text);

// The limb label a canonical joint belongs to: kUpperArmL → arm.L, kIndex2R → index.R, kNeck → neck,
// kHips and kSpine* → spine, kEye* and kJaw → neck (face bones hang from the head), kRoot → other.
LimbLabel limbLabelOf(CanonicalJoint joint);

// True for the joints that must stay chain members whatever hangs off them: knees, elbows, ankles, wrists.
bool isKeyJoint(CanonicalJoint joint);

}  // namespace rigforge
