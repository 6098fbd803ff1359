#pragma once

#include <array>
#include <string>
#include <vector>

#include "rigforge/core/math.hpp"
#include "rigforge/core/result.hpp"
#include "solid_field.hpp"

namespace rigforge {

// A polyline through the body along its medial axis, with cumulative arc length, from an extremity inwards.
struct MedialPath {
  std::vector<Vec3> points;      // model space, metres, from the outer end inwards
  std::vector<float> arcLength;  // metres from points.front(), same size
  float length() const { return arcLength.empty() ? 0.0f : arcLength.back(); }
  // The point at arc length `s` metres from the outer end (clamped to the path), linearly interpolated.
  Vec3 at(float s) const;
  // The arc length of the path point nearest to `point`.
  float arcOfNearest(const Vec3& point) const;
};

// The curve skeleton of an upright humanoid found in its solid field: the five extremities (head top, hand
// tips, toe tips) and medial paths from each towards the trunk, ending where they join the rest of the body:
// the legs at the pelvis, the arms where each arm path meets the head's path, and the trunk from the head
// top down through the torso's deepest point to the pelvis. Left is +X, the body faces +Z, +Y
// is up.
struct HumanoidLandmarks {
  enum Path { kTrunk, kLeftArm, kRightArm, kLeftLeg, kRightLeg, kPathCount };
  std::array<MedialPath, kPathCount> paths;
  Vec3 seed = Vec3::Zero();    // deepest point of the torso, where the paths start, model space
  Vec3 crotch = Vec3::Zero();  // highest point between the legs where they are apart, model space
  Vec3 pelvis = Vec3::Zero();  // bottom of the trunk path: the leg paths' merge or above the crotch
  float floorY = 0.0f;         // lowest solid point, metres
  float topY = 0.0f;           // highest solid point, metres
  float height() const { return topY - floorY; }
  std::vector<std::string> notes;  // what was found, in sentences
};

// Finds the landmarks. Errors: no solid volume, fewer than five extremities, extremities that do not form a
// humanoid (no two low feet, no centred head), each with the positions found.
Result<HumanoidLandmarks> findHumanoidLandmarks(const SolidField& field);

}  // namespace rigforge
