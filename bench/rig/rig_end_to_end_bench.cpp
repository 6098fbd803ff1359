// The whole rig of a mesh, as `rigforge rig` runs it (rigCharacter: gather, mesh preparation, skeleton fit,
// heat weights, transfer back to every original vertex), single thread, on a ~50k-vertex synthetic humanoid,
// the same with scan damage (holes, loose pieces, duplicated vertices, fins), Assimp's BLEND/HUMAN.blend and
// ~550k-triangle scans, damaged or with noise only (analysed on their decimated copies). Targets:
// 50k vertices ≤ 3 s, 500k triangles ≤ 30 s within 4 GB. Counters: the stage split in seconds (prep_s =
// everything but fit and weights: gather, weld, components, frame, decimation, transfer back), the peak
// resident memory of the process during the rig (input included), and CPU time over wall time (1.0 = one
// thread busy).
#include <benchmark/benchmark.h>

#include <chrono>
#include <map>

#include "rig_bench_cases.hpp"

namespace rigforge::bench {
namespace {

const Character& rigCaseInput(RigCase which) {
  static std::map<RigCase, Character> cache;
  auto found = cache.find(which);
  if (found != cache.end()) return found->second;
  Result<Character> made = makeRigCase(which, RIGFORGE_MODELS_DIR);
  return cache.emplace(which, made ? std::move(*made) : Character{}).first->second;
}

void BM_RigEndToEnd(benchmark::State& state) {
  const RigCase which = static_cast<RigCase>(state.range(0));
  state.SetLabel(rigCaseName(which));
  const Character& input = rigCaseInput(which);
  if (input.meshes.empty()) {
    state.SkipWithError("could not build or load the input");
    return;
  }
  int vertices = 0;
  int triangles = 0;
  for (const Mesh& mesh : input.meshes) {
    vertices += mesh.vertexCount();
    triangles += mesh.triangleCount();
  }
  RigStageSeconds stages;
  double total = 0.0;
  double cpu = 0.0;
  double peak = 0.0;
  int analysisVertices = 0;
  int fallbacks = 0;
  for (auto _ : state) {
    resetPeakResident();
    StageTimedRigger rigger;
    const double cpuStart = processCpuSeconds();
    const auto start = std::chrono::steady_clock::now();
    Result<CharacterRig> rigged = rigCharacter(input, rigger);
    total += std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    cpu += processCpuSeconds() - cpuStart;
    peak = std::max(peak, peakResidentMiB());
    if (!rigged) {
      state.SkipWithError(rigged.error().toString().c_str());
      return;
    }
    benchmark::DoNotOptimize(rigged->character.meshes.data());
    stages.fit += rigger.seconds().fit;
    stages.weights += rigger.seconds().weights;
    stages.fitCpu += rigger.seconds().fitCpu;
    stages.weightsCpu += rigger.seconds().weightsCpu;
    analysisVertices = rigger.analysisVertices();
    fallbacks = rigger.fallbacks();
  }
  const double runs = static_cast<double>(state.iterations());
  state.counters["vertices"] = vertices;
  state.counters["triangles"] = triangles;
  state.counters["analysis_vertices"] = analysisVertices;
  state.counters["prep_s"] = (total - stages.fit - stages.weights) / runs;
  state.counters["fit_s"] = stages.fit / runs;
  state.counters["weights_s"] = stages.weights / runs;
  state.counters["fit_cpu_s"] = stages.fitCpu / runs;
  state.counters["weights_cpu_s"] = stages.weightsCpu / runs;
  state.counters["peak_MiB"] = peak;
  state.counters["maxrss_MiB"] = lifetimeMaxRssMiB();
  state.counters["cpu_per_wall"] = total > 0.0 ? cpu / total : 0.0;
  state.counters["fallbacks"] = fallbacks;
}
BENCHMARK(BM_RigEndToEnd)
    ->ArgName("case")
    ->Arg(static_cast<int>(RigCase::kHumanoid50k))
    ->Arg(static_cast<int>(RigCase::kDamaged50k))
    ->Arg(static_cast<int>(RigCase::kHumanBlend))
    ->Unit(benchmark::kMillisecond)
    ->Iterations(3);
BENCHMARK(BM_RigEndToEnd)
    ->ArgName("case")
    ->Arg(static_cast<int>(RigCase::kScan500k))
    ->Arg(static_cast<int>(RigCase::kCleanScan500k))
    ->Unit(benchmark::kMillisecond)
    ->Iterations(1);

}  // namespace
}  // namespace rigforge::bench

BENCHMARK_MAIN();
