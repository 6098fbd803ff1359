#include "rigforge/ik/chain_solver.hpp"
#include "solver_families.hpp"

namespace rigforge {

std::unique_ptr<ChainSolver> createSolver(SolverKind kind, const SolverSettings& settings) {
  switch (kind) {
    case SolverKind::kJacobianTranspose:
    case SolverKind::kPseudoInverse:
    case SolverKind::kDampedLeastSquares:
    case SolverKind::kSelectivelyDamped:
      return createJacobianSolver(kind, settings);
    case SolverKind::kCcdBackward:
    case SolverKind::kCcdForward:
      return createCcdSolver(kind, settings);
    case SolverKind::kFabrik:
      return createFabrikSolver(settings);
    case SolverKind::kTwoBone:
      return createTwoBoneSolver(settings);
    case SolverKind::kHybrid:
      return createHybridSolver(settings);
  }
  return nullptr;
}

}  // namespace rigforge
