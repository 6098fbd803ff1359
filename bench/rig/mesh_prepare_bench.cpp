// Mesh preparation (weld, clean, components, decimation above 200k triangles, body frame), single thread, on
// a synthetic humanoid of about 50k vertices and on a 500k-triangle scan-like copy (subdivided, noisy, 30%
// of faces with split vertices), with the main stages timed alone. Each run reports the peak resident memory
// of the process while preparing (VmHWM after resetting it through /proc/self/clear_refs), input included.
#include <benchmark/benchmark.h>

#include <fstream>
#include <string>

#include "rigforge/rig/body_frame.hpp"
#include "rigforge/rig/decimation.hpp"
#include "rigforge/rig/mesh_prepare.hpp"
#include "rigforge/rig/synthetic_damage.hpp"
#include "rigforge/rig/synthetic_humanoid.hpp"
#include "rigforge/rig/weld.hpp"

namespace rigforge {
namespace {

Primitive makeMesh(bool large) {
  SyntheticHumanoidParams params = tPose();
  params.voxelSize = large ? 0.012f : 0.0068f;
  Primitive mesh = generateHumanoid(params)->mesh;
  if (large) {
    ScanDamage damage;
    damage.subdivisions = 2;
    damage.noiseSigma = 0.0005f;
    damage.duplicateFraction = 0.3f;
    mesh = applyScanDamage(mesh, damage);
  }
  return mesh;
}

const Primitive& mesh(bool large) {
  static const Primitive small = makeMesh(false);
  static const Primitive big = makeMesh(true);
  return large ? big : small;
}

void resetPeakMemory() { std::ofstream("/proc/self/clear_refs") << "5"; }

double peakMemoryMiB() {
  std::ifstream status("/proc/self/status");
  std::string line;
  while (std::getline(status, line)) {
    if (line.rfind("VmHWM:", 0) == 0) return std::stod(line.substr(6)) / 1024.0;
  }
  return 0.0;
}

void BM_PrepareMesh(benchmark::State& state) {
  const Primitive& m = mesh(state.range(0) != 0);
  double peak = 0.0;
  for (auto _ : state) {
    resetPeakMemory();
    Result<PreparedMesh> prepared = prepareMesh(m.positions, m.indices);
    benchmark::DoNotOptimize(prepared);
    peak = std::max(peak, peakMemoryMiB());
    if (!prepared.ok()) state.SkipWithError(prepared.error().toString().c_str());
  }
  state.counters["vertices"] = m.vertexCount();
  state.counters["triangles"] = m.triangleCount();
  state.counters["peak_MiB"] = peak;
}
BENCHMARK(BM_PrepareMesh)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond)->Iterations(3);

void BM_Weld(benchmark::State& state) {
  const Primitive& m = mesh(state.range(0) != 0);
  for (auto _ : state) benchmark::DoNotOptimize(weldVertices(m.positions));
  state.counters["vertices"] = m.vertexCount();
}
BENCHMARK(BM_Weld)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);

void BM_Decimate500k(benchmark::State& state) {
  const Primitive& m = mesh(true);
  const WeldResult welded = *weldVertices(m.positions);
  std::vector<std::uint32_t> indices;
  for (std::uint32_t v : m.indices) indices.push_back(welded.map.originalToWelded[v]);
  for (auto _ : state) benchmark::DoNotOptimize(decimateMesh(welded.positions, indices));
}
BENCHMARK(BM_Decimate500k)->Unit(benchmark::kMillisecond)->Iterations(3);

void BM_BodyFrame50k(benchmark::State& state) {
  const Primitive& m = mesh(false);
  for (auto _ : state) benchmark::DoNotOptimize(detectMeshBodyFrame(m.positions, m.indices));
}
BENCHMARK(BM_BodyFrame50k)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace rigforge

BENCHMARK_MAIN();
