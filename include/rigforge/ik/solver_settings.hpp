#pragma once

#include <span>
#include <string>
#include <string_view>

#include "rigforge/core/math.hpp"
#include "rigforge/core/result.hpp"
#include "rigforge/ik/solver_kind.hpp"

namespace rigforge {

// The tuning knobs of every solver in one struct, so a chain can switch solvers without losing its settings
// and files and the command line can set any of them by name (`--param damping=0.2`). Each solver reads only
// the fields of its own family; the defaults are the ones the benchmarks use.
struct SolverSettings {
  // Jacobian family
  double maxStepAngle = 0.3;          // largest joint rotation per iteration, radians (Buss's clamp)
  double singularValueCutoff = 1e-4;  // pseudo-inverse: singular values below this × the largest are dropped
  double damping = 0.05;              // damped least squares λ, metres
  bool adaptiveDamping = false;       // DLS: scale λ with the remaining error (small near the target)
  double sdlsMaxAngle = 0.785398;  // selectively damped: γ_max, the largest rotation per iteration, radians
  // CCD
  double ccdMaxAngle = 3.14159265;  // largest rotation of one joint per iteration, radians (damping)
  // Analytic two-bone
  Vec3 poleVector = Vec3::Zero();  // model-space point the middle joint bends towards; zero = keep the
                                   // current bend plane
  double softReach = 0.0;          // fraction of the full reach over which extension eases out, [0, 0.5)
  // Hybrid
  SolverKind hybridFirst = SolverKind::kFabrik;               // solver whose pose has weight 1 − blend
  SolverKind hybridSecond = SolverKind::kDampedLeastSquares;  // solver whose pose has weight blend
  double hybridBlend = 0.5;         // interpolation factor between the two poses, [0, 1]
  int hybridCleanupIterations = 3;  // iterations of the second solver after blending
};

// Name and one-line description of one settable parameter.
struct SolverParameterInfo {
  std::string_view name;
  std::string_view description;
};

// Every parameter `setSolverParameter` accepts, in a stable order.
std::span<const SolverParameterInfo> solverParameters();
// Sets a parameter by name from text ("0.2", "true", "1,2,3", "fabrik"). An unknown name or a value that does
// not parse or is out of range is a kUsage error naming the parameter and what was expected.
Status setSolverParameter(SolverSettings& settings, std::string_view name, std::string_view value);
// The parameter's current value as text that `setSolverParameter` reads back to the same value.
std::string getSolverParameter(const SolverSettings& settings, std::string_view name);

}  // namespace rigforge
