// How the whole rig (rigCharacter with the native rigger, bone heat weights) grows with the mesh: one clean
// synthetic A-pose humanoid meshed at 2, 1.2 and 0.8 cm, and the 1.2 cm one subdivided once, twice and three
// times (about 12k to 2.3M triangles; subdivision keeps the shape, so the fit sees the same body). Counters:
// triangles, the process's peak resident memory during the rig, MiB. scripts/plot-growth.py plots the JSON.
#include <benchmark/benchmark.h>

#include <chrono>
#include <map>

#include "rig_bench_cases.hpp"
#include "rigforge/rig/native_rigger.hpp"

namespace rigforge::bench {
namespace {

// Argument: centimetres × 10 of the voxel size, and subdivisions × 1000 (1012 = 1.2 cm subdivided once).
const Character& growthInput(int code) {
  static std::map<int, Character> cache;
  auto found = cache.find(code);
  if (found != cache.end()) return found->second;
  SyntheticHumanoidParams params = aPose();
  params.voxelSize = 0.001f * static_cast<float>(code % 1000);
  Result<SyntheticHumanoid> body = generateHumanoid(params);
  Character input;
  if (body) {
    ScanDamage damage;
    damage.subdivisions = code / 1000;
    input = characterOfPrimitive(damage.subdivisions > 0 ? applyScanDamage(body->mesh, damage) : body->mesh,
                                 "growth");
  }
  return cache.emplace(code, std::move(input)).first->second;
}

void BM_RigGrowth(benchmark::State& state) {
  const Character& input = growthInput(static_cast<int>(state.range(0)));
  if (input.meshes.empty()) {
    state.SkipWithError("could not build the input");
    return;
  }
  double peak = 0.0;
  for (auto _ : state) {
    resetPeakResident();
    NativeHumanoidRigger rigger;
    Result<CharacterRig> rigged = rigCharacter(input, rigger);
    peak = std::max(peak, peakResidentMiB());
    if (!rigged) {
      state.SkipWithError(rigged.error().toString().c_str());
      return;
    }
    benchmark::DoNotOptimize(rigged->character.meshes.data());
  }
  state.counters["triangles"] = input.meshes.front().triangleCount();
  state.counters["peak_MiB"] = peak;
}
BENCHMARK(BM_RigGrowth)
    ->ArgName("mesh")
    ->Arg(20)
    ->Arg(12)
    ->Arg(8)
    ->Arg(1012)
    ->Arg(2012)
    ->Arg(3012)
    ->Unit(benchmark::kMillisecond)
    ->Iterations(1);

}  // namespace
}  // namespace rigforge::bench

BENCHMARK_MAIN();
