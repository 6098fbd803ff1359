// µs per solve of the Jacobian-family solvers on a 10-joint chain (targets: DLS ≤ 12 µs cold start,
// ≤ 1.5 µs per frame tracking), tolerance 1e-3 of the chain's reach. Cold: seeded reachable targets, each
// solved from a bent start pose. Tracking: a target moving a little each frame along a smooth closed path,
// each solve warm-started from the previous frame's solution. Counters give the success rate and mean
// iterations over the solves the benchmark ran.
#include <benchmark/benchmark.h>

#include <cmath>
#include <random>
#include <vector>

#include "rigforge/ik/chain_solver.hpp"
#include "rigforge/kinematics/forward_kinematics.hpp"

namespace rigforge {
namespace {

constexpr int kJoints = 10;
constexpr float kBone = 0.1f;
constexpr int kTargets = 256;

// An unbranched chain of `kJoints` joints under one lead joint, bones along +Y with seeded small rest turns.
Skeleton makeChain() {
  std::mt19937 rng(1);
  std::uniform_real_distribution<float> angle(-0.3f, 0.3f);
  Skeleton skeleton;
  int parent = skeleton.addJoint("lead", kNoParent, Transform{Vec3(0.0f, 1.0f, 0.0f)});
  for (int i = 0; i < kJoints; ++i) {
    Transform rest;
    rest.translation = Vec3(0.0f, i == 0 ? 0.05f : kBone, 0.0f);
    rest.rotation =
        Quat(Eigen::AngleAxisf(angle(rng), Vec3::UnitX()) * Eigen::AngleAxisf(angle(rng), Vec3::UnitZ()));
    parent = skeleton.addJoint("j" + std::to_string(i), parent, rest);
  }
  return skeleton;
}

IkChain chainOf(const Skeleton& skeleton) {
  IkChain chain;
  for (int joint = 1; joint < skeleton.jointCount(); ++joint) chain.joints.push_back(joint);
  return chain;
}

// The rest pose with every chain joint turned by a seeded rotation of up to `maxAngle` radians.
Pose randomPose(const Skeleton& skeleton, unsigned seed, float maxAngle) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<float> component(-1.0f, 1.0f);
  std::uniform_real_distribution<float> amount(0.0f, maxAngle);
  Pose pose = Pose::rest(skeleton);
  for (int joint = 1; joint < skeleton.jointCount(); ++joint) {
    Vec3 axis(component(rng), component(rng), component(rng));
    if (axis.norm() < 1e-3f) axis = Vec3::UnitX();
    pose.local[joint].rotation =
        (pose.local[joint].rotation * Quat(Eigen::AngleAxisf(amount(rng), axis.normalized()))).normalized();
  }
  return pose;
}

SolveParameters parametersFor() {
  SolveParameters parameters;
  parameters.tolerance = 1e-3 * kBone * (kJoints - 1);
  return parameters;
}

void addCounters(benchmark::State& state, long solves, long converged, long iterations) {
  state.counters["success"] = solves > 0 ? static_cast<double>(converged) / solves : 0.0;
  state.counters["iterations"] = solves > 0 ? static_cast<double>(iterations) / solves : 0.0;
  state.counters["us_per_solve"] = benchmark::Counter(
      static_cast<double>(solves), benchmark::Counter::kIsRate | benchmark::Counter::kInvert,
      benchmark::Counter::kIs1000);
}

void coldStart(benchmark::State& state, SolverKind kind) {
  const Skeleton skeleton = makeChain();
  const IkChain chain = chainOf(skeleton);
  auto solver = createSolver(kind);
  if (!solver->bind(skeleton, chain)) {
    state.SkipWithError("bind failed");
    return;
  }
  std::vector<Pose> starts;
  std::vector<IkTarget> targets;
  for (unsigned t = 0; t < kTargets; ++t) {
    starts.push_back(randomPose(skeleton, t + 1, 0.6f));
    IkTarget target;
    target.position = computeJointPositions(skeleton, randomPose(skeleton, 7919u * t + 13u, 1.2f)).back();
    targets.push_back(target);
  }
  const SolveParameters parameters = parametersFor();
  Pose pose = starts[0];
  long solves = 0, converged = 0, iterations = 0;
  for (auto _ : state) {
    const int t = static_cast<int>(solves % kTargets);
    pose.local = starts[t].local;
    const Result<SolveResult> result = solver->solve(pose, targets[t], parameters);
    benchmark::DoNotOptimize(pose.local.data());
    ++solves;
    converged += result.ok() && result->converged ? 1 : 0;
    iterations += result.ok() ? result->iterations : 0;
  }
  addCounters(state, solves, converged, iterations);
}

void tracking(benchmark::State& state, SolverKind kind) {
  const Skeleton skeleton = makeChain();
  const IkChain chain = chainOf(skeleton);
  auto solver = createSolver(kind);
  if (!solver->bind(skeleton, chain)) {
    state.SkipWithError("bind failed");
    return;
  }
  // A closed path of 600 frames inside the reach; about 2 mm per frame.
  constexpr int kFrames = 600;
  const Vec3 root = computeJointPositions(skeleton, Pose::rest(skeleton))[1];
  std::vector<IkTarget> path(kFrames);
  for (int f = 0; f < kFrames; ++f) {
    const float phase = 2.0f * 3.14159265f * f / kFrames;
    path[f].position =
        root + Vec3(0.3f * std::cos(phase), 0.55f + 0.1f * std::sin(2.0f * phase), 0.3f * std::sin(phase));
  }
  const SolveParameters parameters = parametersFor();
  Pose pose = randomPose(skeleton, 3, 0.3f);
  // Settle on the first frame so the measured loop is pure tracking.
  for (int warm = 0; warm < 3; ++warm)
    benchmark::DoNotOptimize(solver->solve(pose, path[0], parameters).ok());
  long solves = 0, converged = 0, iterations = 0;
  for (auto _ : state) {
    const Result<SolveResult> result = solver->solve(pose, path[solves % kFrames], parameters);
    benchmark::DoNotOptimize(pose.local.data());
    ++solves;
    converged += result.ok() && result->converged ? 1 : 0;
    iterations += result.ok() ? result->iterations : 0;
  }
  addCounters(state, solves, converged, iterations);
}

BENCHMARK_CAPTURE(coldStart, dls, SolverKind::kDampedLeastSquares)->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(coldStart, sdls, SolverKind::kSelectivelyDamped)->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(coldStart, pseudo_inverse, SolverKind::kPseudoInverse)->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(coldStart, transpose, SolverKind::kJacobianTranspose)->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(tracking, dls, SolverKind::kDampedLeastSquares)->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(tracking, sdls, SolverKind::kSelectivelyDamped)->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(tracking, pseudo_inverse, SolverKind::kPseudoInverse)->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(tracking, transpose, SolverKind::kJacobianTranspose)->Unit(benchmark::kMicrosecond);

}  // namespace
}  // namespace rigforge

BENCHMARK_MAIN();
