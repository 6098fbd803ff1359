#pragma once

#include <vector>

#include "rigforge/eval/ik_comparison.hpp"

namespace rigforge {

// One finished solve of a comparison run, as every solver (ours or KDL) reports it.
struct IkSolveOutcome {
  int iterations = 0;
  Vec3 effector = Vec3::Zero();  // final effector position, model space, metres
};

// Success rate, iterations and errors of `outcomes` against `cases` (one each) for a chain of reach
// `chain.reach`; the timing fields are left for the caller.
IkSolverStats summarize(const IkBenchChain& chain, IkTargetSet set, const std::vector<IkBenchCase>& cases,
                        const std::vector<IkSolveOutcome>& outcomes, double toleranceFraction);

}  // namespace rigforge
