#pragma once

#include <memory>
#include <span>

#include "rigforge/core/result.hpp"
#include "rigforge/core/skeleton.hpp"
#include "rigforge/ik/ik_armature.hpp"
#include "rigforge/ik/ik_target.hpp"
#include "rigforge/ik/solve_types.hpp"

namespace rigforge {

// One way of moving all chains of an armature (the ArmatureSolver dispatches to one per ArmatureMode). The
// ArmatureSolver has already checked the inputs when `solve` runs; `solve` must not allocate, writes only
// the chain joints' local rotations of `pose` and returns the passes or iterations it ran (errors only for a
// chain solver that fails, which checked inputs should never cause).
class MultiModeSolver {
 public:
  virtual ~MultiModeSolver() = default;
  virtual Status bind(const Skeleton& skeleton, const IkArmature& armature) = 0;
  // The null-space reference (used by the Jacobian mode only); `reference` has one transform per joint.
  virtual void setReferencePose(const Pose& reference) { static_cast<void>(reference); }
  virtual Result<int> solve(Pose& pose, std::span<const IkTarget> targets,
                            const SolveParameters& parameters) = 0;
  // Iterations spent on chain `chain` in the last solve (the shared iteration count unless a mode solves
  // chains one by one).
  virtual int chainIterations(int chain, int sharedIterations) const {
    static_cast<void>(chain);
    return sharedIterations;
  }
};

std::unique_ptr<MultiModeSolver> createSequentialMode();  // kSequential and kPriority
std::unique_ptr<MultiModeSolver> createMultiFabrikMode();
std::unique_ptr<MultiModeSolver> createJacobianMode();

}  // namespace rigforge
