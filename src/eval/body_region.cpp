#include "rigforge/eval/reference_skin.hpp"

namespace rigforge {

const char* toString(BodyRegion region) {
  switch (region) {
    case BodyRegion::kHead:
      return "head";
    case BodyRegion::kTorso:
      return "torso";
    case BodyRegion::kShoulders:
      return "shoulders";
    case BodyRegion::kUpperArms:
      return "upper arms";
    case BodyRegion::kForearms:
      return "forearms";
    case BodyRegion::kHands:
      return "hands";
    case BodyRegion::kThighs:
      return "thighs";
    case BodyRegion::kShins:
      return "shins";
    case BodyRegion::kFeet:
      return "feet";
    case BodyRegion::kOther:
      return "other";
  }
  return "other";
}

BodyRegion bodyRegionOf(CanonicalJoint joint) {
  switch (joint) {
    case CanonicalJoint::kRoot:
    case CanonicalJoint::kHips:
    case CanonicalJoint::kSpine0:
    case CanonicalJoint::kSpine1:
    case CanonicalJoint::kSpine2:
    case CanonicalJoint::kSpine3:
    case CanonicalJoint::kHipL:
    case CanonicalJoint::kHipR:
      return BodyRegion::kTorso;
    case CanonicalJoint::kNeck:
    case CanonicalJoint::kNeck1:
    case CanonicalJoint::kHead:
    case CanonicalJoint::kHeadTop:
    case CanonicalJoint::kJaw:
    case CanonicalJoint::kEyeL:
    case CanonicalJoint::kEyeR:
      return BodyRegion::kHead;
    case CanonicalJoint::kUpperLegL:
    case CanonicalJoint::kUpperLegR:
      return BodyRegion::kThighs;
    case CanonicalJoint::kLowerLegL:
    case CanonicalJoint::kLowerLegR:
      return BodyRegion::kShins;
    case CanonicalJoint::kFootL:
    case CanonicalJoint::kFootR:
    case CanonicalJoint::kToesL:
    case CanonicalJoint::kToesR:
      return BodyRegion::kFeet;
    case CanonicalJoint::kShoulderL:
    case CanonicalJoint::kShoulderR:
      return BodyRegion::kShoulders;
    case CanonicalJoint::kUpperArmL:
    case CanonicalJoint::kUpperArmR:
      return BodyRegion::kUpperArms;
    case CanonicalJoint::kLowerArmL:
    case CanonicalJoint::kLowerArmR:
      return BodyRegion::kForearms;
    default:
      break;
  }
  const auto between = [joint](CanonicalJoint first, CanonicalJoint last) {
    return static_cast<int>(joint) >= static_cast<int>(first) &&
           static_cast<int>(joint) <= static_cast<int>(last);
  };
  // The hand, palm and fingers of either side.
  if (between(CanonicalJoint::kHandL, CanonicalJoint::kPinky3L) ||
      between(CanonicalJoint::kHandR, CanonicalJoint::kPinky3R))
    return BodyRegion::kHands;
  return BodyRegion::kOther;
}

}  // namespace rigforge
