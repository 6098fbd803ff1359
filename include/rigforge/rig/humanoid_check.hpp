#pragma once

#include <cstdint>
#include <memory>
#include <span>
#include <string>
#include <vector>

#include "rigforge/core/math.hpp"
#include "rigforge/core/result.hpp"

namespace rigforge {

// Below this humanoid confidence the native rigger refuses a mesh (unless forced).
inline constexpr float kHumanoidThreshold = 0.5f;

// One cue of the humanoid check, scored in [0, 1] (1: as on a human body), with what was measured.
struct HumanoidCue {
  std::string name;    // "limbs", "head", "proportions", "symmetry", "one body", "joints inside"
  float score = 0.0f;  // [0, 1]
  std::string found;   // what was measured, in words
};

// How much a mesh looks like a standing humanoid: the extremities of its solid (geodesic peaks from the
// deepest point that stand out by at least 8 % of the height) sorted into leg-like (tip in the lowest
// quarter), head-like (tip in the top quarter near the centre line) and arm-like (the others), the
// proportions of its bounding box, its left/right mirror symmetry, whether it is one piece (not several
// objects) and whether a fitted skeleton's bones lie inside it. `score` is the weighted geometric mean of the
// cues (limbs and head count twice).
struct HumanoidConfidence {
  float score = 0.0f;  // [0, 1]
  int legs = 0;        // leg-like extremities
  int arms = 0;        // arm-like extremities
  int heads = 0;       // head-like extremities
  std::vector<HumanoidCue> cues;

  // What was found against what a humanoid has, e.g. "8 leg-like extremities, 1 arm-like and no head".
  std::string found() const;
  // The score and every cue on one line, e.g. "0.97 (limbs 1.00, head 1.00, …)".
  std::string summary() const;
  // Why a mesh is refused: "expected a humanoid (one head, two arms, two legs), found …: humanoid
  // confidence 0.12 below 0.50 (limbs 0.02, …)".
  std::string refusal() const;
};

struct HumanoidCheckOptions {
  int resolution = 128;        // voxels along the longest side of the bounding box
  int closingRadius = 1;       // voxels: holes up to about twice this are closed
  float prominence = 0.08f;    // an extremity stands out by this fraction of the height
  int symmetrySamples = 4000;  // area-weighted surface samples for the mirror test
  std::uint32_t seed = 7;      // of those samples
};

struct SolidField;

// The humanoid check in two steps, so that a mesh can be refused before a skeleton is fitted to it: `build`
// judges the mesh alone (its solid, extremities, proportions, symmetry and pieces) in RigForge's frame
// (metres, +Y up, facing +Z, left +X); `withJoints` adds what a fitted skeleton (kHumanoidJointCount
// positions, same space) shows, on the solid `build` made. A fitted skeleton can only lower the head's cue
// and adds one more, so `bestWithJoints` bounds every score `withJoints` can give.
class HumanoidCheck {
 public:
  // Errors: no solid volume.
  static Result<HumanoidCheck> build(std::span<const Vec3> positions, std::span<const std::uint32_t> indices,
                                     const HumanoidCheckOptions& options = {});

  const HumanoidConfidence& meshOnly() const { return mesh_; }
  float bestWithJoints() const;
  HumanoidConfidence withJoints(std::span<const Vec3> joints) const;

 private:
  HumanoidConfidence mesh_;
  std::shared_ptr<const SolidField> field_;
  float height_ = 0.0f;  // of the main solid, metres
};

// Both steps at once: the mesh alone when `joints` is empty, else with them.
Result<HumanoidConfidence> assessHumanoid(std::span<const Vec3> positions,
                                          std::span<const std::uint32_t> indices,
                                          std::span<const Vec3> joints = {},
                                          const HumanoidCheckOptions& options = {});

}  // namespace rigforge
