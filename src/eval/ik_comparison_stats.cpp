#include "ik_comparison_stats.hpp"

#include <algorithm>
#include <cmath>

namespace rigforge {

IkSolverStats summarize(const IkBenchChain& chain, IkTargetSet set, const std::vector<IkBenchCase>& cases,
                        const std::vector<IkSolveOutcome>& outcomes, double toleranceFraction) {
  IkSolverStats stats;
  stats.set = set;
  stats.joints = chain.skeleton.jointCount();
  stats.solves = static_cast<int>(outcomes.size());
  if (outcomes.empty()) return stats;
  const double tolerance = toleranceFraction * chain.reach;
  const Eigen::Vector3d root = chain.skeleton.restPose[0].translation.cast<double>();
  std::vector<int> iterations;
  std::vector<double> errors;
  int successes = 0;
  double errorSum = 0.0;
  for (size_t i = 0; i < outcomes.size(); ++i) {
    const Eigen::Vector3d target = cases[i].target.cast<double>();
    const double closest = std::max(0.0, (target - root).norm() - chain.reach);
    const double error = (outcomes[i].effector.cast<double>() - target).norm() - closest;
    if (std::isfinite(error) && error <= tolerance) ++successes;
    errors.push_back(std::isfinite(error) ? std::max(0.0, error) : chain.reach);
    errorSum += errors.back();
    iterations.push_back(outcomes[i].iterations);
  }
  std::sort(iterations.begin(), iterations.end());
  std::sort(errors.begin(), errors.end());
  double sum = 0.0;
  for (const int each : iterations) sum += each;
  // The 95th percentile by the nearest-rank rule (the same index for iterations and errors).
  const size_t p95 =
      std::min(iterations.size() - 1,
               static_cast<size_t>(std::ceil(0.95 * static_cast<double>(iterations.size()))) - 1);
  stats.successRate = static_cast<double>(successes) / static_cast<double>(outcomes.size());
  stats.meanIterations = sum / static_cast<double>(iterations.size());
  stats.p95Iterations = iterations[p95];
  stats.meanError = errorSum / static_cast<double>(outcomes.size());
  stats.medianError = errors[errors.size() / 2];
  stats.p95Error = errors[p95];
  stats.maxError = errors.back();
  return stats;
}

}  // namespace rigforge
