#include "rigforge/armature/limb_label.hpp"

#include <array>

namespace rigforge {

namespace {

constexpr std::array<const char*, 18> kLabelNames = {
    "spine",  "neck",    "arm.L",   "arm.R",   "leg.L",    "leg.R",  "thumb.L", "index.L", "middle.L",
    "ring.L", "pinky.L", "thumb.R", "index.R", "middle.R", "ring.R", "pinky.R", "tail",    "other"};

constexpr std::array<const char*, 7> kKindNames = {"spine", "neck", "arm", "leg", "finger", "tail", "other"};

}  // namespace

const char* toString(Side side) {
  switch (side) {
    case Side::kLeft:
      return "L";
    case Side::kRight:
      return "R";
    case Side::kCenter:
      break;
  }
  return "C";
}

const char* toString(LimbLabel label) { return kLabelNames[static_cast<size_t>(label)]; }

std::optional<LimbLabel> parseLimbLabel(std::string_view text) {
  for (size_t i = 0; i < kLabelNames.size(); ++i) {
    if (text == kLabelNames[i]) return static_cast<LimbLabel>(i);
  }
  return std::nullopt;
}

const char* toString(LimbKind kind) { return kKindNames[static_cast<size_t>(kind)]; }

std::optional<LimbKind> parseLimbKind(std::string_view text) {
  for (size_t i = 0; i < kKindNames.size(); ++i) {
    if (text == kKindNames[i]) return static_cast<LimbKind>(i);
  }
  return std::nullopt;
}

Side sideOf(LimbLabel label) {
  switch (label) {
    case LimbLabel::kArmL:
    case LimbLabel::kLegL:
    case LimbLabel::kThumbL:
    case LimbLabel::kIndexL:
    case LimbLabel::kMiddleL:
    case LimbLabel::kRingL:
    case LimbLabel::kPinkyL:
      return Side::kLeft;
    case LimbLabel::kArmR:
    case LimbLabel::kLegR:
    case LimbLabel::kThumbR:
    case LimbLabel::kIndexR:
    case LimbLabel::kMiddleR:
    case LimbLabel::kRingR:
    case LimbLabel::kPinkyR:
      return Side::kRight;
    default:
      return Side::kCenter;
  }
}

LimbKind kindOf(LimbLabel label) {
  switch (label) {
    case LimbLabel::kSpine:
      return LimbKind::kSpine;
    case LimbLabel::kNeck:
      return LimbKind::kNeck;
    case LimbLabel::kArmL:
    case LimbLabel::kArmR:
      return LimbKind::kArm;
    case LimbLabel::kLegL:
    case LimbLabel::kLegR:
      return LimbKind::kLeg;
    case LimbLabel::kTail:
      return LimbKind::kTail;
    case LimbLabel::kOther:
      return LimbKind::kOther;
    default:
      return LimbKind::kFinger;
  }
}

namespace {

// Index 0 thumb … 4 pinky of a finger label.
int fingerOf(LimbLabel label) {
  const int value = static_cast<int>(label);
  if (sideOf(label) == Side::kLeft) return value - static_cast<int>(LimbLabel::kThumbL);
  return value - static_cast<int>(LimbLabel::kThumbR);
}

}  // namespace

LimbLabel makeLabel(LimbKind kind, Side side, int finger) {
  switch (kind) {
    case LimbKind::kSpine:
      return LimbLabel::kSpine;
    case LimbKind::kNeck:
      return LimbLabel::kNeck;
    case LimbKind::kTail:
      return LimbLabel::kTail;
    case LimbKind::kOther:
      return LimbLabel::kOther;
    case LimbKind::kArm:
      return side == Side::kLeft    ? LimbLabel::kArmL
             : side == Side::kRight ? LimbLabel::kArmR
                                    : LimbLabel::kOther;
    case LimbKind::kLeg:
      return side == Side::kLeft    ? LimbLabel::kLegL
             : side == Side::kRight ? LimbLabel::kLegR
                                    : LimbLabel::kOther;
    case LimbKind::kFinger:
      if (finger < 0 || finger > 4 || side == Side::kCenter) return LimbLabel::kOther;
      return static_cast<LimbLabel>((side == Side::kLeft ? static_cast<int>(LimbLabel::kThumbL)
                                                         : static_cast<int>(LimbLabel::kThumbR)) +
                                    finger);
  }
  return LimbLabel::kOther;
}

LimbLabel mirrored(LimbLabel label) {
  const Side side = sideOf(label);
  if (side == Side::kCenter) return label;
  const Side other = side == Side::kLeft ? Side::kRight : Side::kLeft;
  const LimbKind kind = kindOf(label);
  return makeLabel(kind, other, kind == LimbKind::kFinger ? fingerOf(label) : 0);
}

}  // namespace rigforge
