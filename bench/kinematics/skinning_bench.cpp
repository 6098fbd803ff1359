// Linear blend skinning on the CPU, 4 influences, positions and normals: single thread on a mesh that fits
// in cache and on a large mesh, and the parallel runner with 2 threads on the large mesh.
#include <benchmark/benchmark.h>

#include "../../tests/kinematics/synthetic_character.hpp"
#include "rigforge/kinematics/skinning.hpp"

namespace rigforge {
namespace {

// A posed character with `vertices` skinned vertices and the job that skins them.
struct Setup {
  Character character;
  std::vector<Mat4> skinMatrices;
  std::vector<Vec3> positions, normals;
  SkinningJob job;

  explicit Setup(int vertices) {
    testing::SyntheticOptions options;
    options.joints = 63;
    options.vertices = vertices;
    character = testing::makeSyntheticCharacter(options);
    const Skeleton& skeleton = character.skeletons[0];
    const std::vector<Mat4> model =
        computeModelMatrices(skeleton, samplePose(skeleton, character.clips[0], 0.5f));
    skinMatrices.resize(character.skins[0].joints.size());
    computeSkinMatrices(character.skins[0], model, skinMatrices);
    const Primitive& primitive = character.meshes[0].primitives[0];
    positions.resize(primitive.positions.size());
    normals.resize(primitive.normals.size());
    job = SkinningJob{4,
                      primitive.influences.joints,
                      primitive.influences.weights,
                      skinMatrices,
                      primitive.positions,
                      primitive.normals,
                      positions,
                      normals};
  }
};

void BM_Skinning4Influences(benchmark::State& state) {
  const Setup setup(static_cast<int>(state.range(0)));
  if (!setup.job.validate().ok()) state.SkipWithError("invalid job");
  for (auto _ : state) {
    setup.job.run();
    benchmark::ClobberMemory();
  }
  state.counters["vertices/s"] =
      benchmark::Counter(static_cast<double>(state.range(0)), benchmark::Counter::kIsIterationInvariantRate);
}
BENCHMARK(BM_Skinning4Influences)->Arg(10000)->Arg(1000000)->Unit(benchmark::kMicrosecond);

void BM_Skinning4InfluencesParallel(benchmark::State& state) {
  const Setup setup(static_cast<int>(state.range(0)));
  const int threads = static_cast<int>(state.range(1));
  for (auto _ : state) {
    runSkinningParallel(setup.job, threads);
    benchmark::ClobberMemory();
  }
  state.counters["threads"] = threads;
  state.counters["vertices/s"] =
      benchmark::Counter(static_cast<double>(state.range(0)), benchmark::Counter::kIsIterationInvariantRate);
}
BENCHMARK(BM_Skinning4InfluencesParallel)
    ->Args({1000000, 1})
    ->Args({1000000, 2})
    ->Unit(benchmark::kMicrosecond)
    ->UseRealTime();

}  // namespace
}  // namespace rigforge

BENCHMARK_MAIN();
