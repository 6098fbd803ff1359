#include <algorithm>
#include <chrono>

#include "ik_comparison_stats.hpp"
#include "rigforge/eval/ik_comparison.hpp"
#include "rigforge/kinematics/forward_kinematics.hpp"

namespace rigforge {
namespace {

// Runs every case once (the tracking set warm-starts each solve from the previous result).
template <typename Solve>
void runCases(const std::vector<IkBenchCase>& cases, IkTargetSet set, Pose& pose, Solve&& solve) {
  for (size_t i = 0; i < cases.size(); ++i) {
    if (set != IkTargetSet::kTracking || i == 0) pose = cases[i].start;
    solve(i, pose);
  }
}

}  // namespace

Result<IkSolverStats> measureSolver(SolverKind kind, const IkBenchChain& chain, IkTargetSet set,
                                    const std::vector<IkBenchCase>& cases, const IkMeasureOptions& options) {
  std::unique_ptr<ChainSolver> solver = createSolver(kind);
  if (!solver) {
    return makeError(ErrorCode::kUnsupported, "expected an available solver, found none",
                     std::string(toString(kind)));
  }
  if (Status status = solver->bind(chain.skeleton, chain.chain); !status) return status.error();
  SolveParameters parameters;
  parameters.tolerance = options.toleranceFraction * chain.reach;
  parameters.maxIterations = options.maxIterations;

  std::vector<IkSolveOutcome> outcomes(cases.size());
  std::vector<IkTarget> targets(cases.size());
  for (size_t i = 0; i < cases.size(); ++i) targets[i].position = cases[i].target;
  Pose pose = cases.empty() ? Pose::rest(chain.skeleton) : cases.front().start;
  Status failure;
  runCases(cases, set, pose, [&](size_t i, Pose& current) {
    Result<SolveResult> result = solver->solve(current, targets[i], parameters);
    if (!result) {
      failure = result.error();
      return;
    }
    outcomes[i].iterations = result->iterations;
    outcomes[i].effector = computeJointPositions(chain.skeleton, current).back();
  });
  if (!failure) return failure.error();

  // The fastest repetition: on a shared machine the slower ones measure other processes too.
  double seconds = 0.0;
  for (int repetition = 0; repetition < std::max(1, options.repetitions); ++repetition) {
    const auto begin = std::chrono::steady_clock::now();
    runCases(cases, set, pose, [&](size_t i, Pose& current) {
      static_cast<void>(solver->solve(current, targets[i], parameters));
    });
    const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - begin).count();
    seconds = repetition == 0 ? elapsed : std::min(seconds, elapsed);
  }

  IkSolverStats stats = summarize(chain, set, cases, outcomes, options.toleranceFraction);
  stats.solver = std::string(toString(kind));
  const double solves = static_cast<double>(cases.size());
  stats.microsecondsPerSolve = solves > 0 ? 1e6 * seconds / solves : 0.0;
  return stats;
}

}  // namespace rigforge
