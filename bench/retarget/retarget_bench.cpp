// Retarget throughput: a 65-joint humanoid (seven-joint spine, arms with forearm twist joints,
// five-joint legs, five three-joint fingers per hand) retargeted onto a differently proportioned copy with
// four limb chains plus spine IK and foot contacts, single core and as a batch over threads; and the full
// CMU 01_01 clip onto BCN_Epileptic end to end (load, analyse and match, retarget, write a GLB).
#include <benchmark/benchmark.h>

#include <filesystem>
#include <thread>

#include "../../tests/support/humanoid_skeleton.hpp"
#include "../../tests/support/synthetic_motion.hpp"
#include "rigforge/armature/armature_analysis.hpp"
#include "rigforge/armature/skeleton_matching.hpp"
#include "rigforge/io/character_file.hpp"
#include "rigforge/retarget/clip_bake.hpp"
#include "rigforge/retarget/retarget_side.hpp"
#include "rigforge/retarget/retargeter.hpp"

namespace rigforge {
namespace {

struct Humanoids {
  Skeleton source;
  Skeleton target;
  Retargeter retargeter;
};

Humanoids& humanoids() {
  static Humanoids* made = [] {
    testing::HumanoidSpec shape;
    shape.jitter = 0.0f;
    shape.spineJoints = 7;
    shape.armTwistJoints = 2;
    shape.hipJoints = true;
    shape.naming = testing::Naming::kMeaningless;
    testing::HumanoidSpec other = shape;
    other.scale = 0.85f;
    other.legLength = 1.15f;
    Skeleton source = testing::makeHumanoid(shape);
    Skeleton target = testing::makeHumanoid(other);
    const ArmatureAnalysis a = *analyzeSkeleton(source);
    const ArmatureAnalysis b = *analyzeSkeleton(target);
    Retargeter retargeter = *Retargeter::create(source, a, target, b, matchSkeletons(a, b));
    return new Humanoids{std::move(source), std::move(target), std::move(retargeter)};
  }();
  return *made;
}

void BM_RetargetFrames(benchmark::State& state) {
  Humanoids& h = humanoids();
  const int frames = static_cast<int>(state.range(0));
  const AnimationClip clip = testing::makeMotion(h.source, frames, 3);
  state.counters["joints"] = h.source.jointCount();
  state.counters["chains"] = static_cast<double>(h.retargeter.chains().size());
  for (auto _ : state) {
    Result<RetargetResult> result = h.retargeter.run(clip);
    benchmark::DoNotOptimize(result);
  }
  state.SetItemsProcessed(state.iterations() * frames);
  state.counters["frames/s"] =
      benchmark::Counter(static_cast<double>(state.iterations() * frames), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_RetargetFrames)
    ->Arg(500)
    ->Arg(2000)
    ->Arg(8000)
    ->Arg(32000)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

// Growth with the skeleton: 2 000 frames onto a differently proportioned copy, from the plainest humanoid of
// the test support (three spine joints, no fingers, twist or end sites) to one with seven spine joints, two
// twist joints per forearm, hip-offset joints, fingers and end sites. Argument: the variant, 0–4.
void BM_RetargetJoints(benchmark::State& state) {
  testing::HumanoidSpec shape;
  shape.jitter = 0.0f;
  shape.fingers = false;
  shape.endSites = false;
  const int variant = static_cast<int>(state.range(0));
  if (variant >= 1) shape.endSites = true;
  if (variant >= 2) shape.fingers = true;
  if (variant >= 3) shape.spineJoints = 7, shape.armTwistJoints = 2, shape.hipJoints = true;
  if (variant >= 4) shape.tail = true;
  testing::HumanoidSpec other = shape;
  other.scale = 0.85f;
  other.legLength = 1.15f;
  const Skeleton source = testing::makeHumanoid(shape);
  const Skeleton target = testing::makeHumanoid(other);
  const ArmatureAnalysis a = *analyzeSkeleton(source);
  const ArmatureAnalysis b = *analyzeSkeleton(target);
  const Retargeter retargeter = *Retargeter::create(source, a, target, b, matchSkeletons(a, b));
  const int frames = 2000;
  const AnimationClip clip = testing::makeMotion(source, frames, 3);
  for (auto _ : state) benchmark::DoNotOptimize(retargeter.run(clip));
  state.counters["joints"] = target.jointCount();
  state.counters["frames/s"] =
      benchmark::Counter(static_cast<double>(state.iterations() * frames), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_RetargetJoints)->DenseRange(0, 4)->Unit(benchmark::kMillisecond)->UseRealTime();

// A batch of clips, one thread each: total frames per second of wall time.
void BM_RetargetBatch(benchmark::State& state) {
  Humanoids& h = humanoids();
  const int threads = static_cast<int>(state.range(0));
  const int frames = 2000;
  std::vector<AnimationClip> clips;
  for (int i = 0; i < threads; ++i)
    clips.push_back(testing::makeMotion(h.source, frames, 100 + static_cast<unsigned>(i)));
  for (auto _ : state) {
    std::vector<std::thread> workers;
    for (int i = 0; i < threads; ++i)
      workers.emplace_back(
          [&, i] { benchmark::DoNotOptimize(h.retargeter.run(clips[static_cast<size_t>(i)])); });
    for (std::thread& worker : workers) worker.join();
  }
  state.counters["frames/s"] = benchmark::Counter(static_cast<double>(state.iterations() * frames * threads),
                                                  benchmark::Counter::kIsRate);
}
BENCHMARK(BM_RetargetBatch)->Arg(1)->Arg(2)->Arg(4)->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_EndToEndCmuOntoBcn(benchmark::State& state) {
  const std::string models = RIGFORGE_MODELS_DIR;
  const std::string output =
      (std::filesystem::temp_directory_path() / "rigforge_bench_01_01_on_bcn.glb").string();
  for (auto _ : state) {
    Character source = *loadCharacter(models + "/BVH/01_01.bvh");
    Character target = *loadCharacter(models + "/X/BCN_Epileptic.X");
    const int targetSkeleton = mainSkeletonIndex(target);
    const ArmatureAnalysis a = *analyzeArmature(source, 0);
    const ArmatureAnalysis b = *analyzeArmature(target, targetSkeleton);
    const Retargeter retargeter =
        *Retargeter::create(source.skeletons[0], a, target.skeletons[static_cast<size_t>(targetSkeleton)], b,
                            matchSkeletons(a, b));
    RetargetResult result = *retargeter.run(source.clips[0], targetSkeleton);
    state.counters["frames"] = result.record.frames;
    if (!saveCharacter(withRetargetedClip(std::move(target), std::move(result.clip), false), output).ok())
      state.SkipWithError("could not write the GLB");
  }
  std::filesystem::remove(output);
}
BENCHMARK(BM_EndToEndCmuOntoBcn)->Unit(benchmark::kMillisecond)->Iterations(3)->UseRealTime();

// The work `rigforge retarget 01_01.bvh --target BCN_Epileptic.X` reports its µs per frame for: the run alone
// (steps 1–8) on both sides' reference poses with the target's skinned hull, as retargetCharacter sets it up.
void BM_RetargetCmuOntoBcnAsTheCli(benchmark::State& state) {
  const std::string models = RIGFORGE_MODELS_DIR;
  static const Character source = *loadCharacter(models + "/BVH/01_01.bvh");
  static const Character target = *loadCharacter(models + "/X/BCN_Epileptic.X");
  static const RetargetSide sourceSide = *prepareRetargetSide(source, 0, &source.clips[0], {}, "source");
  static const RetargetSide targetSide = *prepareRetargetSide(target, -1, nullptr, {}, "target");
  static const Retargeter retargeter = *Retargeter::create(
      sourceSide.reference, targetSide.reference,
      matchSkeletons(sourceSide.reference.analysis, targetSide.reference.analysis), {}, targetSide.hull);
  int frames = 0;
  for (auto _ : state) {
    Result<RetargetResult> result = retargeter.run(source.clips[0], targetSide.skeleton);
    frames = result->record.frames;
    benchmark::DoNotOptimize(result);
  }
  state.counters["us/frame"] = benchmark::Counter(static_cast<double>(state.iterations() * frames),
                                                  benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}
BENCHMARK(BM_RetargetCmuOntoBcnAsTheCli)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace
}  // namespace rigforge

BENCHMARK_MAIN();
