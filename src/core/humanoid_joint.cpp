#include "rigforge/core/humanoid_joint.hpp"

#include <array>

namespace rigforge {

namespace {

constexpr std::array<const char*, kCanonicalJointCount> kNames = {
    "root",       "hips",       "spine0",     "spine1",     "spine2",     "spine3",     "neck",
    "neck1",      "head",       "headTop",    "jaw",        "eye.L",      "eye.R",      "hip.L",
    "upperLeg.L", "lowerLeg.L", "foot.L",     "toes.L",     "shoulder.L", "upperArm.L", "lowerArm.L",
    "hand.L",     "palm.L",     "thumb1.L",   "thumb2.L",   "thumb3.L",   "index1.L",   "index2.L",
    "index3.L",   "middle1.L",  "middle2.L",  "middle3.L",  "ring1.L",    "ring2.L",    "ring3.L",
    "pinky1.L",   "pinky2.L",   "pinky3.L",   "hip.R",      "upperLeg.R", "lowerLeg.R", "foot.R",
    "toes.R",     "shoulder.R", "upperArm.R", "lowerArm.R", "hand.R",     "palm.R",     "thumb1.R",
    "thumb2.R",   "thumb3.R",   "index1.R",   "index2.R",   "index3.R",   "middle1.R",  "middle2.R",
    "middle3.R",  "ring1.R",    "ring2.R",    "ring3.R",    "pinky1.R",   "pinky2.R",   "pinky3.R"};

constexpr std::array<std::string_view, kHumanoidJointCount> kJointNames{
    "Hips",        "Spine",        "Spine1",    "Spine2",      "Neck",        "Head",
    "HeadTop_End", "LeftShoulder", "LeftArm",   "LeftForeArm", "LeftHand",    "RightShoulder",
    "RightArm",    "RightForeArm", "RightHand", "LeftUpLeg",   "LeftLeg",     "LeftFoot",
    "LeftToeBase", "RightUpLeg",   "RightLeg",  "RightFoot",   "RightToeBase"};

using J = HumanoidJoint;
using C = CanonicalJoint;

constexpr std::array<J, kHumanoidJointCount> kParents{
    J::kCount,         J::kHips,     J::kSpine,        J::kSpine1,   J::kSpine2,      J::kNeck,
    J::kHead,          J::kSpine2,   J::kLeftShoulder, J::kLeftArm,  J::kLeftForeArm, J::kSpine2,
    J::kRightShoulder, J::kRightArm, J::kRightForeArm, J::kHips,     J::kLeftUpLeg,   J::kLeftLeg,
    J::kLeftFoot,      J::kHips,     J::kRightUpLeg,   J::kRightLeg, J::kRightFoot};

constexpr std::array<C, kHumanoidJointCount> kCanonical{
    C::kHips,      C::kSpine0,    C::kSpine1,    C::kSpine2,    C::kNeck,      C::kHead,
    C::kHeadTop,   C::kShoulderL, C::kUpperArmL, C::kLowerArmL, C::kHandL,     C::kShoulderR,
    C::kUpperArmR, C::kLowerArmR, C::kHandR,     C::kUpperLegL, C::kLowerLegL, C::kFootL,
    C::kToesL,     C::kUpperLegR, C::kLowerLegR, C::kFootR,     C::kToesR};

size_t idx(J joint) { return static_cast<size_t>(joint); }

}  // namespace

const char* toString(CanonicalJoint joint) {
  const int index = static_cast<int>(joint);
  if (index < 0 || index >= kCanonicalJointCount) return "?";
  return kNames[static_cast<size_t>(index)];
}

bool isFingerJoint(CanonicalJoint joint) {
  return (joint >= C::kThumb1L && joint <= C::kPinky3L) || (joint >= C::kThumb1R && joint <= C::kPinky3R);
}

std::optional<CanonicalJoint> parseCanonicalJoint(std::string_view text) {
  for (int i = 0; i < kCanonicalJointCount; ++i) {
    if (text == kNames[static_cast<size_t>(i)]) return static_cast<CanonicalJoint>(i);
  }
  return std::nullopt;
}

std::string_view humanoidJointName(HumanoidJoint joint) { return kJointNames[idx(joint)]; }

HumanoidJoint humanoidJointParent(HumanoidJoint joint) { return kParents[idx(joint)]; }

CanonicalJoint canonicalJointOf(HumanoidJoint joint) { return kCanonical[idx(joint)]; }

int fingerJointParent(int fingerJoint) {
  const bool left = fingerJoint < kHandFingerJointCount;
  if (fingerJoint % kJointsPerFinger != 0) return kHumanoidJointCount + fingerJoint - 1;
  return static_cast<int>(left ? J::kLeftHand : J::kRightHand);
}

int handMainFingerJoint(bool left) {
  constexpr int kMiddleFinger = 2;
  return kHumanoidJointCount + fingerJointIndex(left, kMiddleFinger, 0);
}

std::string humanoidFingerJointName(bool left, int finger, int joint) {
  static constexpr std::array<const char*, kFingersPerHand> kFingerNames{"Thumb", "Index", "Middle", "Ring",
                                                                         "Pinky"};
  return std::string(left ? "LeftHand" : "RightHand") + kFingerNames[static_cast<size_t>(finger)] +
         std::to_string(joint + 1);
}

std::optional<CanonicalJoint> canonicalFingerJoint(bool left, int finger, int joint) {
  if (joint < 0 || joint >= kJointsPerFinger - 1 || finger < 0 || finger >= kFingersPerHand)
    return std::nullopt;
  const int first = static_cast<int>(left ? C::kThumb1L : C::kThumb1R);
  return static_cast<CanonicalJoint>(first + finger * (kJointsPerFinger - 1) + joint);
}

}  // namespace rigforge
