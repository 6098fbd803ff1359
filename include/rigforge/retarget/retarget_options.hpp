#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "rigforge/armature/limb_label.hpp"
#include "rigforge/ik/solve_types.hpp"
#include "rigforge/ik/solver_kind.hpp"
#include "rigforge/ik/solver_settings.hpp"

namespace rigforge {

// How a target joint of a matched chain picks the source joint(s) whose motion it imitates (thesis
// Algorithm 3.20's joint-indexing function). Within a chain, key joints (the hip/knee/ankle and
// shoulder/elbow/wrist triples found on both sides) are anchors when `RetargetOptions::keyJointAnchors` is
// set; the function maps the joints between two anchors.
enum class JointIndexing {
  kByIndex,    // proportional index: target joint i of n takes source joint round(i·(m−1)/(n−1))
  kArcLength,  // normalized arc length along the rest chain, interpolating between the two nearest sources
  kNearest,    // the source joint nearest in normalized body space (unit height, aligned frames)
};

// The names used on the command line: "index", "arc-length", "nearest".
const char* toString(JointIndexing indexing);
// Parses a name given by `toString`; nullopt when unknown.
std::optional<JointIndexing> parseJointIndexing(std::string_view name);

// Step 3: the root (pelvis) translation of the target.
struct RootMotionOptions {
  bool inPlace = false;    // keep the pelvis over its rest footprint: horizontal translation removed
  float rootScale = 1.0f;  // translation scale = lerp(1, hip-height ratio, rootScale): 0 copies the source's
                           // metres, 1 scales them by target/source hip height (Algorithm 3.21's rootScale)
};

// The solver and settings of the chains of one kind (the legs, the arms, the spine), over the cleanup's own.
struct ChainKindIk {
  LimbKind kind = LimbKind::kLeg;
  std::optional<SolverKind> solver;        // unset: the cleanup's choice for the chain
  std::optional<SolverSettings> settings;  // unset: IkCleanupOptions::settings
};

// Step 5: IK cleanup per matched arm, leg and spine chain.
struct IkCleanupOptions {
  bool enabled = true;  // false: every chain keeps its imitated pose; the goals are still computed and
                        // reported, and the legs still put the body on the target's floor
  std::optional<SolverKind> solver;  // one solver for every chain; unset: two-bone for arms and legs
                                     // with a two-bone core, `otherSolver` for the rest
  SolverKind otherSolver = SolverKind::kFabrik;  // spine and chains without a two-bone core
  SolverSettings settings;                       // settings passed to every solver
  std::vector<ChainKindIk> byKind;      // per chain kind, over `solver`, `otherSolver` and `settings`
  SolveParameters parameters;           // stopping rules of every solve
  bool warmStart = true;                // start each frame from the imitated pose plus the previous frame's
                                        // IK correction
  bool spine = true;                    // also solve the spine chain (effector: the chest)
  bool keepEffectorOrientation = true;  // after a solve, give the effector (hand, ankle) back the world
                                        // orientation imitation gave it
};

// Step 6: foot contacts, detected on the source's ankles, pinned on the target's.
struct ContactOptions {
  bool enabled = true;        // pin the target's feet (contacts are detected and reported either way)
  float heightOn = 0.03f;     // contact starts below this height above the foot's floor level, × body height
  float heightOff = 0.05f;    // and ends above this one (hysteresis)
  float speedOn = 0.30f;      // contact starts below this ankle speed, body heights per second
  float speedOff = 0.50f;     // and ends above this one
  float minDuration = 0.05f;  // seconds: shorter contacts are dropped
  float blendTime = 0.06f;    // seconds of blending into and out of each pin
  bool clampToFloor = true;   // no hand or foot below the target's floor (its soles at rest)
  bool lowerToReach = true;   // lower the pelvis where a planted foot's pin is beyond the leg's reach (with
                              // mapFloor: a pure transfer keeps the source's heights)
  bool mapFloor = true;       // a skinned target: put the source's floor (its feet's lowest joints over the
                              // clip) on the target's (its soles at rest) and raise the body where it would
                              // go through it; false keeps the source's heights, scaled (pure transfer)
};

// Step 7: temporal filtering of the IK corrections.
struct SmoothingOptions {
  bool enabled = false;
  float sigma = 1.5f;  // Gaussian width in frames (window ±3 sigma), zero-phase
};

// Step 8: the baked clip.
struct BakeOptions {
  float fps = 0.0f;              // > 0: resample at this rate; 0: keys at the source's frame times
  std::string clipName;          // empty: the source clip's name
  bool keepTargetClips = false;  // keep the target's own clips beside the new one
  bool recordPoses = false;  // also keep every frame's local poses in the record (imitatedLocal, finalLocal)
};

// Every choice of the retargeting pipeline, one struct per step, defaults suited to humanoids.
struct RetargetOptions {
  bool alignBodyFrames = true;  // step 1: rotate the source's body frame (up, facing) onto the target's
  bool restAlignment = true;    // step 1: per-joint rotation from target to source rest bone directions
  JointIndexing indexing = JointIndexing::kArcLength;  // step 2
  bool keyJointAnchors = true;  // step 2: map hip/knee/ankle and shoulder/elbow/wrist onto each other
  RootMotionOptions root;       // step 3
  float limbScale = 1.0f;       // step 4: effector scale lerp(1, target/source chain length, limbScale)
  // Step 4 per chain: the limbScale of the target chains with a label ({arm.L, 0.5}), over `limbScale`.
  std::vector<std::pair<LimbLabel, float>> limbScaleByLabel;
  IkCleanupOptions ik;         // step 5
  ContactOptions contacts;     // step 6
  SmoothingOptions smoothing;  // step 7
  BakeOptions bake;            // step 8

  // The limb scale of a target chain labelled `label`: its entry in limbScaleByLabel, else limbScale.
  float limbScaleOf(LimbLabel label) const;
};

}  // namespace rigforge
