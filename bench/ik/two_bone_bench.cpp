// The analytic two-bone solver on a leg under two ancestor joints (load, solve, store and measure per call),
// 256 seeded targets in turn, with and without a pole vector and soft reach. Single thread.
#include <benchmark/benchmark.h>

#include <random>

#include "fabrik_bench_cases.hpp"

namespace rigforge {
namespace {

void runTwoBone(benchmark::State& state, const SolverSettings& settings) {
  const Skeleton skeleton = testing::makeChainSkeleton(3, 0.4f, 5, 2);
  const IkChain chain = testing::chainOf(skeleton);
  Pose pose = testing::bentPose(skeleton, 6);
  std::vector<IkTarget> targets;
  for (unsigned t = 0; t < 256; ++t)
    targets.push_back(testing::reachableTarget(skeleton, chain, 50u + t, 2.0f));
  std::unique_ptr<ChainSolver> solver = createSolver(SolverKind::kTwoBone, settings);
  if (!solver->bind(skeleton, chain).ok()) state.SkipWithError("bind failed");
  SolveParameters parameters;
  parameters.tolerance = 1e-5;
  size_t next = 0;
  long solves = 0, met = 0;
  for (auto _ : state) {
    const Result<SolveResult> result = solver->solve(pose, targets[next], parameters);
    next = (next + 1) % targets.size();
    ++solves;
    met += result.ok() && result->converged ? 1 : 0;
    benchmark::DoNotOptimize(pose.local.data());
  }
  state.counters["success"] = static_cast<double>(met) / std::max(1L, solves);
}

void BM_TwoBone(benchmark::State& state) { runTwoBone(state, {}); }
BENCHMARK(BM_TwoBone);

void BM_TwoBonePoleSoft(benchmark::State& state) {
  SolverSettings settings;
  settings.poleVector = Vec3(0.0f, 1.0f, 2.0f);
  settings.softReach = 0.05;
  runTwoBone(state, settings);
}
BENCHMARK(BM_TwoBonePoleSoft);

}  // namespace
}  // namespace rigforge

BENCHMARK_MAIN();
