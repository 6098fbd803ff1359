// Triangle picking on a 500k-triangle mesh (a displaced latitude–longitude sphere, 1 m radius): building the
// BVH, refitting it to moved vertices (a skinned mesh each frame), a pick through it, the same pick after a
// refit, and the brute-force loop over every triangle as the peer. Picks cycle through 1024 seeded rays from
// eyes 3 m from the centre, about half of them hitting.
#include <benchmark/benchmark.h>

#include <cmath>
#include <random>
#include <vector>

#include "rigforge/editor/triangle_bvh.hpp"

namespace rigforge::editor {
namespace {

constexpr int kStacks = 500;
constexpr int kSlices = 500;  // kStacks × kSlices × 2 = 500 000 triangles
constexpr int kRays = 1024;

struct BenchMesh {
  std::vector<Vec3> rest;
  std::vector<Vec3> posed;  // every vertex moved as a skinned pose would move it
  std::vector<std::uint32_t> indices;
  std::vector<Ray> rays;
};

const BenchMesh& benchMesh() {
  static const BenchMesh mesh = [] {
    BenchMesh made;
    for (int stack = 0; stack <= kStacks; ++stack) {
      const float theta = 3.14159265f * static_cast<float>(stack) / kStacks;
      for (int slice = 0; slice <= kSlices; ++slice) {
        const float phi = 6.2831853f * static_cast<float>(slice) / kSlices;
        const float radius = 1.0f + 0.05f * std::sin(7.0f * theta) * std::cos(5.0f * phi) +
                             0.02f * std::sin(23.0f * theta + 11.0f * phi);
        const Vec3 point =
            radius * Vec3(std::sin(theta) * std::cos(phi), std::cos(theta), std::sin(theta) * std::sin(phi));
        made.rest.push_back(point);
        // A bend about z that grows with height, as an arm or a spine bends.
        const Quat bend(Eigen::AngleAxisf(0.6f * (point.y() + 1.0f), Vec3::UnitZ()));
        made.posed.push_back(bend * point + Vec3(0.0f, 0.05f * std::sin(9.0f * phi), 0.0f));
      }
    }
    const auto vertex = [](int stack, int slice) {
      return static_cast<std::uint32_t>(stack * (kSlices + 1) + slice);
    };
    for (int stack = 0; stack < kStacks; ++stack) {
      for (int slice = 0; slice < kSlices; ++slice) {
        made.indices.insert(made.indices.end(),
                            {vertex(stack, slice), vertex(stack + 1, slice), vertex(stack + 1, slice + 1),
                             vertex(stack, slice), vertex(stack + 1, slice + 1), vertex(stack, slice + 1)});
      }
    }
    std::mt19937 random(42);
    std::uniform_real_distribution<float> coordinate(-1.0f, 1.0f);
    for (int r = 0; r < kRays; ++r) {
      const Vec3 eye = 3.0f * Vec3(coordinate(random), coordinate(random), coordinate(random)).normalized();
      const Vec3 aim = 1.4f * Vec3(coordinate(random), coordinate(random), coordinate(random));
      made.rays.push_back(Ray{eye, (aim - eye).normalized()});
    }
    return made;
  }();
  return mesh;
}

TriangleBvh benchBuild(const BenchMesh& mesh) {
  Result<TriangleBvh> bvh = TriangleBvh::build(mesh.rest, mesh.indices);
  return bvh.ok() ? std::move(bvh).value() : TriangleBvh();
}

void BM_TriangleBvhBuild(benchmark::State& state) {
  const BenchMesh& mesh = benchMesh();
  for (auto _ : state) {
    Result<TriangleBvh> bvh = TriangleBvh::build(mesh.rest, mesh.indices);
    benchmark::DoNotOptimize(bvh);
  }
  state.counters["triangles"] = static_cast<double>(mesh.indices.size() / 3);
  state.counters["nodes"] = benchBuild(mesh).nodeCount();
}
BENCHMARK(BM_TriangleBvhBuild)->Unit(benchmark::kMillisecond);

void BM_TriangleBvhRefit(benchmark::State& state) {
  const BenchMesh& mesh = benchMesh();
  TriangleBvh bvh = benchBuild(mesh);
  bool posed = false;
  for (auto _ : state) {
    posed = !posed;
    if (!bvh.refit(posed ? mesh.posed : mesh.rest).ok()) state.SkipWithError("refit failed");
    benchmark::ClobberMemory();
  }
}
BENCHMARK(BM_TriangleBvhRefit)->Unit(benchmark::kMillisecond);

// Picks through the hierarchy built on the rest pose (state.range(0) = 0) or refit to the posed mesh (1).
void BM_TriangleBvhPick(benchmark::State& state) {
  const BenchMesh& mesh = benchMesh();
  TriangleBvh bvh = benchBuild(mesh);
  if (state.range(0) == 1 && !bvh.refit(mesh.posed).ok()) state.SkipWithError("refit failed");
  size_t next = 0;
  int hits = 0;
  for (auto _ : state) {
    const TrianglePick pick = bvh.pick(mesh.rays[next++ % kRays]);
    hits += pick.hit() ? 1 : 0;
    benchmark::DoNotOptimize(pick);
  }
  state.counters["hit%"] = 100.0 * hits / static_cast<double>(state.iterations());
}
BENCHMARK(BM_TriangleBvhPick)->Arg(0)->Arg(1)->Unit(benchmark::kMicrosecond);

void BM_TriangleBruteForcePick(benchmark::State& state) {
  const BenchMesh& mesh = benchMesh();
  size_t next = 0;
  for (auto _ : state) {
    const TrianglePick pick = pickTriangles(mesh.rays[next++ % kRays], mesh.rest, mesh.indices);
    benchmark::DoNotOptimize(pick);
  }
}
BENCHMARK(BM_TriangleBruteForcePick)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace rigforge::editor

BENCHMARK_MAIN();
