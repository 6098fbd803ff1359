#pragma once

#include <gtest/gtest.h>

#include <limits>
#include <string>

#include "ccd_fabrik_checks.hpp"

// The IK robustness list as one parameterised suite (its tests are in heuristic_robustness_test.cpp):
// each heuristic solver's test file instantiates it with its kind, settings and the chain length it solves
// (three joints for the two-bone solver).
namespace rigforge::testing {

struct RobustnessCase {
  std::string name;
  SolverKind kind;
  SolverSettings settings;
  int joints;  // chain length to test on, ≥ 3
};

inline void PrintTo(const RobustnessCase& value, std::ostream* out) { *out << value.name; }

// A target well inside the reach (0.7 × reach, seeded direction): reachable by every chain of the suite,
// away from the slow near-straight regime of the iterative solvers.
inline IkTarget insideTarget(const BoundSolver& bound, unsigned seed) {
  return targetAtDistance(rootOf(bound, bound.start), reachOf(bound, bound.start), 0.7f, seed);
}

// Tolerance 1e-3 × reach, the success criterion.
inline SolveParameters relativeTolerance(const BoundSolver& bound) {
  SolveParameters parameters;
  parameters.tolerance = 1e-3 * reachOf(bound, bound.start);
  return parameters;
}

inline std::string robustnessName(const ::testing::TestParamInfo<RobustnessCase>& info) {
  return info.param.name;
}

class HeuristicRobustness : public ::testing::TestWithParam<RobustnessCase> {
 protected:
  BoundSolver bind(unsigned seed = 3, Vec3 scale = Vec3::Ones()) const {
    return bindChain(GetParam().kind, GetParam().joints, seed, GetParam().settings, 0.1f, scale);
  }
};

}  // namespace rigforge::testing
