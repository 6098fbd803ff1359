#pragma once

#include <benchmark/benchmark.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "../../tests/ik/ik_test_chains.hpp"
#include "rigforge/ik/chain_solver.hpp"

// The cold-start and tracking loops shared by the heuristic solver benchmarks.
namespace rigforge::bench {

inline float reachOf(const Skeleton& skeleton, const IkChain& chain, const Pose& pose) {
  const std::vector<Vec3> positions = computeJointPositions(skeleton, pose);
  float reach = 0.0f;
  for (size_t i = 0; i + 1 < chain.joints.size(); ++i) {
    reach += (positions[chain.joints[i + 1]] - positions[chain.joints[i]]).norm();
  }
  return reach;
}

// Cold start: every solve starts from the same bent pose; 256 seeded reachable targets in turn.
inline void runCold(benchmark::State& state, SolverKind kind, const SolverSettings& settings, int joints) {
  const Skeleton skeleton = testing::makeChainSkeleton(joints, 0.1f, 11);
  const IkChain chain = testing::chainOf(skeleton);
  const Pose start = testing::bentPose(skeleton, 111);
  std::vector<IkTarget> targets;
  for (unsigned t = 0; t < 256; ++t) targets.push_back(testing::reachableTarget(skeleton, chain, 1000u + t));
  std::unique_ptr<ChainSolver> solver = createSolver(kind, settings);
  if (!solver->bind(skeleton, chain).ok()) state.SkipWithError("bind failed");
  SolveParameters parameters;
  parameters.tolerance = 1e-3 * reachOf(skeleton, chain, start);
  Pose pose = start;
  size_t next = 0;
  long solves = 0, met = 0, iterations = 0;
  for (auto _ : state) {
    std::copy(start.local.begin(), start.local.end(), pose.local.begin());
    const Result<SolveResult> result = solver->solve(pose, targets[next], parameters);
    next = (next + 1) % targets.size();
    ++solves;
    if (result.ok()) {
      met += result->converged ? 1 : 0;
      iterations += result->iterations;
    }
    benchmark::DoNotOptimize(pose.local.data());
  }
  state.counters["success"] = static_cast<double>(met) / std::max(1L, solves);
  state.counters["iterations"] = static_cast<double>(iterations) / std::max(1L, solves);
}

// Tracking: the target moves along a smooth closed path around a point at 0.6 × reach, about 0.1 % of the
// reach per frame; each solve starts from the previous one's answer.
inline void runTracking(benchmark::State& state, SolverKind kind, const SolverSettings& settings,
                        int joints) {
  const Skeleton skeleton = testing::makeChainSkeleton(joints, 0.1f, 8);
  const IkChain chain = testing::chainOf(skeleton);
  Pose pose = testing::bentPose(skeleton, 108);
  const float reach = reachOf(skeleton, chain, pose);
  const std::vector<Vec3> positions = computeJointPositions(skeleton, pose);
  const Vec3 root = positions[chain.joints.front()];
  const Vec3 centre = root + 0.6f * reach * (positions[chain.joints.back()] - root).normalized();
  std::vector<IkTarget> targets(1024);
  for (size_t f = 0; f < targets.size(); ++f) {
    const float phase = 2.0f * 3.14159265f * static_cast<float>(f) / static_cast<float>(targets.size());
    targets[f].position =
        centre + 0.2f * reach * Vec3(std::sin(phase), std::cos(phase) - 1.0f, 0.3f * std::sin(2.0f * phase));
  }
  std::unique_ptr<ChainSolver> solver = createSolver(kind, settings);
  if (!solver->bind(skeleton, chain).ok()) state.SkipWithError("bind failed");
  SolveParameters parameters;
  parameters.tolerance = 1e-3 * reach;
  size_t next = 0;
  long solves = 0, met = 0, iterations = 0;
  for (auto _ : state) {
    const Result<SolveResult> result = solver->solve(pose, targets[next], parameters);
    next = (next + 1) % targets.size();
    ++solves;
    if (result.ok()) {
      met += result->converged ? 1 : 0;
      iterations += result->iterations;
    }
    benchmark::DoNotOptimize(pose.local.data());
  }
  state.counters["success"] = static_cast<double>(met) / std::max(1L, solves);
  state.counters["iterations"] = static_cast<double>(iterations) / std::max(1L, solves);
}

}  // namespace rigforge::bench
