#pragma once

#include <string>
#include <vector>

#include "rigforge/core/result.hpp"
#include "rigforge/core/skeleton.hpp"
#include "rigforge/ik/chain_solver.hpp"
#include "rigforge/ik/ik_chain.hpp"
#include "rigforge/ik/ik_target.hpp"

namespace rigforge {

// The target sets of the IK comparison.
enum class IkTargetSet {
  kReachable,    // random targets inside the reach, cold start from a bent pose
  kUnreachable,  // the same directions beyond the reach (1.2–2× it), cold start from the bent pose
  kTracking,     // a target drifting a little each frame, each solve warm-started from the previous one
};

const char* toString(IkTargetSet set);

// One benchmark chain: a skeleton that is a single unbranched chain of ball joints along its bones (rest
// rotations identity, random bone lengths and directions from a seed), and the IkChain over all its joints.
struct IkBenchChain {
  Skeleton skeleton;
  IkChain chain;
  double reach = 0.0;  // sum of the bone lengths, metres
};

// One solve to run: the pose to start from (ignored by tracking cases after the first, which warm-start)
// and the target position.
struct IkBenchCase {
  Pose start;
  Vec3 target = Vec3::Zero();  // model space, metres
};

// A chain of `joints` joints (≥ 2; bone lengths 0.05–0.3 m) from `seed`.
IkBenchChain makeBenchChain(int joints, unsigned seed);
// `count` cases of `set` for `chain` from `seed` (tracking: `count` consecutive frames).
std::vector<IkBenchCase> makeBenchCases(const IkBenchChain& chain, IkTargetSet set, int count, unsigned seed);

// How one solver did on one set.
struct IkSolverStats {
  std::string solver;  // toString(SolverKind), "kdl-lma" or "kdl-nr-jl"
  IkTargetSet set = IkTargetSet::kReachable;
  int joints = 0;
  int solves = 0;
  double successRate = 0.0;  // fraction of solves within tolerance (unreachable: of the closest distance)
  double meanIterations = 0.0;
  double p95Iterations = 0.0;
  double microsecondsPerSolve = 0.0;  // steady_clock, the fastest repetition over all cases, per solve
  double meanError = 0.0;      // final effector distance to the target (unreachable: beyond the closest), m
  double medianError = 0.0;    // the same distance's median over the solves, m
  double p95Error = 0.0;       // its 95th percentile, m
  double maxError = 0.0;       // its largest value, m
  double ratioToKdlLma = 0.0;  // KDL LMA's µs per solve ÷ this solver's on the same set (0 when not run)
};

// What one measurement runs: tolerance as a fraction of the chain's reach, iteration budget, timing
// repetitions over the whole case list.
struct IkMeasureOptions {
  double toleranceFraction = 1e-3;
  int maxIterations = 50;  // our solvers (KDL keeps its own default budget, see the implementation)
  int repetitions = 5;
};

// Runs one of our solvers over `cases`; an error when it cannot bind the chain (two-bone needs 3 joints).
Result<IkSolverStats> measureSolver(SolverKind kind, const IkBenchChain& chain, IkTargetSet set,
                                    const std::vector<IkBenchCase>& cases, const IkMeasureOptions& options);

// The orocos KDL solvers measured on the same chains (each ball joint as RotX·RotY·RotZ).
enum class KdlSolver {
  kLma,   // ChainIkSolverPos_LMA, task-space weights L = (1, 1, 1, 0, 0, 0): position only
  kNrJl,  // ChainIkSolverPos_NR_JL with the pseudo-inverse velocity solver and a free 3-axis wrist at the tip
};
Result<IkSolverStats> measureKdl(KdlSolver solver, const IkBenchChain& chain, IkTargetSet set,
                                 const std::vector<IkBenchCase>& cases, const IkMeasureOptions& options);

// The whole comparison: every solver kind and both KDL solvers on every set and chain length.
struct IkComparisonOptions {
  std::vector<int> chainLengths = {2, 3, 5, 10, 30};
  int casesPerSet = 200;  // targets per set (tracking: frames)
  IkMeasureOptions measure;
  bool includeKdl = true;
  unsigned seed = 2024;

  // The small configuration of `rigforge bench-ik --quick` and the tests.
  static IkComparisonOptions quick();
};

struct IkComparison {
  IkComparisonOptions options;
  std::vector<IkSolverStats> rows;   // by set, then chain length, then solver
  std::vector<std::string> skipped;  // "two-bone on 5 joints: ..." for solvers that cannot take a chain
};

IkComparison runIkComparison(const IkComparisonOptions& options);

// A fixed-width table, one row per (set, joints, solver).
std::string ikComparisonToTable(const IkComparison& comparison);
// {"options": {...}, "rows": [{"solver", "set", "joints", "solves", "successRate", "meanIterations",
// "p95Iterations", "microsecondsPerSolve", "meanError", "ratioToKdlLma"}], "skipped": [...]}
std::string ikComparisonToJson(const IkComparison& comparison);

}  // namespace rigforge
