// The editor's CPU work per frame and when opening a file, on synthetic characters made in code: two skinned
// humanoids of about 50k vertices playing a clip side by side (sampling, skinning, the scene, the
// highlights), a joint pick and a mesh pick per frame (the hover), and opening a 50k-vertex GLB up to its
// first posed scene. The GPU's part (uploading and drawing the scene, ImGui) is not in these figures:
// docs/PERFORMANCE.md gives the studio's own frame times under Xvfb beside them.
#include <benchmark/benchmark.h>

#include <cmath>
#include <cstdio>
#include <memory>
#include <string>

#include "rigforge/editor/document_commands.hpp"
#include "rigforge/editor/file_actions.hpp"
#include "rigforge/editor/history.hpp"
#include "rigforge/editor/viewport_scene.hpp"
#include "rigforge/io/character_file.hpp"
#include "rigforge/kinematics/pose_clip.hpp"
#include "rigforge/rig/synthetic_humanoid.hpp"
#include "rigforge/rig/weights_character.hpp"

namespace rigforge {
namespace {

constexpr float kBenchVoxel = 0.007f;  // marching-cubes spacing that gives about 50k vertices
constexpr int kBenchFrames = 240;      // two seconds at 120 fps

// A synthetic A-pose humanoid of about 50k vertices, skinned by nearest-bone weights, with a two-second clip
// swinging its arms and legs.
Character benchSkinnedHumanoid() {
  SyntheticHumanoidParams params = aPose();
  params.voxelSize = kBenchVoxel;
  Character character = toCharacter(generateHumanoid(params).value());
  CharacterWeightsOptions weights;
  weights.weights.method = WeightsMethod::kNearest;
  if (!recomputeCharacterWeights(character, weights)) std::abort();
  const Skeleton& skeleton = character.skeletons[0];
  std::vector<Transform> locals;
  std::vector<float> times;
  for (int frame = 0; frame < kBenchFrames; ++frame) {
    const float time = static_cast<float>(frame) / 120.0f;
    times.push_back(time);
    for (int joint = 0; joint < skeleton.jointCount(); ++joint) {
      Transform local = skeleton.restPose[static_cast<size_t>(joint)];
      const float swing = 0.4f * std::sin(6.0f * time + 0.7f * static_cast<float>(joint));
      local.rotation = (local.rotation * Quat(Eigen::AngleAxisf(swing, Vec3::UnitX()))).normalized();
      locals.push_back(local);
    }
  }
  character.clips.push_back(bakeClip(skeleton, locals, times, "swing", 0, BakedTracks::kMoving));
  return character;
}

size_t benchVertices(const Character& character) {
  size_t vertices = 0;
  for (const Mesh& mesh : character.meshes) {
    for (const Primitive& primitive : mesh.primitives) vertices += primitive.positions.size();
  }
  return vertices;
}

// One frame of playback with two characters, with state.range(0) picks per frame: 0 none (playback alone),
// 1 the joint under the mouse (what the viewport does while a clip plays), 2 also the mesh under it (what it
// does while paused; here the pose changes every frame, so every frame refits the meshes' hierarchies).
void BM_EditorFrameTwoSkinnedCharacters(benchmark::State& state) {
  const bool jointPick = state.range(0) >= 1;
  const bool meshPick = state.range(0) >= 2;
  editor::Document document;
  editor::History history;
  const Character humanoid = benchSkinnedHumanoid();
  for (int c = 0; c < 2; ++c) {
    editor::DocumentCharacter each;
    each.character = humanoid;
    each.clip = 0;
    each.placement = editor::placementBeside(document, humanoid);
    if (!history.execute(document, std::make_unique<editor::AddCharacter>(std::move(each)))) std::abort();
  }
  if (!history.execute(document, std::make_unique<editor::Select>(editor::Selection{1, 5}))) std::abort();
  editor::ViewportScene viewport;
  editor::OrbitCamera camera;
  if (!viewport.update(document, 0.0f, {})) std::abort();
  camera.frame(viewport.bounds(), 16.0f / 9.0f);
  int frame = 0;
  for (auto _ : state) {
    const float time = static_cast<float>(frame++ % kBenchFrames) / 120.0f;
    editor::ViewportHighlights highlights;
    const editor::Ray ray = camera.rayThrough(640.0f, 400.0f, 1280, 720);
    if (jointPick) {
      const editor::JointPick joint = viewport.pickJoint(ray);
      highlights.hover = joint.hit() ? editor::Selection{joint.character, joint.joint} : editor::Selection{};
    }
    (void)viewport.update(document, time, highlights);
    if (meshPick) benchmark::DoNotOptimize(viewport.pickMesh(ray));
  }
  state.counters["vertices"] = static_cast<double>(2 * benchVertices(humanoid));
}
BENCHMARK(BM_EditorFrameTwoSkinnedCharacters)->Arg(0)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond);

// Opening a 50k-vertex GLB: reading it, the command that adds it, and its first posed scene.
void BM_OpenGlbToFirstScene(benchmark::State& state) {
  const std::string path = "/tmp/rigforge_bench_editor_open.glb";
  const Character humanoid = benchSkinnedHumanoid();
  if (!saveCharacter(humanoid, path)) std::abort();
  for (auto _ : state) {
    editor::Document document;
    editor::History history;
    editor::MessageLog log;
    if (!editor::openCharacterFile(document, history, log, path)) std::abort();
    editor::ViewportScene viewport;
    (void)viewport.update(document, 0.0f, {});
    benchmark::DoNotOptimize(viewport.scene().meshes.size());
  }
  state.counters["vertices"] = static_cast<double>(benchVertices(humanoid));
  std::remove(path.c_str());
}
BENCHMARK(BM_OpenGlbToFirstScene)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace rigforge

BENCHMARK_MAIN();
