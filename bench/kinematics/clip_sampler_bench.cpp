// Sampling a 65-joint clip (rotation and translation tracks on every joint, 30 keys per second) into a pose,
// single thread: forward playback at 60 Hz (the cursor fast path) and random access (binary search).
#include <benchmark/benchmark.h>

#include <random>

#include "../../tests/kinematics/synthetic_character.hpp"
#include "rigforge/kinematics/clip_sampler.hpp"

namespace rigforge {
namespace {

Character benchCharacter(bool translations = true) {
  testing::SyntheticOptions options;
  options.translationTracks = translations;
  options.joints = 63;  // plus the two-joint prop tree: 65 joints
  options.vertices = 0;
  options.frames = 301;  // 10 s
  return testing::makeSyntheticCharacter(options);
}

// Plays the clip forward at 60 Hz, the way a viewer or the retargeter walks through it.
void sampleForward(benchmark::State& state, bool translationTracks) {
  const Character character = benchCharacter(translationTracks);
  const Skeleton& skeleton = character.skeletons[0];
  ClipSampler sampler(skeleton, character.clips[0]);
  Pose pose = Pose::rest(skeleton);
  const float end = character.clips[0].endTime();
  float time = 0.0f;
  for (auto _ : state) {
    sampler.sample(time, pose);
    benchmark::DoNotOptimize(pose.local.data());
    benchmark::ClobberMemory();
    time += 1.0f / 60.0f;
    if (time > end) time = 0.0f;
  }
  state.counters["joints"] = skeleton.jointCount();
}

void BM_SampleClip65Forward(benchmark::State& state) { sampleForward(state, true); }
BENCHMARK(BM_SampleClip65Forward);

// The same clip with a translation track on the root only (as in BVH files): rotations dominate.
void BM_SampleClip65ForwardRotationsOnly(benchmark::State& state) { sampleForward(state, false); }
BENCHMARK(BM_SampleClip65ForwardRotationsOnly);

void BM_SampleClip65Random(benchmark::State& state) {
  const Character character = benchCharacter();
  const Skeleton& skeleton = character.skeletons[0];
  ClipSampler sampler(skeleton, character.clips[0]);
  Pose pose = Pose::rest(skeleton);
  std::mt19937 random(5);
  std::uniform_real_distribution<float> clock(0.0f, character.clips[0].endTime());
  std::vector<float> times(1024);
  for (float& time : times) time = clock(random);
  size_t next = 0;
  for (auto _ : state) {
    sampler.sample(times[next++ & 1023], pose);
    benchmark::DoNotOptimize(pose.local.data());
    benchmark::ClobberMemory();
  }
  state.counters["joints"] = skeleton.jointCount();
}
BENCHMARK(BM_SampleClip65Random);

}  // namespace
}  // namespace rigforge

BENCHMARK_MAIN();
