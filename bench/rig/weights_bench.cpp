// Skin weights on a generated ~50k-vertex humanoid (A-pose) with its 20 deforming joints (the 23 ground-truth
// joints minus head top and toes), single thread: bone heat (the target: full rig ≤ 3 s including
// the skeleton), geodesic voxel binding and nearest bone, plus the visibility BVH alone.
#include <benchmark/benchmark.h>

#include <cstdlib>
#include <iostream>

#include "rigforge/rig/bone_visibility.hpp"
#include "rigforge/rig/synthetic_humanoid.hpp"
#include "rigforge/rig/weights.hpp"

namespace rigforge {
namespace {

struct Humanoid {
  SyntheticHumanoid body;
  std::vector<int> deform;
};

const Humanoid& humanoid() {
  static const Humanoid built = [] {
    SyntheticHumanoidParams params = aPose();
    params.voxelSize = 0.007f;  // about 50k vertices
    Result<SyntheticHumanoid> generated = generateHumanoid(params);
    if (!generated) {
      std::cerr << generated.error().toString() << "\n";
      std::abort();
    }
    Humanoid result{std::move(*generated), {}};
    for (int joint = 0; joint < result.body.skeleton.jointCount(); ++joint) {
      const std::string& name = result.body.skeleton.jointNames[joint];
      if (name != "HeadTop" && name != "LeftToeBase" && name != "RightToeBase")
        result.deform.push_back(joint);
    }
    return result;
  }();
  return built;
}

void runMethod(benchmark::State& state, WeightsMethod method) {
  const Humanoid& body = humanoid();
  WeightsOptions options;
  options.method = method;
  options.joints = body.deform;
  int fallbacks = 0;
  for (auto _ : state) {
    Result<SkinWeights> weights =
        computeSkinWeights({body.body.mesh.positions, body.body.mesh.indices}, body.body.skeleton, options);
    if (!weights) {
      state.SkipWithError(weights.error().toString().c_str());
      return;
    }
    fallbacks = weights->report.fallbackCount();
    benchmark::DoNotOptimize(weights->influences.weights.data());
  }
  state.counters["vertices"] = static_cast<double>(body.body.mesh.vertexCount());
  state.counters["bones"] = static_cast<double>(body.deform.size());
  state.counters["fallbacks"] = fallbacks;
}

void BM_HeatWeights(benchmark::State& state) { runMethod(state, WeightsMethod::kHeat); }
void BM_VoxelWeights(benchmark::State& state) { runMethod(state, WeightsMethod::kVoxel); }
void BM_NearestWeights(benchmark::State& state) { runMethod(state, WeightsMethod::kNearest); }

void BM_VisibilityBvhBuild(benchmark::State& state) {
  const Humanoid& body = humanoid();
  for (auto _ : state) {
    TriangleBvh bvh(body.body.mesh.positions, body.body.mesh.indices);
    benchmark::DoNotOptimize(bvh.triangleCount());
  }
  state.counters["triangles"] = static_cast<double>(body.body.mesh.triangleCount());
}

BENCHMARK(BM_HeatWeights)->Unit(benchmark::kMillisecond)->Iterations(3);
BENCHMARK(BM_VoxelWeights)->Unit(benchmark::kMillisecond)->Iterations(3);
BENCHMARK(BM_NearestWeights)->Unit(benchmark::kMillisecond)->Iterations(3);
BENCHMARK(BM_VisibilityBvhBuild)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace rigforge

BENCHMARK_MAIN();
