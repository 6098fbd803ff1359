// Loading CMU 01_03.bvh (31 joints, 4,511 frames, 3.4 MB) with RigForge's own BVH reader and with Assimp's
// (ReadFile, no post-processing) in the same run, plus RigForge's writer. Results: docs/PERFORMANCE.md.
#include <assimp/scene.h>
#include <benchmark/benchmark.h>

#include <assimp/Importer.hpp>
#include <string>

#include "rigforge/document/atomic_file.hpp"
#include "rigforge/io/bvh.hpp"

namespace {

const std::string kPath = std::string(RIGFORGE_MODELS_DIR) + "/BVH/01_03.bvh";

void BM_RigForgeReadBvh(benchmark::State& state) {
  for (auto _ : state) {
    rigforge::Result<rigforge::Character> loaded = rigforge::loadBvh(kPath);
    if (!loaded.ok()) {
      state.SkipWithError(loaded.error().toString().c_str());
      return;
    }
    benchmark::DoNotOptimize(loaded->clips[0].tracks.data());
  }
}
BENCHMARK(BM_RigForgeReadBvh)->Unit(benchmark::kMillisecond);

// Parsing and building only, from text already in memory (no file read).
void BM_RigForgeReadBvhFromText(benchmark::State& state) {
  const rigforge::Result<std::string> text = rigforge::readFileText(kPath);
  for (auto _ : state) {
    rigforge::Result<rigforge::Character> loaded = rigforge::parseBvh(*text, kPath);
    benchmark::DoNotOptimize(loaded->clips[0].tracks.data());
  }
  state.SetBytesProcessed(static_cast<int64_t>(state.iterations()) * static_cast<int64_t>(text->size()));
}
BENCHMARK(BM_RigForgeReadBvhFromText)->Unit(benchmark::kMillisecond);

void BM_AssimpReadFile(benchmark::State& state) {
  for (auto _ : state) {
    Assimp::Importer importer;
    const aiScene* scene = importer.ReadFile(kPath, 0);
    if (scene == nullptr || scene->mNumAnimations != 1) {
      state.SkipWithError(importer.GetErrorString());
      return;
    }
    benchmark::DoNotOptimize(scene->mAnimations[0]->mChannels);
  }
}
BENCHMARK(BM_AssimpReadFile)->Unit(benchmark::kMillisecond);

void BM_RigForgeBvhToText(benchmark::State& state) {
  const rigforge::Result<rigforge::Character> loaded = rigforge::loadBvh(kPath);
  for (auto _ : state) {
    const rigforge::Result<std::string> text = rigforge::bvhToText(*loaded);
    benchmark::DoNotOptimize(text->data());
  }
}
BENCHMARK(BM_RigForgeBvhToText)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
