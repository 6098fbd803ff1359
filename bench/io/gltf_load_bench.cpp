// Loading a ~3 MB skinned GLB (synthetic cylinder, ~60k vertices, 4 influences, 65 joints, one clip) with
// rigforge::loadGltf and with Assimp (ReadFile, aiProcess_Triangulate only), side by side in one run.
#include <assimp/postprocess.h>
#include <assimp/scene.h>
#include <benchmark/benchmark.h>

#include <assimp/Importer.hpp>
#include <filesystem>

#include "../../tests/io/gltf_synthetic.hpp"
#include "rigforge/io/gltf.hpp"

namespace {

const std::string& benchmarkFile() {
  static const std::string path = [] {
    const std::string file =
        (std::filesystem::temp_directory_path() / "rigforge_gltf_load_bench.glb").string();
    const rigforge::Character character = rigforge::testing::syntheticSkinnedCylinder(240, 250, 65, 4, 60);
    if (!rigforge::saveGltf(character, file).ok()) std::abort();
    return file;
  }();
  return path;
}

void BM_RigForgeReadGltf(benchmark::State& state) {
  const std::string& path = benchmarkFile();
  for (auto _ : state) {
    rigforge::Result<rigforge::Character> character = rigforge::loadGltf(path);
    if (!character.ok()) state.SkipWithError(character.error().toString().c_str());
    benchmark::DoNotOptimize(character);
  }
  state.counters["MB"] = static_cast<double>(std::filesystem::file_size(path)) / 1e6;
}

void BM_AssimpReadFile(benchmark::State& state) {
  const std::string& path = benchmarkFile();
  for (auto _ : state) {
    Assimp::Importer importer;
    const aiScene* scene = importer.ReadFile(path, aiProcess_Triangulate);
    if (scene == nullptr) state.SkipWithError(importer.GetErrorString());
    benchmark::DoNotOptimize(scene);
  }
}

BENCHMARK(BM_RigForgeReadGltf)->Unit(benchmark::kMillisecond)->MinTime(2.0);
BENCHMARK(BM_AssimpReadFile)->Unit(benchmark::kMillisecond)->MinTime(2.0);

}  // namespace

BENCHMARK_MAIN();
