// Forward kinematics of a 65-joint pose (the size of a Mixamo humanoid), single thread.
#include <benchmark/benchmark.h>

#include "../../tests/kinematics/synthetic_character.hpp"
#include "rigforge/kinematics/forward_kinematics.hpp"

namespace rigforge {
namespace {

void BM_ForwardKinematics65(benchmark::State& state) {
  testing::SyntheticOptions options;
  options.joints = 63;  // plus the two-joint prop tree: 65 joints
  options.vertices = 0;
  const Character character = testing::makeSyntheticCharacter(options);
  const Skeleton& skeleton = character.skeletons[0];
  const Pose pose = samplePose(skeleton, character.clips[0], 0.5f);
  std::vector<Mat4> model(static_cast<size_t>(skeleton.jointCount()));
  const ForwardKinematicsJob job{skeleton.parents, pose.local, model};
  if (!job.validate().ok()) state.SkipWithError("invalid job");
  for (auto _ : state) {
    job.run();
    benchmark::DoNotOptimize(model.data());
    benchmark::ClobberMemory();
  }
  state.counters["joints"] = skeleton.jointCount();
  state.counters["joints/s"] = benchmark::Counter(static_cast<double>(skeleton.jointCount()),
                                                  benchmark::Counter::kIsIterationInvariantRate);
}
BENCHMARK(BM_ForwardKinematics65);

}  // namespace
}  // namespace rigforge

BENCHMARK_MAIN();
