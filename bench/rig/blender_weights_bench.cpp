// RigForge against Blender 3.4's automatic weights on the same mesh and skeleton, in the same run. Per input
// (rig_bench_cases.hpp): RigForge rigs it end to end (rigCharacter, single thread, stages timed); the rigged
// mesh (every original vertex, in RigForge's frame) goes to a binary PLY and the fitted skeleton to a JSON
// file; then `blender -b --factory-startup -t 1 --python scripts/blender-auto-weights.py` builds an armature
// from that skeleton and parents the mesh with ARMATURE_AUTO (bone heat), timing that call alone (RigForge is
// timed on its second rig, Blender in a process that has built the mesh: both warm). Counters:
// RigForge's total (wall and CPU) and weights seconds, Blender's (wall and CPU), the ratios, and where
// Blender failed (its "Bone Heat Weighting: failed to find solution" warning, bones left with empty vertex
// groups, vertices left with no weight) next to RigForge's own fallbacks and joints no vertex is weighted to.
// Environment: RIGFORGE_BLENDER (executable, default "blender"), RIGFORGE_BLENDER_SCRIPT (default: scripts/
// beside this source), RIGFORGE_BLENDER_WORKDIR (keep the PLY, JSON and Blender's output there; default: a
// temporary folder removed afterwards).
#include <benchmark/benchmark.h>

#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>

#include "rig_bench_cases.hpp"
#include "rigforge/kinematics/forward_kinematics.hpp"
#include "rigforge/rig/mesh_gather.hpp"
#include "rigforge/rig/subprocess.hpp"

namespace rigforge::bench {
namespace {

namespace fs = std::filesystem;

std::string environmentOr(const char* name, const std::string& fallback) {
  const char* value = std::getenv(name);
  return value != nullptr && *value != '\0' ? std::string(value) : fallback;
}

// Binary little-endian PLY: float x y z per vertex, one uchar 3 + three int32 per triangle.
bool writeBinaryPly(const GatheredMesh& mesh, const fs::path& path) {
  std::ofstream out(path, std::ios::binary);
  out << "ply\nformat binary_little_endian 1.0\nelement vertex " << mesh.positions.size()
      << "\nproperty float x\nproperty float y\nproperty float z\nelement face " << mesh.indices.size() / 3
      << "\nproperty list uchar int vertex_indices\nend_header\n";
  for (const Vec3& p : mesh.positions) {
    const float xyz[3] = {p.x(), p.y(), p.z()};
    out.write(reinterpret_cast<const char*>(xyz), sizeof(xyz));
  }
  for (size_t t = 0; t + 2 < mesh.indices.size(); t += 3) {
    const unsigned char three = 3;
    const std::int32_t corners[3] = {static_cast<std::int32_t>(mesh.indices[t]),
                                     static_cast<std::int32_t>(mesh.indices[t + 1]),
                                     static_cast<std::int32_t>(mesh.indices[t + 2])};
    out.write(reinterpret_cast<const char*>(&three), 1);
    out.write(reinterpret_cast<const char*>(corners), sizeof(corners));
  }
  return static_cast<bool>(out);
}

// {"joints": [{"name", "parent", "position"}]}, model-space rest positions in metres.
bool writeSkeletonJson(const Skeleton& skeleton, const fs::path& path) {
  const std::vector<Vec3> positions = computeJointPositions(skeleton, Pose::rest(skeleton));
  nlohmann::json joints = nlohmann::json::array();
  for (int j = 0; j < skeleton.jointCount(); ++j) {
    joints.push_back({{"name", skeleton.jointNames[j]},
                      {"parent", skeleton.parents[j]},
                      {"position", {positions[j].x(), positions[j].y(), positions[j].z()}}});
  }
  std::ofstream out(path);
  out << nlohmann::json{{"joints", joints}}.dump() << "\n";
  return static_cast<bool>(out);
}

// Joints of the rigged character's skeleton that no vertex of any of its meshes is weighted to (influences
// index the one skin's joint list).
int emptyJointCount(const Character& character) {
  const Skin& skin = character.skins.front();
  std::vector<bool> used(character.skeletons.front().jointCount(), false);
  for (const Mesh& mesh : character.meshes) {
    for (const Primitive& primitive : mesh.primitives) {
      for (size_t i = 0; i < primitive.influences.weights.size(); ++i) {
        if (primitive.influences.weights[i] > 0.0f) used[skin.joints[primitive.influences.joints[i]]] = true;
      }
    }
  }
  return static_cast<int>(std::count(used.begin(), used.end(), false));
}

// The "RIGFORGE_BLENDER {...}" line of Blender's output, or a null json.
nlohmann::json readBlenderReport(const fs::path& stdoutPath) {
  std::ifstream in(stdoutPath);
  std::string line;
  const std::string prefix = "RIGFORGE_BLENDER ";
  while (std::getline(in, line)) {
    if (line.rfind(prefix, 0) == 0) return nlohmann::json::parse(line.substr(prefix.size()), nullptr, false);
  }
  return nullptr;
}

// A working folder: RIGFORGE_BLENDER_WORKDIR/<case> kept, or a fresh temporary one removed on destruction.
class BlenderWorkdir {
 public:
  explicit BlenderWorkdir(const std::string& caseName) {
    const std::string kept = environmentOr("RIGFORGE_BLENDER_WORKDIR", "");
    if (!kept.empty()) {
      path_ = fs::path(kept) / caseName;
      fs::create_directories(path_);
      return;
    }
    std::string pattern = (fs::temp_directory_path() / "rigforge-blender-XXXXXX").string();
    if (mkdtemp(pattern.data()) != nullptr) {
      path_ = pattern;
      temporary_ = true;
    }
  }
  ~BlenderWorkdir() {
    std::error_code ignored;
    if (temporary_) fs::remove_all(path_, ignored);
  }
  BlenderWorkdir(const BlenderWorkdir&) = delete;
  BlenderWorkdir& operator=(const BlenderWorkdir&) = delete;
  const fs::path& path() const { return path_; }

 private:
  fs::path path_;
  bool temporary_ = false;
};

void BM_RigForgeVsBlender(benchmark::State& state) {
  const RigCase which = static_cast<RigCase>(state.range(0));
  state.SetLabel(rigCaseName(which));
  Result<Character> input = makeRigCase(which, RIGFORGE_MODELS_DIR);
  if (!input) {
    state.SkipWithError(input.error().toString().c_str());
    return;
  }
  const std::string script = environmentOr(
      "RIGFORGE_BLENDER_SCRIPT", (fs::path(__FILE__).parent_path() / "../../scripts/blender-auto-weights.py")
                                     .lexically_normal()
                                     .string());
  for (auto _ : state) {
    StageTimedRigger warmUp;  // a first rig faults in the allocator's pages; Blender is timed warm too
    benchmark::DoNotOptimize(rigCharacter(*input, warmUp));
    StageTimedRigger rigger;
    const double cpuStart = processCpuSeconds();
    const auto start = std::chrono::steady_clock::now();
    Result<CharacterRig> rigged = rigCharacter(*input, rigger);
    const double rigSeconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    const double rigCpuSeconds = processCpuSeconds() - cpuStart;
    if (!rigged) {
      state.SkipWithError(rigged.error().toString().c_str());
      return;
    }
    BlenderWorkdir workdir(rigCaseName(which));
    const GatheredMesh mesh = gatherCharacterMesh(rigged->character);
    const fs::path plyPath = workdir.path() / "mesh.ply";
    const fs::path skeletonPath = workdir.path() / "skeleton.json";
    if (workdir.path().empty() || !writeBinaryPly(mesh, plyPath) ||
        !writeSkeletonJson(rigged->character.skeletons.front(), skeletonPath)) {
      state.SkipWithError("could not write the mesh and skeleton for Blender");
      return;
    }
    SubprocessSpec spec;
    spec.arguments = {environmentOr("RIGFORGE_BLENDER", "blender"),
                      "-b",
                      "--factory-startup",
                      "-t",
                      "1",
                      "--python",
                      script,
                      "--",
                      plyPath.string(),
                      skeletonPath.string()};
    spec.timeoutSeconds = 3600.0;
    spec.stdoutPath = (workdir.path() / "blender.out").string();
    spec.stderrPath = (workdir.path() / "blender.err").string();
    Result<SubprocessOutcome> outcome = runSubprocess(spec);
    if (!outcome) {
      state.SkipWithError(outcome.error().toString().c_str());
      return;
    }
    const nlohmann::json report = readBlenderReport(spec.stdoutPath);
    if (outcome->exitCode != 0 || !report.is_object()) {
      state.SkipWithError(("Blender: expected a RIGFORGE_BLENDER line, found exit code " +
                           std::to_string(outcome->exitCode) + (outcome->timedOut ? " (timed out)" : "") +
                           " and none; see " + spec.stdoutPath)
                              .c_str());
      return;
    }
    const double blenderSeconds = report.value("seconds", 0.0);
    const double blenderCpuSeconds = report.value("cpuSeconds", 0.0);
    state.counters["vertices"] = static_cast<double>(mesh.positions.size());
    state.counters["triangles"] = static_cast<double>(mesh.indices.size() / 3);
    state.counters["rf_total_s"] = rigSeconds;
    state.counters["rf_total_cpu_s"] = rigCpuSeconds;
    state.counters["rf_weights_s"] = rigger.seconds().weights;
    state.counters["rf_weights_cpu_s"] = rigger.seconds().weightsCpu;
    state.counters["rf_fallbacks"] = rigger.fallbacks();
    state.counters["rf_empty_joints"] = emptyJointCount(rigged->character);
    state.counters["bl_s"] = blenderSeconds;
    state.counters["bl_cpu_s"] = blenderCpuSeconds;
    state.counters["bl_process_s"] = outcome->seconds;
    state.counters["ratio_total"] = rigSeconds > 0.0 ? blenderSeconds / rigSeconds : 0.0;
    state.counters["ratio_cpu"] = rigCpuSeconds > 0.0 ? blenderCpuSeconds / rigCpuSeconds : 0.0;
    state.counters["ratio_weights"] =
        rigger.seconds().weights > 0.0 ? blenderSeconds / rigger.seconds().weights : 0.0;
    state.counters["ratio_weights_cpu"] =
        rigger.seconds().weightsCpu > 0.0 ? blenderCpuSeconds / rigger.seconds().weightsCpu : 0.0;
    state.counters["bl_heat_failed"] = report.value("heatFailed", false) ? 1.0 : 0.0;
    state.counters["bl_empty_bones"] =
        static_cast<double>(report.value("emptyBones", nlohmann::json::array()).size());
    state.counters["bl_unweighted"] = report.value("unweightedVertices", 0);
  }
}
BENCHMARK(BM_RigForgeVsBlender)
    ->ArgName("case")
    ->DenseRange(static_cast<int>(RigCase::kHumanoid50k), static_cast<int>(RigCase::kFins50k))
    ->Unit(benchmark::kSecond)
    ->Iterations(1);

}  // namespace
}  // namespace rigforge::bench

BENCHMARK_MAIN();
