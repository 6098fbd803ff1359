#include "rigforge/armature/canonical_joint.hpp"

namespace rigforge {

namespace {

constexpr int kFirstLeft = static_cast<int>(CanonicalJoint::kHipL);
constexpr int kFirstRight = static_cast<int>(CanonicalJoint::kHipR);
constexpr int kSideCount = kFirstRight - kFirstLeft;
constexpr int kFirstThumb = static_cast<int>(CanonicalJoint::kThumb1L) - kFirstLeft;

}  // namespace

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
