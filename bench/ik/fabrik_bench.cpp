// FABRIK on a 10-joint chain: cold starts from a bent pose on seeded reachable targets, and tracking (warm
// start from the previous frame's solution, the target moving a little each frame). Tolerance 1e-3 × reach,
// 50 iterations at most, single thread.
#include <benchmark/benchmark.h>

#include "fabrik_bench_cases.hpp"

namespace rigforge {
namespace {

void BM_FabrikCold10(benchmark::State& state) { bench::runCold(state, SolverKind::kFabrik, {}, 10); }
BENCHMARK(BM_FabrikCold10);

void BM_FabrikCold30(benchmark::State& state) { bench::runCold(state, SolverKind::kFabrik, {}, 30); }
BENCHMARK(BM_FabrikCold30);

void BM_FabrikTracking10(benchmark::State& state) { bench::runTracking(state, SolverKind::kFabrik, {}, 10); }
BENCHMARK(BM_FabrikTracking10);

}  // namespace
}  // namespace rigforge

BENCHMARK_MAIN();
