#include <gtest/gtest.h>

#include "jacobian_test_util.hpp"

namespace rigforge {
namespace {

// One row of the convergence table: a method, a chain length, the iteration budget and the success rate
// it must reach on seeded random reachable targets at tolerance 1e-3 × reach, cold started from a bent pose.
struct ConvergenceCase {
  SolverKind kind;
  int joints;
  int maxIterations;
  double minSuccess;  // fraction of targets converged
  int targets;
  bool adaptiveDamping = false;
};

std::string caseName(const ::testing::TestParamInfo<ConvergenceCase>& test) {
  return testing::kindName(test.param.kind) + (test.param.adaptiveDamping ? "_adaptive_" : "_") +
         std::to_string(test.param.joints) + "_joints";
}

class JacobianConvergence : public ::testing::TestWithParam<ConvergenceCase> {};

// Fraction of `targets` seeded reachable targets solved; with `orientation`, each target also asks for the
// effector orientation of the random pose it came from.
double successRate(const ConvergenceCase& c, bool orientation, unsigned seedBase) {
  const Skeleton skeleton = testing::makeChainSkeleton(c.joints, 0.1f, seedBase);
  const IkChain chain = testing::chainOf(skeleton);
  SolverSettings settings;
  settings.adaptiveDamping = c.adaptiveDamping;
  auto solver = testing::boundSolver(c.kind, skeleton, chain, settings);
  if (solver == nullptr) return 0.0;
  int converged = 0;
  for (int t = 0; t < c.targets; ++t) {
    const unsigned seed = seedBase * 1000u + static_cast<unsigned>(t);
    Pose pose = testing::bentPose(skeleton, seed);
    IkTarget target = testing::reachableTarget(skeleton, chain, seed);
    if (orientation) {
      const Pose source = testing::bentPose(skeleton, seed * 7919u + 13u, 1.2f);
      target.orientation = testing::effectorOrientation(skeleton, chain, source);
    }
    SolveParameters parameters;
    parameters.maxIterations = c.maxIterations;
    parameters.tolerance = 1e-3 * testing::chainReach(skeleton, chain, pose);
    parameters.orientationTolerance = 1e-3;
    const Result<SolveResult> result = solver->solve(pose, target, parameters);
    if (!result.ok() || !testing::allFinite(pose)) return 0.0;
    const Vec3 effector = testing::chainPositions(skeleton, chain, pose).back();
    const bool reallyThere = (effector - target.position).norm() <= parameters.tolerance + 1e-5;
    converged += result->converged && reallyThere ? 1 : 0;
  }
  return static_cast<double>(converged) / c.targets;
}

TEST_P(JacobianConvergence, ReachesRandomReachablePositionTargets) {
  const ConvergenceCase& c = GetParam();
  EXPECT_GE(successRate(c, false, 3), c.minSuccess);
}

// Budgets and rates are the ones measured on these sets: pseudo-inverse, DLS and SDLS within 50 iterations
// (≥ 99.5% on 10 joints, the target). DLS with the default fixed λ = 0.05 m is slow on the short
// 3-joint chain (0.2 m reach) when the target lies near full extension, where λ swamps the small singular
// value: about 90% there, 100% with adaptive damping. The transpose method needs far more iterations on
// short chains near full extension (up to ~2000).
const ConvergenceCase kPositionCases[] = {
    {SolverKind::kDampedLeastSquares, 2, 50, 0.995, 200},
    {SolverKind::kDampedLeastSquares, 3, 50, 0.85, 200},
    {SolverKind::kDampedLeastSquares, 3, 50, 0.995, 200, true},
    {SolverKind::kDampedLeastSquares, 5, 50, 0.995, 400},
    {SolverKind::kDampedLeastSquares, 10, 50, 0.995, 1000},
    {SolverKind::kDampedLeastSquares, 10, 50, 0.995, 1000, true},
    {SolverKind::kDampedLeastSquares, 30, 50, 0.995, 200},
    {SolverKind::kSelectivelyDamped, 2, 50, 0.995, 200},
    {SolverKind::kSelectivelyDamped, 3, 50, 0.995, 200},
    {SolverKind::kSelectivelyDamped, 5, 50, 0.995, 400},
    {SolverKind::kSelectivelyDamped, 10, 50, 0.995, 1000},
    {SolverKind::kSelectivelyDamped, 30, 50, 0.995, 200},
    {SolverKind::kPseudoInverse, 2, 50, 0.995, 200},
    {SolverKind::kPseudoInverse, 3, 50, 0.995, 200},
    {SolverKind::kPseudoInverse, 5, 50, 0.995, 400},
    {SolverKind::kPseudoInverse, 10, 50, 0.995, 1000},
    {SolverKind::kPseudoInverse, 30, 50, 0.995, 200},
    {SolverKind::kJacobianTranspose, 2, 50, 0.995, 200},
    {SolverKind::kJacobianTranspose, 3, 2000, 0.995, 200},
    {SolverKind::kJacobianTranspose, 5, 2000, 0.995, 200},
    {SolverKind::kJacobianTranspose, 10, 500, 0.995, 200},
    {SolverKind::kJacobianTranspose, 30, 500, 0.985, 100},  // 0.99–1.0 measured, by compiler
};

INSTANTIATE_TEST_SUITE_P(Position, JacobianConvergence, ::testing::ValuesIn(kPositionCases), caseName);

class JacobianOrientation : public ::testing::TestWithParam<ConvergenceCase> {};

TEST_P(JacobianOrientation, ReachesPositionAndOrientationTargets) {
  const ConvergenceCase& c = GetParam();
  EXPECT_GE(successRate(c, true, 5), c.minSuccess);
}

const ConvergenceCase kOrientationCases[] = {
    {SolverKind::kDampedLeastSquares, 2, 50, 0.99, 200},
    {SolverKind::kDampedLeastSquares, 5, 50, 0.99, 200},
    {SolverKind::kDampedLeastSquares, 10, 50, 0.99, 200},
    {SolverKind::kSelectivelyDamped, 2, 50, 0.99, 200},
    {SolverKind::kSelectivelyDamped, 5, 200, 0.99, 200},  // ~95% within 50: γ clamps slow it down
    {SolverKind::kSelectivelyDamped, 10, 50, 0.99, 200},
    {SolverKind::kPseudoInverse, 2, 50, 0.99, 200},
    {SolverKind::kPseudoInverse, 5, 50, 0.99, 200},
    {SolverKind::kPseudoInverse, 10, 50, 0.99, 200},
    {SolverKind::kJacobianTranspose, 2, 50, 0.99, 200},
    {SolverKind::kJacobianTranspose, 10, 2000, 0.95, 200},
};

INSTANTIATE_TEST_SUITE_P(Orientation, JacobianOrientation, ::testing::ValuesIn(kOrientationCases), caseName);

TEST(JacobianDamping, AdaptiveDampingConvergesInFewerIterations) {
  const Skeleton skeleton = testing::makeChainSkeleton(10, 0.1f, 4);
  const IkChain chain = testing::chainOf(skeleton);
  SolverSettings adaptive;
  adaptive.adaptiveDamping = true;
  adaptive.damping = 0.1;
  SolverSettings fixed = adaptive;
  fixed.adaptiveDamping = false;
  auto a = testing::boundSolver(SolverKind::kDampedLeastSquares, skeleton, chain, adaptive);
  auto f = testing::boundSolver(SolverKind::kDampedLeastSquares, skeleton, chain, fixed);
  long adaptiveIterations = 0;
  long fixedIterations = 0;
  for (unsigned seed = 1; seed <= 100; ++seed) {
    const IkTarget target = testing::reachableTarget(skeleton, chain, seed);
    SolveParameters parameters;
    parameters.maxIterations = 200;
    parameters.tolerance = 1e-4;
    Pose pa = testing::bentPose(skeleton, seed);
    Pose pf = pa;
    const Result<SolveResult> ra = a->solve(pa, target, parameters);
    const Result<SolveResult> rf = f->solve(pf, target, parameters);
    ASSERT_TRUE(ra.ok() && rf.ok());
    adaptiveIterations += ra->iterations;
    fixedIterations += rf->iterations;
  }
  EXPECT_LT(adaptiveIterations, fixedIterations);
}

}  // namespace
}  // namespace rigforge
