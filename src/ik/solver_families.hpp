#pragma once

#include <memory>

#include "rigforge/ik/chain_solver.hpp"
#include "rigforge/ik/solver_kind.hpp"
#include "rigforge/ik/solver_settings.hpp"

namespace rigforge {

// Factories of the solver families (one source file each; `createSolver` dispatches to them). A kind outside
// the family gives nullptr (the factories that take one).
std::unique_ptr<ChainSolver> createJacobianSolver(SolverKind kind, const SolverSettings& settings);
std::unique_ptr<ChainSolver> createCcdSolver(SolverKind kind, const SolverSettings& settings);
std::unique_ptr<ChainSolver> createFabrikSolver(const SolverSettings& settings);
std::unique_ptr<ChainSolver> createTwoBoneSolver(const SolverSettings& settings);
std::unique_ptr<ChainSolver> createHybridSolver(const SolverSettings& settings);

}  // namespace rigforge
