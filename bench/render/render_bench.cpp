// Headless rendering cost (Mesa llvmpipe on these machines): one 512×512 frame of a 50,000-triangle skinned
// mesh with its skeleton over the ground grid, 4× multisampling, read back to memory. BM_RenderPosedFrame
// includes posing (clip sampling, forward kinematics and CPU skinning); BM_DrawFrame draws an already posed
// scene; BM_PoseOnly is the CPU part alone.
#include <benchmark/benchmark.h>

#include <cmath>

#include "rigforge/render/character_scene.hpp"
#include "rigforge/render/headless_context.hpp"
#include "rigforge/render/offscreen_target.hpp"
#include "rigforge/render/renderer.hpp"

namespace rigforge {
namespace {

constexpr int kRings = 250;     // along the tube
constexpr int kSegments = 100;  // around the tube: 2 × 250 × 100 = 50,000 triangles
constexpr int kSize = 512;      // pixels

// A 1.8 m tube standing on the floor, skinned to a chain of four joints with blended weights, and a clip that
// bends the chain.
Character skinnedTube() {
  Character character;
  Skeleton& skeleton = character.skeletons.emplace_back();
  int parent = kNoParent;
  for (int j = 0; j < 4; ++j) {
    Transform rest;
    rest.translation = Vec3(0.0f, j == 0 ? 0.0f : 0.6f, 0.0f);
    parent = skeleton.addJoint("joint" + std::to_string(j), parent, rest);
  }
  Skin& skin = character.skins.emplace_back();
  for (int j = 0; j < 4; ++j) {
    skin.joints.push_back(j);
    Mat4 inverseBind = Mat4::Identity();
    inverseBind(1, 3) = -0.6f * static_cast<float>(j);
    skin.inverseBindMatrices.push_back(inverseBind);
  }
  Mesh& mesh = character.meshes.emplace_back();
  Primitive& primitive = mesh.primitives.emplace_back();
  primitive.influences.perVertex = 4;
  for (int ring = 0; ring <= kRings; ++ring) {
    const float height = 1.8f * static_cast<float>(ring) / kRings;
    const float along = height / 0.6f;
    const int lower = std::min(static_cast<int>(along), 2);
    const float blend = std::clamp(along - static_cast<float>(lower), 0.0f, 1.0f);
    for (int segment = 0; segment < kSegments; ++segment) {
      const float angle = 2.0f * 3.14159265f * static_cast<float>(segment) / kSegments;
      const Vec3 normal(std::cos(angle), 0.0f, std::sin(angle));
      primitive.positions.push_back(Vec3(0.0f, height, 0.0f) + 0.2f * normal);
      primitive.normals.push_back(normal);
      const std::uint16_t joints[4] = {static_cast<std::uint16_t>(lower),
                                       static_cast<std::uint16_t>(lower + 1), 0, 0};
      const float weights[4] = {1.0f - blend, blend, 0.0f, 0.0f};
      for (int k = 0; k < 4; ++k) {
        primitive.influences.joints.push_back(joints[k]);
        primitive.influences.weights.push_back(weights[k]);
      }
      normalizeInfluences(&primitive.influences.joints[primitive.influences.joints.size() - 4],
                          &primitive.influences.weights[primitive.influences.weights.size() - 4], 4);
    }
  }
  for (int ring = 0; ring < kRings; ++ring) {
    for (int segment = 0; segment < kSegments; ++segment) {
      const auto at = [](int r, int s) { return static_cast<std::uint32_t>(r * kSegments + s % kSegments); };
      primitive.indices.insert(primitive.indices.end(),
                               {at(ring, segment), at(ring + 1, segment), at(ring, segment + 1),
                                at(ring, segment + 1), at(ring + 1, segment), at(ring + 1, segment + 1)});
    }
  }
  character.instances.push_back(MeshInstance{0, 0, -1, 0});
  AnimationClip& clip = character.clips.emplace_back();
  clip.name = "bend";
  for (int j = 1; j < 4; ++j) {
    JointTracks& tracks = clip.tracksFor(j);
    for (int key = 0; key <= 60; ++key) {
      tracks.rotation.times.push_back(static_cast<float>(key) / 30.0f);
      tracks.rotation.values.push_back(Quat(Eigen::AngleAxisf(0.4f * std::sin(0.2f * key), Vec3::UnitZ())));
    }
  }
  return character;
}

// The context, renderer, target and posed character shared by the benchmarks.
struct Fixture {
  std::unique_ptr<HeadlessContext> context;
  std::unique_ptr<Renderer> renderer;
  std::unique_ptr<OffscreenTarget> target;
  Character character = skinnedTube();
  std::unique_ptr<CharacterPoser> poser;
  Camera camera;
  std::string error;

  Fixture() {
    Result<std::unique_ptr<HeadlessContext>> createdContext = HeadlessContext::create();
    if (!createdContext) {
      error = createdContext.error().toString();
      return;
    }
    context = std::move(*createdContext);
    Result<std::unique_ptr<Renderer>> createdRenderer = Renderer::create();
    Result<std::unique_ptr<OffscreenTarget>> createdTarget = OffscreenTarget::create(kSize, kSize, 4);
    CharacterSceneOptions options;
    options.clip = 0;
    Result<std::unique_ptr<CharacterPoser>> createdPoser = CharacterPoser::create(character, options);
    if (!createdRenderer || !createdTarget || !createdPoser) {
      error = "could not set up the renderer";
      return;
    }
    renderer = std::move(*createdRenderer);
    target = std::move(*createdTarget);
    poser = std::move(*createdPoser);
    camera = frameBounds(ViewKind::kPersp,
                         Eigen::AlignedBox3f(Vec3(-0.8f, 0.0f, -0.3f), Vec3(0.8f, 1.8f, 0.3f)), 1.0f, 1.5f);
  }

  RgbaImage draw(const Scene& scene) {
    target->bind();
    renderer->draw(scene, camera, kSize, kSize);
    return target->read();
  }
};

Fixture& fixture() {
  static Fixture shared;
  return shared;
}

void BM_RenderPosedFrame(benchmark::State& state) {
  Fixture& f = fixture();
  if (!f.error.empty()) {
    state.SkipWithError(f.error.c_str());
    return;
  }
  float time = 0.0f;
  for (auto _ : state) {
    Scene scene = f.poser->pose(time);
    RgbaImage image = f.draw(scene);
    benchmark::DoNotOptimize(image.pixels.data());
    time = std::fmod(time + 1.0f / 30.0f, 2.0f);
  }
  state.counters["triangles"] = static_cast<double>(f.character.meshes[0].triangleCount());
  state.counters["frames/s"] = benchmark::Counter(1.0, benchmark::Counter::kIsIterationInvariantRate);
}
BENCHMARK(BM_RenderPosedFrame)->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_DrawFrame(benchmark::State& state) {
  Fixture& f = fixture();
  if (!f.error.empty()) {
    state.SkipWithError(f.error.c_str());
    return;
  }
  const Scene scene = f.poser->pose(0.5f);
  for (auto _ : state) {
    RgbaImage image = f.draw(scene);
    benchmark::DoNotOptimize(image.pixels.data());
  }
  state.counters["frames/s"] = benchmark::Counter(1.0, benchmark::Counter::kIsIterationInvariantRate);
}
BENCHMARK(BM_DrawFrame)->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_PoseOnly(benchmark::State& state) {
  Fixture& f = fixture();
  if (!f.error.empty()) {
    state.SkipWithError(f.error.c_str());
    return;
  }
  float time = 0.0f;
  for (auto _ : state) {
    Scene scene = f.poser->pose(time);
    benchmark::DoNotOptimize(scene.meshes.data());
    time = std::fmod(time + 1.0f / 30.0f, 2.0f);
  }
}
BENCHMARK(BM_PoseOnly)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace
}  // namespace rigforge

BENCHMARK_MAIN();
