#include "synthetic_hand.hpp"

#include <algorithm>
#include <cmath>

namespace rigforge {
namespace {

constexpr float kRadiansPerDegree = 3.14159265358979323846f / 180.0f;

// The hand's proportions, as fractions of the height (a 1.75 m adult's hand is 19 cm long).
constexpr float kPalmLength = 0.052f;          // wrist to the middle finger's knuckle
constexpr float kFingerRadius = 0.0046f;       // a proximal phalanx's radius at girth 1
constexpr float kMiddleFingerLength = 0.044f;  // the middle finger's knuckle to its tip pad's centre
constexpr float kMetacarpalStart = 0.012f;     // metacarpals start this far beyond the wrist…
constexpr float kMetacarpalConverge = 0.35f;   // …this share of their knuckles' offset from the middle
constexpr float kMetacarpalShort = 0.6f;       // radii: a metacarpal ends short of its knuckle (the web)
constexpr float kThumbBaseAlong = 0.015f;      // the thumb's first joint beyond the wrist…
constexpr float kThumbBaseAcross = 0.011f;     // …and towards the thumb's side
constexpr float kFingerSkinBlend = 0.006f;     // the reference skin's blend on the fingers
constexpr float kFingerSurfaceBlend = 0.002f;  // the implicit surface's blend of a finger with the rest

// Index, middle, ring and pinky: length relative to the middle finger's, and how far the knuckle sits behind
// the middle finger's (fraction of the height).
constexpr std::array<float, 4> kFingerLengths{0.92f, 1.0f, 0.95f, 0.76f};
constexpr std::array<float, 4> kKnuckleBack{0.002f, 0.0f, 0.002f, 0.008f};
// Joints 2 and 3 and the end, as shares of the knuckle-to-end length (proximal, middle, distal phalanx).
constexpr std::array<float, 3> kPhalanxEnds{0.45f, 0.75f, 1.0f};
// The thumb's metacarpal and two phalanges, fractions of the height.
constexpr std::array<float, 3> kThumbBones{0.026f, 0.019f, 0.016f};

// How the fingers lie: degrees between neighbouring fingers, the gap between neighbours at the knuckles
// (metres, negative where they overlap), the thumb's angle from the fingers' direction, and whether the
// fingers fuse with each other like the rest of the body.
struct FingerLayout {
  float spread = 0.0f;
  float gap = 0.0f;
  float thumbAngle = 0.0f;
  bool fused = false;
};

FingerLayout layoutOf(const SyntheticHumanoidParams& p, float radius) {
  switch (p.fingers) {
    case SyntheticFingers::kSpread:
      return {9.0f, std::max(0.3f * radius, 1.5f * p.voxelSize), 50.0f, false};
    case SyntheticFingers::kTogether:
      return {0.0f, std::max(0.2f * radius, 1.5f * p.voxelSize), 25.0f, false};
    case SyntheticFingers::kFused:
    case SyntheticFingers::kNone:
      break;
  }
  return {0.0f, -0.3f * radius, 10.0f, true};
}

BodyPart handCapsule(const Vec3& a, const Vec3& b, float ra, float rb, int joint) {
  BodyPart part;
  part.a = a;
  part.b = b;
  part.ra = ra;
  part.rb = rb;
  part.joint = joint;
  return part;
}

}  // namespace

float fingerSurfaceBlend(const SyntheticHumanoidParams& params) {
  return kFingerSurfaceBlend * params.height;
}

SyntheticHand syntheticHand(const SyntheticHumanoidParams& p, const Vec3& wrist, const Vec3& along,
                            int handJoint, int firstFingerJoint) {
  const float H = p.height;
  const float r = kFingerRadius * H * (0.6f + 0.4f * p.girth);
  Vec3 across = Vec3::UnitZ() - Vec3::UnitZ().dot(along) * along;
  if (across.norm() < 0.1f) across = Vec3::UnitY() - Vec3::UnitY().dot(along) * along;
  across.normalize();
  const Vec3 palmNormal = along.cross(across);
  const FingerLayout layout = layoutOf(p, r);
  const float spacing = 2.0f * r + layout.gap;
  SyntheticHand hand;
  const auto phalanx = [&](const Vec3& a, const Vec3& b, float ra, float rb, int joint) {
    BodyPart part = handCapsule(a, b, ra, rb, joint);
    part.finger = !layout.fused;
    part.skinBlend = kFingerSkinBlend * H;
    part.jointEnds = true;
    hand.parts.push_back(part);
  };

  const Vec3 thumbDir = std::cos(layout.thumbAngle * kRadiansPerDegree) * along +
                        std::sin(layout.thumbAngle * kRadiansPerDegree) * across;
  Vec3 joint = wrist + kThumbBaseAlong * H * along + kThumbBaseAcross * H * across;
  hand.joints[0] = joint;
  for (int k = 0; k < 3; ++k) {
    joint += kThumbBones[static_cast<size_t>(k)] * H * thumbDir;
    hand.joints[static_cast<size_t>(k + 1)] = joint;
  }
  BodyPart thumbMetacarpal =
      handCapsule(hand.joints[0], hand.joints[1], 1.35f * r, 1.2f * r, firstFingerJoint);
  thumbMetacarpal.skinBlend = 2.0f * kFingerSkinBlend * H;
  thumbMetacarpal.jointEnds = true;
  hand.parts.push_back(thumbMetacarpal);
  phalanx(hand.joints[1], hand.joints[2], 1.2f * r, 1.1f * r, firstFingerJoint + 1);
  phalanx(hand.joints[2], hand.joints[3], 1.1f * r, 1.0f * r, firstFingerJoint + 2);

  for (int i = 0; i < 4; ++i) {
    const size_t f = static_cast<size_t>(i);
    const float offset = (1.5f - static_cast<float>(i)) * spacing;
    const float angle = (1.5f - static_cast<float>(i)) * layout.spread * kRadiansPerDegree;
    const Vec3 dir = std::cos(angle) * along + std::sin(angle) * across;
    const Vec3 knuckle = wrist + (kPalmLength - kKnuckleBack[f]) * H * along + offset * across;
    const float length = kMiddleFingerLength * H * kFingerLengths[f];
    const int first = (i + 1) * kJointsPerFinger;
    hand.joints[static_cast<size_t>(first)] = knuckle;
    for (int k = 0; k < 3; ++k)
      hand.joints[static_cast<size_t>(first + k + 1)] =
          knuckle + kPhalanxEnds[static_cast<size_t>(k)] * length * dir;
    BodyPart metacarpal =
        handCapsule(wrist + kMetacarpalStart * H * along + kMetacarpalConverge * offset * across,
                    knuckle - kMetacarpalShort * r * dir, 1.15f * r, 1.1f * r, handJoint);
    metacarpal.flatAxis = palmNormal;
    metacarpal.flatten = 0.8f;
    hand.parts.push_back(metacarpal);
    for (int k = 0; k < 3; ++k) {
      phalanx(hand.joints[static_cast<size_t>(first + k)], hand.joints[static_cast<size_t>(first + k + 1)],
              (1.0f - 0.06f * static_cast<float>(k)) * r, (0.94f - 0.06f * static_cast<float>(k)) * r,
              firstFingerJoint + first + k);
    }
  }
  return hand;
}

}  // namespace rigforge
