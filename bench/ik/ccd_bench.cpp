// CCD (backward and forward) on a 10-joint chain: cold starts from a bent pose on seeded reachable targets,
// and tracking with a warm start. Tolerance 1e-3 × reach, 50 iterations at most, single thread.
#include <benchmark/benchmark.h>

#include "fabrik_bench_cases.hpp"

namespace rigforge {
namespace {

void BM_CcdBackwardCold10(benchmark::State& state) {
  bench::runCold(state, SolverKind::kCcdBackward, {}, 10);
}
BENCHMARK(BM_CcdBackwardCold10);

void BM_CcdForwardCold10(benchmark::State& state) { bench::runCold(state, SolverKind::kCcdForward, {}, 10); }
BENCHMARK(BM_CcdForwardCold10);

void BM_CcdBackwardTracking10(benchmark::State& state) {
  bench::runTracking(state, SolverKind::kCcdBackward, {}, 10);
}
BENCHMARK(BM_CcdBackwardTracking10);

void BM_HybridFabrikCcdCold10(benchmark::State& state) {
  SolverSettings settings;
  settings.hybridFirst = SolverKind::kFabrik;
  settings.hybridSecond = SolverKind::kCcdBackward;
  bench::runCold(state, SolverKind::kHybrid, settings, 10);
}
BENCHMARK(BM_HybridFabrikCcdCold10);

}  // namespace
}  // namespace rigforge

BENCHMARK_MAIN();
