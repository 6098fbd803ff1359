// Cost of mapping an Assimp scene into a Character: loadWithAssimp against a bare Assimp::Importer::ReadFile
// of the same file with the same post-processing (the difference is RigForge's mapping, bind-pose alignment,
// unit detection and validation).
#include <assimp/postprocess.h>
#include <assimp/scene.h>
#include <benchmark/benchmark.h>

#include <assimp/Importer.hpp>
#include <string>

#include "rigforge/io/assimp_import.hpp"

namespace {

const std::string kModel = std::string(RIGFORGE_MODELS_DIR) + "/X/BCN_Epileptic.X";

void BM_RawAssimpReadFile(benchmark::State& state) {
  for (auto _ : state) {
    Assimp::Importer importer;
    const aiScene* scene = importer.ReadFile(kModel, aiProcess_Triangulate | aiProcess_SortByPType |
                                                         aiProcess_FlipUVs | aiProcess_ValidateDataStructure);
    if (scene == nullptr) state.SkipWithError(importer.GetErrorString());
    benchmark::DoNotOptimize(scene);
  }
}
BENCHMARK(BM_RawAssimpReadFile)->Unit(benchmark::kMillisecond);

void BM_ReadWithAssimp(benchmark::State& state) {
  for (auto _ : state) {
    rigforge::Result<rigforge::Character> character = rigforge::loadWithAssimp(kModel);
    if (!character.ok()) state.SkipWithError(character.error().toString().c_str());
    benchmark::DoNotOptimize(character);
  }
}
BENCHMARK(BM_ReadWithAssimp)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
