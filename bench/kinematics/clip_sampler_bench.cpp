// Sampling a 65-joint clip (rotation and translation tracks on every joint, 30 keys per second) into a pose,
// single thread: forward playback at 60 Hz (the cursor fast path) and random access (binary search).
#include <benchmark/benchmark.h>

#include <cmath>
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

// The benchmark clip's rotation keys (random, up to 69° apart) replaced by motion like captured motion's:
// each joint swings about its own axis by up to 30° at 0.5–2 Hz, so keys 1/30 s apart differ by at most about
// 6°.
void makeRotationsSmooth(Character& character) {
  std::mt19937 random(9);
  std::uniform_real_distribution<float> unit(0.0f, 1.0f);
  const Skeleton& skeleton = character.skeletons[0];
  for (JointTracks& tracks : character.clips[0].tracks) {
    const Quat rest = skeleton.restPose[static_cast<size_t>(tracks.joint)].rotation;
    const Vec3 axis = Vec3(unit(random) - 0.5f, unit(random) - 0.5f, unit(random) - 0.5f).normalized();
    const float hertz = 0.5f + 1.5f * unit(random);
    const float phase = 6.2831853f * unit(random);
    for (size_t k = 0; k < tracks.rotation.values.size(); ++k) {
      const float angle = 0.5236f * std::sin(6.2831853f * hertz * tracks.rotation.times[k] + phase);
      tracks.rotation.values[k] = rest * Quat(Eigen::AngleAxisf(angle, axis));
    }
  }
}

// Plays the clip forward at 60 Hz, the way a viewer or the retargeter walks through it.
void sampleForward(benchmark::State& state, bool translationTracks, bool smooth = false) {
  Character character = benchCharacter(translationTracks);
  if (smooth) makeRotationsSmooth(character);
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

// The same clip with captured-like rotation keys (a few degrees apart), as a real clip has them.
void BM_SampleClip65ForwardSmooth(benchmark::State& state) { sampleForward(state, true, true); }
BENCHMARK(BM_SampleClip65ForwardSmooth);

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
