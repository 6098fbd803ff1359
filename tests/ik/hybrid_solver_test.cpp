#include <gtest/gtest.h>

#include "ccd_robustness_suite.hpp"
#include "solver_families.hpp"

namespace rigforge::testing {
namespace {

SolverSettings hybridOf(SolverKind first, SolverKind second, double blend, int cleanup) {
  SolverSettings settings;
  settings.hybridFirst = first;
  settings.hybridSecond = second;
  settings.hybridBlend = blend;
  settings.hybridCleanupIterations = cleanup;
  return settings;
}

INSTANTIATE_TEST_SUITE_P(
    Hybrid, HeuristicRobustness,
    ::testing::Values(RobustnessCase{"fabrikCcd", SolverKind::kHybrid,
                                     hybridOf(SolverKind::kFabrik, SolverKind::kCcdBackward, 0.5, 30), 5},
                      RobustnessCase{"ccdFabrik", SolverKind::kHybrid,
                                     hybridOf(SolverKind::kCcdForward, SolverKind::kFabrik, 0.3, 20), 5},
                      RobustnessCase{"fabrikTwoBone", SolverKind::kHybrid,
                                     hybridOf(SolverKind::kFabrik, SolverKind::kTwoBone, 0.5, 1), 3}),
    robustnessName);

TEST(HybridSolver, BindRejectsAHybridInsideAHybrid) {
  const Skeleton skeleton = makeChainSkeleton(4);
  for (const SolverSettings& settings : {hybridOf(SolverKind::kHybrid, SolverKind::kFabrik, 0.5, 1),
                                         hybridOf(SolverKind::kFabrik, SolverKind::kHybrid, 0.5, 1)}) {
    const std::unique_ptr<ChainSolver> solver = createHybridSolver(settings);
    const Status status = solver->bind(skeleton, chainOf(skeleton));
    ASSERT_FALSE(status.ok());
    EXPECT_NE(status.error().message.find("non-hybrid"), std::string::npos);
  }
}

TEST(HybridSolver, BindPassesOnTheInnerSolversErrors) {
  const Skeleton skeleton = makeChainSkeleton(5);
  const std::unique_ptr<ChainSolver> solver =
      createHybridSolver(hybridOf(SolverKind::kFabrik, SolverKind::kTwoBone, 0.5, 1));
  const Status status = solver->bind(skeleton, chainOf(skeleton));
  ASSERT_FALSE(status.ok());
  EXPECT_NE(status.error().message.find("3 joints"), std::string::npos);
}

// With blend 0 and no clean-up the hybrid is its first solver; with blend 1, its second.
TEST(HybridSolver, BlendEndsGiveTheTwoSolversPoses) {
  for (unsigned seed = 1; seed <= 10; ++seed) {
    const IkTarget target =
        reachableTarget(makeChainSkeleton(6, 0.1f, seed), chainOf(makeChainSkeleton(6, 0.1f, seed)), seed);
    Pose fabrikPose, ccdPose, firstPose, secondPose;
    BoundSolver fabrik = bindChain(SolverKind::kFabrik, 6, seed);
    BoundSolver ccd = bindChain(SolverKind::kCcdForward, 6, seed);
    BoundSolver first = bindChain(SolverKind::kHybrid, 6, seed,
                                  hybridOf(SolverKind::kFabrik, SolverKind::kCcdForward, 0.0, 0));
    BoundSolver second = bindChain(SolverKind::kHybrid, 6, seed,
                                   hybridOf(SolverKind::kFabrik, SolverKind::kCcdForward, 1.0, 0));
    solveFromStart(fabrik, target, fabrikPose);
    solveFromStart(ccd, target, ccdPose);
    solveFromStart(first, target, firstPose);
    solveFromStart(second, target, secondPose);
    EXPECT_TRUE(samePose(fabrikPose, firstPose));
    EXPECT_TRUE(samePose(ccdPose, secondPose));
  }
}

// Halfway between two different answers, then a short clean-up: the effector ends on the target, and every
// joint's rotation lies between the two solvers' (closer to each than they are to each other).
TEST(HybridSolver, BlendsBetweenTheTwoAnswersAndCleansUp) {
  int converged = 0;
  for (unsigned seed = 1; seed <= 50; ++seed) {
    const Skeleton skeleton = makeChainSkeleton(6, 0.1f, seed);
    const IkTarget target = reachableTarget(skeleton, chainOf(skeleton), seed);
    BoundSolver fabrik = bindChain(SolverKind::kFabrik, 6, seed);
    BoundSolver ccd = bindChain(SolverKind::kCcdBackward, 6, seed);
    BoundSolver blended = bindChain(SolverKind::kHybrid, 6, seed,
                                    hybridOf(SolverKind::kFabrik, SolverKind::kCcdBackward, 0.5, 0));
    BoundSolver cleaned = bindChain(SolverKind::kHybrid, 6, seed,
                                    hybridOf(SolverKind::kFabrik, SolverKind::kCcdBackward, 0.5, 10));
    Pose a, b, mid, clean;
    solveFromStart(fabrik, target, a);
    solveFromStart(ccd, target, b);
    const SolveResult blendResult = solveFromStart(blended, target, mid);
    const SolveResult result = solveFromStart(cleaned, target, clean);
    EXPECT_LE(result.positionError, blendResult.positionError + 1e-9);
    for (const int joint : blended.chain.joints) {
      const float apart = a.local[joint].rotation.angularDistance(b.local[joint].rotation);
      EXPECT_NEAR(mid.local[joint].rotation.angularDistance(a.local[joint].rotation), 0.5f * apart, 1e-3f);
      EXPECT_NEAR(mid.local[joint].rotation.angularDistance(b.local[joint].rotation), 0.5f * apart, 1e-3f);
    }
    if (result.converged) ++converged;
  }
  RecordProperty("hybrid_cleaned_converged", std::to_string(converged));
  EXPECT_GE(converged, 15);
}

TEST(HybridSolver, RespectsLimits) {
  for (unsigned seed = 1; seed <= 50; ++seed) {
    Skeleton skeleton = makeChainSkeleton(6, 0.1f, seed);
    IkChain chain = chainOf(skeleton);
    addMixedLimits(chain);
    for (const int cleanup : {0, 2}) {
      BoundSolver bound = bindSolver(SolverKind::kHybrid,
                                     hybridOf(SolverKind::kFabrik, SolverKind::kCcdForward, 0.5, cleanup),
                                     skeleton, chain, bentPose(skeleton, seed + 50, 2.0f));
      Pose pose;
      solveFromStart(bound, limitedReachableTarget(skeleton, chain, seed), pose);
      ASSERT_TRUE(allFinite(pose));
      EXPECT_LE(limitViolation(bound, pose), 1e-4) << "seed " << seed;
    }
  }
}

}  // namespace
}  // namespace rigforge::testing
