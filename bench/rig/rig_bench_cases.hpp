// The meshes the end-to-end rigging benchmarks run on (synthetic humanoids of ~50k vertices, clean or with
// scan damage, ~540k-triangle scans, Assimp's BLEND/HUMAN.blend), a rigger that times its stages, and
// peak-memory and CPU-time probes. Shared by rig_end_to_end_bench.cpp and blender_weights_bench.cpp
// so that both measure the same inputs.
#pragma once

#include <sys/resource.h>

#include <chrono>
#include <fstream>
#include <string>
#include <utility>

#include "rigforge/io/character_file.hpp"
#include "rigforge/rig/auto_rigger.hpp"
#include "rigforge/rig/character_rigging.hpp"
#include "rigforge/rig/humanoid_fitter.hpp"
#include "rigforge/rig/synthetic_damage.hpp"
#include "rigforge/rig/synthetic_humanoid.hpp"
#include "rigforge/rig/weights.hpp"

namespace rigforge::bench {

// The benchmark inputs, by what they stand for: a clean synthetic humanoid of about 50k vertices (A-pose),
// the same with all the scan damage at once or with one kind of damage alone (to see which one breaks
// Blender's bone heat), a ~540k-triangle scan (the 1.2 cm humanoid subdivided twice) damaged or with noise
// only, and Assimp's BLEND/HUMAN.blend.
enum class RigCase {
  kHumanoid50k,
  kDamaged50k,  // holes, loose pieces, 10% duplicated faces, fins, noise
  kHumanBlend,
  kScan500k,       // holes, loose pieces, 30% duplicated faces, noise
  kCleanScan500k,  // noise only: watertight and welded
  kHoles50k,
  kLoosePieces50k,
  kDuplicates50k,
  kFins50k,
};

inline const char* rigCaseName(RigCase which) {
  switch (which) {
    case RigCase::kHumanoid50k:
      return "humanoid_50k";
    case RigCase::kDamaged50k:
      return "damaged_scan_50k";
    case RigCase::kHumanBlend:
      return "HUMAN.blend";
    case RigCase::kScan500k:
      return "damaged_scan_500k";
    case RigCase::kCleanScan500k:
      return "clean_scan_500k";
    case RigCase::kHoles50k:
      return "holes_50k";
    case RigCase::kLoosePieces50k:
      return "loose_pieces_50k";
    case RigCase::kDuplicates50k:
      return "duplicates_50k";
    case RigCase::kFins50k:
      return "fins_50k";
  }
  return "?";
}

inline Character characterOfPrimitive(Primitive mesh, const std::string& name) {
  Character character;
  character.name = name;
  character.meshes.push_back(Mesh{name, {std::move(mesh)}});
  character.instances.push_back(MeshInstance{0, 0, -1, -1});  // static, at the origin
  character.source.file = name;
  return character;
}

// The scan damage of each synthetic case (seed 5; nothing for the clean humanoid).
inline ScanDamage rigCaseDamage(RigCase which) {
  ScanDamage damage;
  damage.seed = 5;
  switch (which) {
    case RigCase::kDamaged50k:
      damage.noiseSigma = 0.0005f;
      damage.holes = 6;
      damage.loosePieces = 8;
      damage.duplicateFraction = 0.1f;
      damage.fins = 20;  // non-manifold edges, as scans have
      break;
    case RigCase::kScan500k:
      damage.subdivisions = 2;  // 36k triangles at 1.2 cm → about 550k
      damage.noiseSigma = 0.0005f;
      damage.holes = 6;
      damage.loosePieces = 8;
      damage.duplicateFraction = 0.3f;
      break;
    case RigCase::kCleanScan500k:
      damage.subdivisions = 2;
      damage.noiseSigma = 0.0005f;
      break;
    case RigCase::kHoles50k:
      damage.holes = 6;
      break;
    case RigCase::kLoosePieces50k:
      damage.loosePieces = 8;
      break;
    case RigCase::kDuplicates50k:
      damage.duplicateFraction = 0.1f;
      break;
    case RigCase::kFins50k:
      damage.fins = 20;
      break;
    default:
      break;
  }
  return damage;
}

// Builds one input. The synthetic ones use fixed seeds; HUMAN.blend is read from `modelsDir`.
inline Result<Character> makeRigCase(RigCase which, const std::string& modelsDir) {
  if (which == RigCase::kHumanBlend) return loadCharacter(modelsDir + "/BLEND/HUMAN.blend");
  const bool large = which == RigCase::kScan500k || which == RigCase::kCleanScan500k;
  SyntheticHumanoidParams params = aPose();
  params.voxelSize = large ? 0.012f : 0.007f;  // 0.007: about 50k vertices
  Result<SyntheticHumanoid> body = generateHumanoid(params);
  if (!body) return body.error();
  if (which == RigCase::kHumanoid50k) return characterOfPrimitive(std::move(body->mesh), rigCaseName(which));
  return characterOfPrimitive(applyScanDamage(body->mesh, rigCaseDamage(which)), rigCaseName(which));
}

// CPU seconds used by this process so far (user + system, all threads).
inline double processCpuSeconds() {
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  return static_cast<double>(usage.ru_utime.tv_sec + usage.ru_stime.tv_sec) +
         1e-6 * static_cast<double>(usage.ru_utime.tv_usec + usage.ru_stime.tv_usec);
}

// Wall-clock and CPU seconds of each stage of one rig.
struct RigStageSeconds {
  double fit = 0.0;         // fitHumanoid + humanoidSkeleton, wall
  double weights = 0.0;     // computeSkinWeights, wall
  double fitCpu = 0.0;      // the same, CPU time of the process
  double weightsCpu = 0.0;  // the same, CPU time of the process
};

// The native humanoid rigger's two calls (fitHumanoid then computeSkinWeights, as NativeHumanoidRigger
// makes them) with each timed, so that rigCharacter's total splits into preparation, fit and weights.
class StageTimedRigger : public AutoRigger {
 public:
  std::string name() const override { return "native"; }
  Result<RigResult> rig(const RigMesh& mesh, const AutoRigOptions& options) override {
    using Clock = std::chrono::steady_clock;
    const auto start = Clock::now();
    const double cpuStart = processCpuSeconds();
    Result<HumanoidFit> fit = fitHumanoid(mesh.positions, mesh.indices);
    if (!fit) return fit.error();
    Result<Skeleton> skeleton = humanoidSkeleton(fit->joints);
    if (!skeleton) return skeleton.error();
    const auto fitted = Clock::now();
    const double cpuFitted = processCpuSeconds();
    Result<SkinWeights> weights =
        computeSkinWeights({mesh.positions, mesh.indices}, *skeleton, options.weights);
    if (!weights) return weights.error();
    const auto done = Clock::now();
    seconds_.fitCpu = cpuFitted - cpuStart;
    seconds_.weightsCpu = processCpuSeconds() - cpuFitted;
    seconds_.fit = std::chrono::duration<double>(fitted - start).count();
    seconds_.weights = std::chrono::duration<double>(done - fitted).count();
    analysisVertices_ = static_cast<int>(mesh.positions.size());
    fallbacks_ = weights->report.fallbackCount();
    RigResult result;
    result.skeleton = std::move(*skeleton);
    result.influences = std::move(weights->influences);
    result.report.rigger = name();
    result.report.warnings = weights->report.sentences();
    return result;
  }
  const RigStageSeconds& seconds() const { return seconds_; }
  int analysisVertices() const { return analysisVertices_; }  // vertices of the mesh the rigger saw
  int fallbacks() const { return fallbacks_; }                // components where heat fell back

 private:
  RigStageSeconds seconds_;
  int analysisVertices_ = 0;
  int fallbacks_ = 0;
};

// Resets the kernel's peak-resident-memory mark of this process (VmHWM), so a later peakResidentMiB()
// measures from now on. Returns false where /proc/self/clear_refs is not writable.
inline bool resetPeakResident() {
  std::ofstream clear("/proc/self/clear_refs");
  clear << "5";
  clear.flush();
  return static_cast<bool>(clear);
}

// Peak resident memory since the last resetPeakResident() (VmHWM), MiB; getrusage's ru_maxrss (the peak of
// the whole process life) when /proc is not readable.
inline double peakResidentMiB() {
  std::ifstream status("/proc/self/status");
  std::string line;
  while (std::getline(status, line)) {
    if (line.rfind("VmHWM:", 0) == 0) return std::stod(line.substr(6)) / 1024.0;
  }
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  return static_cast<double>(usage.ru_maxrss) / 1024.0;
}

// getrusage's ru_maxrss: the peak resident memory of the whole process life so far, MiB.
inline double lifetimeMaxRssMiB() {
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  return static_cast<double>(usage.ru_maxrss) / 1024.0;
}

}  // namespace rigforge::bench
