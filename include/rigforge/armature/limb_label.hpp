#pragma once

#include <optional>
#include <string_view>

namespace rigforge {

// Which side of the body something is on, in the character's own frame (its LEFT is +X when it stands +Y up
// facing +Z): the side a limb hangs from, not the side its name claims.
enum class Side { kCenter, kLeft, kRight };

const char* toString(Side side);

// What a limb (a chain of joints, see Limb) is for, as the retargeting layer needs to know it: spine, neck
// and head, the four main limbs, the five fingers of each hand, a tail, or anything else (a ponytail, a prop,
// a wing). The text forms are the ones chain-map files use: "spine", "neck", "arm.L", "leg.R", "thumb.L",
// "index.R", "middle.L", "ring.L", "pinky.R", "tail", "other".
enum class LimbLabel {
  kSpine,
  kNeck,
  kArmL,
  kArmR,
  kLegL,
  kLegR,
  kThumbL,
  kIndexL,
  kMiddleL,
  kRingL,
  kPinkyL,
  kThumbR,
  kIndexR,
  kMiddleR,
  kRingR,
  kPinkyR,
  kTail,
  kOther,
};

// The kind of a label with its side removed: arm.L and arm.R are both kArm, all ten fingers are kFinger.
enum class LimbKind { kSpine, kNeck, kArm, kLeg, kFinger, kTail, kOther };

// The names of the kinds: "spine", "neck", "arm", "leg", "finger", "tail", "other".
const char* toString(LimbKind kind);
// Parses a name given by `toString`; nullopt for an unknown text.
std::optional<LimbKind> parseLimbKind(std::string_view text);

const char* toString(LimbLabel label);
// Parses the text form ("arm.L"); nullopt for an unknown text.
std::optional<LimbLabel> parseLimbLabel(std::string_view text);

Side sideOf(LimbLabel label);
LimbKind kindOf(LimbLabel label);
// The same label on the other side (arm.L ↔ arm.R); labels without a side are returned unchanged.
LimbLabel mirrored(LimbLabel label);
// The label of `kind` on `side`; for kFinger, `finger` (0 thumb … 4 pinky) selects the finger. Center-side
// arms, legs and fingers do not exist: they come back as kOther.
LimbLabel makeLabel(LimbKind kind, Side side, int finger = 0);

}  // namespace rigforge
