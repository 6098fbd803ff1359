#pragma once

#include <array>
#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "rigforge/core/humanoid_joint.hpp"
#include "rigforge/core/math.hpp"

namespace rigforge {

// The fingers of one fitted hand, found on the mesh's surface beyond the wrist: thumb, index, middle, ring
// and pinky, each three joints from the palm out and an end inside the tip (humanoid_joint.hpp's order), or
// none when the hand has no five separate fingers (a mitten, a fist, fingers the mesh fuses), and what was
// found, one sentence.
struct HandFingersFit {
  std::vector<std::array<Vec3, kJointsPerFinger>> fingers;           // model space, metres; empty or five
  std::vector<std::array<std::string, kJointsPerFinger>> foundFrom;  // per joint of `fingers`: from what
  std::string note;
};

// Finds the fingers of the hand whose wrist joint is `wrist` and whose farthest point from the torso is
// `extremity` (model space, metres) on the mesh `positions` / `indices` (3 × #T). The surface beyond the
// wrist is measured by its geodesic distance from the wrist's cross-section; sweeping that distance down
// from the tips, a finger is a piece of surface that stays apart from the rest over at least 15 % of the
// hand's length (so bumps of a mitten's tips are not fingers). The thumb is the finger that points furthest
// from the others' direction, and the others are ordered across the palm away from it. Each finger's joints
// lie on the line through its cross-sections' centres: the knuckle behind the web, the other joints at
// anatomical shares of the knuckle-to-tip length (straight fingers).
HandFingersFit fitHandFingers(std::span<const Vec3> positions, std::span<const std::uint32_t> indices,
                              const Vec3& wrist, const Vec3& extremity, float height);

}  // namespace rigforge
