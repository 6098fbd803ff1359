#pragma once

#include <memory>

#include "rigforge/core/result.hpp"
#include "rigforge/core/skeleton.hpp"
#include "rigforge/ik/ik_chain.hpp"
#include "rigforge/ik/ik_target.hpp"
#include "rigforge/ik/solve_types.hpp"
#include "rigforge/ik/solver_kind.hpp"
#include "rigforge/ik/solver_settings.hpp"

namespace rigforge {

// The one interface every IK method implements, so callers pick a solver per chain and swap it freely.
// `bind` prepares a solver for one chain of one skeleton (it may allocate); `solve` then moves that chain's
// joints in a Pose towards a target as often as needed without allocating. A solve is deterministic (same
// inputs, same output), never writes NaN, honours the chain's constraints to within 1e-4 rad, and on an
// error leaves the pose untouched. Unreachable targets give the chain stretched straight towards the target.
class ChainSolver {
 public:
  virtual ~ChainSolver() = default;
  virtual SolverKind kind() const = 0;
  // Prepares for `chain` on `skeleton`; rejects an invalid chain (validateChain) or one the method cannot
  // solve (the two-bone solver needs exactly three joints).
  virtual Status bind(const Skeleton& skeleton, const IkChain& chain) = 0;
  // Moves the bound chain of `pose` (local transforms, one per skeleton joint) towards `target`. Errors: not
  // bound, wrong pose size, invalid target (NaN/Inf).
  virtual Result<SolveResult> solve(Pose& pose, const IkTarget& target,
                                    const SolveParameters& parameters) = 0;
};

// A solver of `kind` with `settings` (copied).
std::unique_ptr<ChainSolver> createSolver(SolverKind kind, const SolverSettings& settings = {});

}  // namespace rigforge
