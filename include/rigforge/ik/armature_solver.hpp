#pragma once

#include <memory>
#include <span>

#include "rigforge/core/result.hpp"
#include "rigforge/core/skeleton.hpp"
#include "rigforge/ik/ik_armature.hpp"
#include "rigforge/ik/ik_target.hpp"
#include "rigforge/ik/solve_types.hpp"

namespace rigforge {

// What one armature solve achieved as a whole; the per-chain SolveResults go to the caller's span.
struct ArmatureSolveSummary {
  int iterations = 0;             // passes (kSequential, kPriority) or iterations (kMultiFabrik, kJacobian)
  double maxPositionError = 0.0;  // worst effector position error over the chains with weight > 0, metres
  double maxOrientationError = 0.0;  // worst orientation error over those chains, radians
  bool converged = false;            // every chain with weight > 0 within its tolerances
};

// Solves every chain of an IkArmature at once in the armature's mode. `bind` allocates everything (per-chain
// solvers, the joint tree, Jacobian matrices); `solve` then runs without allocating, is deterministic, never
// writes NaN, and leaves the pose untouched on an error. Chains of weight 0 are carried along, not solved.
// The reference pose of the null-space task (kJacobian with nullSpaceGain > 0) is the skeleton's rest pose
// unless `setReferencePose` gives another.
class ArmatureSolver {
 public:
  ArmatureSolver();
  ~ArmatureSolver();
  ArmatureSolver(ArmatureSolver&&) noexcept;
  ArmatureSolver& operator=(ArmatureSolver&&) noexcept;

  // Checks the armature (validateArmature) and prepares its mode; the armature is copied.
  Status bind(const Skeleton& skeleton, const IkArmature& armature);
  // The pose the null-space task pulls towards (one transform per skeleton joint). Needs bind first.
  Status setReferencePose(const Pose& reference);

  int chainCount() const;
  // Moves the armature's chains in `pose` towards `targets` (one per chain, in chain order) and writes one
  // SolveResult per chain into `results` (same size). Errors: not bound, wrong pose or span size, an
  // invalid target (naming the chain).
  Result<ArmatureSolveSummary> solve(Pose& pose, std::span<const IkTarget> targets,
                                     const SolveParameters& parameters, std::span<SolveResult> results);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace rigforge
