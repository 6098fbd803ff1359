// Google Benchmark form of `rigforge bench-ik`: one benchmark per (solver, set, chain length), each
// iteration one solve over the same seeded chains and targets as the comparison; the counters give the
// success rate and mean iterations measured on the first pass. Figures: docs/PERFORMANCE.md.
#include <benchmark/benchmark.h>

#include <string>

#include "rigforge/eval/ik_comparison.hpp"

namespace rigforge {
namespace {

constexpr int kCases = 100;

void runSolver(benchmark::State& state, SolverKind kind, IkTargetSet set, int joints) {
  const IkBenchChain chain = makeBenchChain(joints, 2024u + static_cast<unsigned>(joints));
  const std::vector<IkBenchCase> cases =
      makeBenchCases(chain, set, kCases, 2024u * 31u + static_cast<unsigned>(joints));
  IkMeasureOptions options;
  options.repetitions = 1;
  double success = 0.0;
  double iterations = 0.0;
  for (auto _ : state) {
    Result<IkSolverStats> stats = measureSolver(kind, chain, set, cases, options);
    if (!stats) {
      state.SkipWithError(stats.error().message.c_str());
      return;
    }
    success = stats->successRate;
    iterations = stats->meanIterations;
    benchmark::DoNotOptimize(stats->meanError);
  }
  // Each benchmark iteration solves every case twice (one measured pass for the statistics, one timed).
  state.SetItemsProcessed(state.iterations() * 2 * kCases);
  state.counters["success"] = success;
  state.counters["iterations"] = iterations;
}

void runKdl(benchmark::State& state, KdlSolver solver, IkTargetSet set, int joints) {
  const IkBenchChain chain = makeBenchChain(joints, 2024u + static_cast<unsigned>(joints));
  const std::vector<IkBenchCase> cases =
      makeBenchCases(chain, set, kCases, 2024u * 31u + static_cast<unsigned>(joints));
  IkMeasureOptions options;
  options.repetitions = 1;
  double success = 0.0;
  for (auto _ : state) {
    Result<IkSolverStats> stats = measureKdl(solver, chain, set, cases, options);
    if (!stats) {
      state.SkipWithError(stats.error().message.c_str());
      return;
    }
    success = stats->successRate;
  }
  state.SetItemsProcessed(state.iterations() * 2 * kCases);
  state.counters["success"] = success;
}

const int kRegistered = [] {
  for (const IkTargetSet set : {IkTargetSet::kReachable, IkTargetSet::kUnreachable, IkTargetSet::kTracking}) {
    for (const int joints : {2, 3, 5, 10, 30}) {
      const std::string suffix = std::string("/") + toString(set) + "/" + std::to_string(joints);
      for (const SolverKind kind : allSolverKinds()) {
        if (kind == SolverKind::kTwoBone && joints != 3) continue;
        benchmark::RegisterBenchmark(("ik/" + std::string(toString(kind)) + suffix).c_str(), runSolver, kind,
                                     set, joints)
            ->Unit(benchmark::kMicrosecond);
      }
      benchmark::RegisterBenchmark(("ik/kdl-lma" + suffix).c_str(), runKdl, KdlSolver::kLma, set, joints)
          ->Unit(benchmark::kMicrosecond);
      benchmark::RegisterBenchmark(("ik/kdl-nr-jl" + suffix).c_str(), runKdl, KdlSolver::kNrJl, set, joints)
          ->Unit(benchmark::kMicrosecond);
    }
  }
  return 0;
}();

}  // namespace
}  // namespace rigforge

BENCHMARK_MAIN();
