#pragma once

#include <memory>
#include <span>
#include <vector>

#include "rigforge/armature/limb_label.hpp"
#include "rigforge/core/result.hpp"
#include "rigforge/core/skeleton.hpp"
#include "rigforge/ik/chain_solver.hpp"
#include "rigforge/retarget/retarget_options.hpp"

namespace rigforge {

// The solver a chain gets: its kind's entry in options.byKind when that sets one, else options.solver when
// set; otherwise the analytic two-bone solver for an arm or a leg of exactly three joints, options.otherSolver
// for everything else.
SolverKind cleanupSolverKind(LimbKind kind, int jointCount, const IkCleanupOptions& options);

// Step 5: the IK cleanup of a set of target chains, one bound solver each. `bind` allocates (solvers,
// scratch); `solve` runs every frame without allocating. A solve starts from the pose it is given (the
// imitated pose), optionally plus the chain's previous correction (warm start), moves the chain towards the
// goal, and can give the effector back the model rotation it had before the solve.
class IkCleanup {
 public:
  struct ChainSpec {
    std::vector<int> joints;  // target skeleton joints, root → effector
    LimbKind kind = LimbKind::kOther;
  };

  Status bind(const Skeleton& target, std::span<const ChainSpec> chains, const IkCleanupOptions& options);

  int chainCount() const { return static_cast<int>(chains_.size()); }
  const std::vector<int>& joints(int chain) const { return chains_[static_cast<size_t>(chain)].joints; }
  SolverKind solverKind(int chain) const { return chains_[static_cast<size_t>(chain)].solver->kind(); }

  // Solves chain `chain` in `pose` (local transforms) towards `goal` (model space, metres). `parentModel` is
  // the model rotation of the chain root's parent this frame (for the effector orientation). Never leaves
  // NaN in the pose: a failed solve leaves the chain as imitated.
  SolveResult solve(int chain, Pose& pose, const Vec3& goal, const Quat& parentModel);
  // Forgets the warm-start corrections (start of a clip).
  void reset();

 private:
  struct Chain {
    std::vector<int> joints;
    std::unique_ptr<ChainSolver> solver;
    std::vector<Quat> correction;  // per chain joint: solved · imitated⁻¹ (local), previous frame
    std::vector<Quat> imitated;    // scratch per chain joint
  };
  std::vector<Chain> chains_;
  IkCleanupOptions options_;
};

}  // namespace rigforge
