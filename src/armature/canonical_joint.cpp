#include "rigforge/armature/canonical_joint.hpp"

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

constexpr int kFirstLeft = static_cast<int>(CanonicalJoint::kHipL);
constexpr int kFirstRight = static_cast<int>(CanonicalJoint::kHipR);
constexpr int kSideCount = kFirstRight - kFirstLeft;
constexpr int kFirstThumb = static_cast<int>(CanonicalJoint::kThumb1L) - kFirstLeft;

}  // namespace

const char* toString(CanonicalJoint joint) {
  const int index = static_cast<int>(joint);
  if (index < 0 || index >= kCanonicalJointCount) return "?";
  return kNames[static_cast<size_t>(index)];
}

std::optional<CanonicalJoint> parseCanonicalJoint(std::string_view text) {
  for (int i = 0; i < kCanonicalJointCount; ++i) {
    if (text == kNames[static_cast<size_t>(i)]) return static_cast<CanonicalJoint>(i);
  }
  return std::nullopt;
}

LimbLabel limbLabelOf(CanonicalJoint joint) {
  const int index = static_cast<int>(joint);
  if (index < kFirstLeft) {
    if (joint == CanonicalJoint::kRoot) return LimbLabel::kOther;
    if (joint == CanonicalJoint::kHips || index <= static_cast<int>(CanonicalJoint::kSpine3)) {
      return LimbLabel::kSpine;
    }
    return LimbLabel::kNeck;
  }
  const Side side = index < kFirstRight ? Side::kLeft : Side::kRight;
  const int offset = (index - kFirstLeft) % kSideCount;
  if (offset < static_cast<int>(CanonicalJoint::kShoulderL) - kFirstLeft)
    return makeLabel(LimbKind::kLeg, side);
  if (offset < kFirstThumb) return makeLabel(LimbKind::kArm, side);
  return makeLabel(LimbKind::kFinger, side, (offset - kFirstThumb) / 3);
}

bool isKeyJoint(CanonicalJoint joint) {
  switch (joint) {
    case CanonicalJoint::kLowerLegL:
    case CanonicalJoint::kLowerLegR:
    case CanonicalJoint::kFootL:
    case CanonicalJoint::kFootR:
    case CanonicalJoint::kLowerArmL:
    case CanonicalJoint::kLowerArmR:
    case CanonicalJoint::kHandL:
    case CanonicalJoint::kHandR:
      return true;
    default:
      return false;
  }
}

}  // namespace rigforge
