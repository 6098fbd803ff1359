#include <gtest/gtest.h>

#include <cmath>

#include "ccd_robustness_suite.hpp"

// The tests of the heuristic solvers' robustness suite, defined once; ccd_solver_test.cpp,
// fabrik_solver_test.cpp, hybrid_solver_test.cpp and two_bone_solver_test.cpp instantiate them.
namespace rigforge::testing {

TEST_P(HeuristicRobustness, UnreachableTargetGivesAStraightChainThatStaysPut) {
  for (unsigned seed = 1; seed <= 20; ++seed) {
    BoundSolver bound = bind(seed);
    const float reach = reachOf(bound, bound.start);
    const IkTarget target = targetAtDistance(rootOf(bound, bound.start), reach, 1.5f, seed);
    Pose pose;
    const SolveResult result = solveFromStart(bound, target, pose);
    ASSERT_TRUE(allFinite(pose));
    EXPECT_FALSE(result.reachable);
    EXPECT_FALSE(result.converged);
    EXPECT_LT(largestBendFrom(bound, pose, target.position), 1e-4) << "seed " << seed;
    EXPECT_NEAR(result.positionError, 0.5 * reach, 1e-4 * reach);
    // Solving again from the straight answer, and for a target that moves a little, changes nothing but
    // the direction: no spinning about the line, no oscillation.
    Pose again = pose;
    ASSERT_TRUE(bound.solver->solve(again, target, {}).ok());
    for (int joint : bound.chain.joints) {
      EXPECT_LT(again.local[joint].rotation.angularDistance(pose.local[joint].rotation), 1e-4f);
    }
    IkTarget moved = target;
    moved.position += Vec3(1e-3f, 0.0f, 0.0f);
    Pose next = pose;
    ASSERT_TRUE(bound.solver->solve(next, moved, {}).ok());
    for (int joint : bound.chain.joints) {
      EXPECT_LT(next.local[joint].rotation.angularDistance(pose.local[joint].rotation), 0.05f);
    }
  }
}

TEST_P(HeuristicRobustness, TargetExactlyAtReachIsMet) {
  for (unsigned seed = 1; seed <= 10; ++seed) {
    BoundSolver bound = bind(seed);
    const float reach = reachOf(bound, bound.start);
    const IkTarget target = targetAtDistance(rootOf(bound, bound.start), reach, 1.0f, seed);
    Pose pose;
    const SolveResult result = solveFromStart(bound, target, pose);
    ASSERT_TRUE(allFinite(pose));
    EXPECT_LT(result.positionError, 1e-4) << "seed " << seed;
    EXPECT_LT((effectorOf(bound, pose) - target.position).norm(), 1e-4f);
    EXPECT_LT(largestBendFrom(bound, pose, target.position), 1e-2);
  }
}

TEST_P(HeuristicRobustness, TargetAtTheChainRootStaysFinite) {
  for (unsigned seed = 1; seed <= 10; ++seed) {
    BoundSolver bound = bind(seed);
    IkTarget target;
    target.position = rootOf(bound, bound.start);
    Pose pose;
    const SolveResult result = solveFromStart(bound, target, pose);
    ASSERT_TRUE(allFinite(pose));
    EXPECT_TRUE(result.reachable);
    // Equal bones fold back onto the root; three joints (two equal bones) reach it exactly.
    EXPECT_LT(result.positionError, 5e-3 * reachOf(bound, bound.start)) << "seed " << seed;
    EXPECT_NEAR((effectorOf(bound, pose) - target.position).norm(), result.positionError, 1e-5);
  }
}

TEST_P(HeuristicRobustness, ZeroLengthBonesGiveNoNaN) {
  for (unsigned seed = 1; seed <= 10; ++seed) {
    Skeleton skeleton = makeChainSkeleton(GetParam().joints, 0.1f, seed);
    IkChain chain = chainOf(skeleton);
    // The middle joint sits on its parent: a zero-length bone inside the chain.
    skeleton.restPose[chain.joints[chain.joints.size() / 2]].translation = Vec3::Zero();
    Pose start = bentPose(skeleton, seed + 100);
    BoundSolver bound = bindSolver(GetParam().kind, GetParam().settings, skeleton, chain, start);
    for (const float factor : {0.0f, 0.5f, 1.0f, 2.0f}) {
      const IkTarget target = targetAtDistance(rootOf(bound, start), reachOf(bound, start), factor, seed);
      Pose pose;
      const SolveResult result = solveFromStart(bound, target, pose);
      ASSERT_TRUE(allFinite(pose)) << "factor " << factor;
      EXPECT_TRUE(std::isfinite(result.positionError));
    }
    // With three joints the chain has one real bone: only targets on its sphere are reachable.
    const IkTarget target =
        GetParam().joints == 3 ? reachableTarget(skeleton, chain, seed) : insideTarget(bound, seed);
    Pose pose;
    const SolveResult result = solveFromStart(bound, target, pose, relativeTolerance(bound));
    ASSERT_TRUE(allFinite(pose));
    EXPECT_TRUE(result.converged) << "seed " << seed << " error " << result.positionError;
  }
}

TEST_P(HeuristicRobustness, SingleJointChainTurnsOnlyForAnOrientation) {
  const SolverSettings& settings = GetParam().settings;
  if (GetParam().kind == SolverKind::kTwoBone ||
      (GetParam().kind == SolverKind::kHybrid &&
       (settings.hybridFirst == SolverKind::kTwoBone || settings.hybridSecond == SolverKind::kTwoBone))) {
    GTEST_SKIP() << "the two-bone solver takes three joints";
  }
  Skeleton skeleton = makeChainSkeleton(1, 0.1f, 5);
  IkChain chain = chainOf(skeleton);
  BoundSolver bound =
      bindSolver(GetParam().kind, GetParam().settings, skeleton, chain, bentPose(skeleton, 6));
  IkTarget target;
  target.position = rootOf(bound, bound.start) + Vec3(0.3f, 0.0f, 0.0f);
  Pose pose;
  SolveResult result = solveFromStart(bound, target, pose);
  ASSERT_TRUE(allFinite(pose));
  EXPECT_FALSE(result.reachable);
  EXPECT_NEAR(result.positionError, 0.3, 1e-5);
  target.orientation = Quat(Eigen::AngleAxisf(0.7f, Vec3(1.0f, 2.0f, 3.0f).normalized()));
  result = solveFromStart(bound, target, pose);
  ASSERT_TRUE(allFinite(pose));
  EXPECT_LT(result.orientationError, 1e-4);
  EXPECT_LT(worldRotations(skeleton, pose)[chain.joints[0]].angularDistance(*target.orientation), 1e-4f);
}

TEST_P(HeuristicRobustness, NonFiniteTargetIsAnErrorAndLeavesThePose) {
  BoundSolver bound = bind();
  const float nan = std::numeric_limits<float>::quiet_NaN();
  const float inf = std::numeric_limits<float>::infinity();
  for (const Vec3& position : {Vec3(nan, 0.0f, 0.0f), Vec3(0.0f, inf, 0.0f), Vec3(0.0f, 0.0f, -inf)}) {
    IkTarget target;
    target.position = position;
    Pose pose = bound.start;
    const Result<SolveResult> result = bound.solver->solve(pose, target, {});
    EXPECT_FALSE(result.ok());
    EXPECT_TRUE(samePose(pose, bound.start));
  }
  IkTarget target;
  target.orientation = Quat(nan, 0.0f, 0.0f, 1.0f);
  Pose pose = bound.start;
  EXPECT_FALSE(bound.solver->solve(pose, target, {}).ok());
  EXPECT_TRUE(samePose(pose, bound.start));
  Pose wrongSize;
  wrongSize.local.resize(2);
  EXPECT_FALSE(bound.solver->solve(wrongSize, IkTarget{}, {}).ok());
}

TEST_P(HeuristicRobustness, UnboundSolverIsAnError) {
  const std::unique_ptr<ChainSolver> solver = createSolver(GetParam().kind, GetParam().settings);
  Pose pose;
  pose.local.resize(3);
  EXPECT_FALSE(solver->solve(pose, IkTarget{}, {}).ok());
}

TEST_P(HeuristicRobustness, UniformScaleIsSolvedExactly) {
  for (unsigned seed = 1; seed <= 10; ++seed) {
    BoundSolver bound = bind(seed, Vec3::Constant(1.7f));
    const IkTarget target = insideTarget(bound, seed);
    Pose pose;
    const SolveParameters parameters = relativeTolerance(bound);
    const SolveResult result = solveFromStart(bound, target, pose, parameters);
    ASSERT_TRUE(allFinite(pose));
    EXPECT_TRUE(result.converged) << "seed " << seed << " error " << result.positionError;
    EXPECT_LT((effectorOf(bound, pose) - target.position).norm(), parameters.tolerance + 1e-5);
  }
}

// Non-uniform scales skew the frames below them, so bone lengths change with the rotations: the solvers
// treat them approximately. The test holds them to finite output and an honest error report.
TEST_P(HeuristicRobustness, NonUniformScaleStaysFiniteAndReportsItsError) {
  for (unsigned seed = 1; seed <= 10; ++seed) {
    BoundSolver bound = bind(seed, Vec3(1.0f, 1.3f, 0.8f));
    const IkTarget target = insideTarget(bound, seed);
    Pose pose;
    const SolveResult result = solveFromStart(bound, target, pose, relativeTolerance(bound));
    ASSERT_TRUE(allFinite(pose));
    EXPECT_NEAR((effectorOf(bound, pose) - target.position).norm(), result.positionError, 1e-5);
    EXPECT_LT(result.positionError, reachOf(bound, bound.start) * 2.0f) << "seed " << seed;
  }
}

TEST_P(HeuristicRobustness, SameInputGivesTheSameOutput) {
  BoundSolver bound = bind(9);
  BoundSolver other = bind(9);
  for (unsigned seed = 1; seed <= 10; ++seed) {
    const IkTarget target = reachableTarget(bound.skeleton, bound.chain, seed);
    Pose first, second, third;
    const SolveResult a = solveFromStart(bound, target, first);
    const SolveResult b = solveFromStart(bound, target, second);
    const SolveResult c = solveFromStart(other, target, third);
    EXPECT_TRUE(samePose(first, second));
    EXPECT_TRUE(samePose(first, third));
    EXPECT_EQ(a.iterations, b.iterations);
    EXPECT_EQ(a.positionError, c.positionError);
  }
}

TEST_P(HeuristicRobustness, OrientationTargetIsMet) {
  for (unsigned seed = 1; seed <= 10; ++seed) {
    BoundSolver bound = bind(seed);
    IkTarget target = insideTarget(bound, seed);
    target.orientation = Quat(Eigen::AngleAxisf(0.4f * seed, Vec3(1.0f, -1.0f, 0.5f).normalized()));
    Pose pose;
    const SolveResult result = solveFromStart(bound, target, pose, relativeTolerance(bound));
    ASSERT_TRUE(allFinite(pose));
    EXPECT_TRUE(result.converged) << "seed " << seed;
    EXPECT_LT(result.orientationError, 1e-3);
    EXPECT_LT(
        worldRotations(bound.skeleton, pose)[bound.chain.joints.back()].angularDistance(*target.orientation),
        1e-3f);
  }
}

}  // namespace rigforge::testing
