#pragma once

#include <optional>
#include <span>
#include <string_view>

namespace rigforge {

// Which IK method solves a chain. Every kind is created by `createSolver` (chain_solver.hpp) and selected by
// name on the command line and in armature files.
enum class SolverKind {
  kJacobianTranspose,   // Jacobian transpose with an error-based step and Buss's per-step angle clamp
  kPseudoInverse,       // Jacobian pseudo-inverse through an SVD with a singular-value cut-off
  kDampedLeastSquares,  // damped least squares (fixed or adaptive damping)
  kSelectivelyDamped,   // selectively damped least squares (Buss & Kim 2005)
  kCcdBackward,         // cyclic coordinate descent from the effector towards the root
  kCcdForward,          // cyclic coordinate descent from the root towards the effector
  kFabrik,              // forward and backward reaching (Aristidou & Lasenby 2011)
  kTwoBone,             // analytic two-bone solution by the law of cosines
  kHybrid,              // two solvers blended by a factor, then a short clean-up
};

// The name used in files and on the command line: "jacobian-transpose", "pseudo-inverse", "dls", "sdls",
// "ccd-backward", "ccd-forward", "fabrik", "two-bone", "hybrid".
const char* toString(SolverKind kind);
// Parses a name given by `toString` (also accepts "ccd" for backward CCD); nullopt when unknown.
std::optional<SolverKind> parseSolverKind(std::string_view name);
// Every kind, in declaration order.
std::span<const SolverKind> allSolverKinds();

}  // namespace rigforge
