#include <gtest/gtest.h>

#include "ccd_robustness_suite.hpp"

namespace rigforge::testing {
namespace {

INSTANTIATE_TEST_SUITE_P(Fabrik, HeuristicRobustness,
                         ::testing::Values(RobustnessCase{"fabrik5", SolverKind::kFabrik, {}, 5},
                                           RobustnessCase{"fabrik3", SolverKind::kFabrik, {}, 3}),
                         robustnessName);

// Cold starts from a bent pose on seeded reachable targets, tolerance 1e-3 × reach, 50 iterations.
TEST(FabrikSolver, ConvergesOnRandomReachableTargets) {
  for (const int joints : {2, 3, 5, 10, 30}) {
    BoundSolver bound = bindChain(SolverKind::kFabrik, joints, 11);
    SolveParameters parameters;
    parameters.tolerance = 1e-3 * reachOf(bound, bound.start);
    double mean = 0.0;
    const double rate = successRate(bound, joints == 10 ? 1000 : 300, parameters, &mean);
    // Random poses of a 3-joint chain put most targets near full extension, where reaching converges
    // slowly (sub-linearly): 3 joints stay a little under the 10-joint figure.
    EXPECT_GE(rate, joints == 10  ? 0.995
                    : joints == 3 ? 0.95
                                  : 0.99)
        << joints << " joints, mean iterations " << mean;
    RecordProperty("fabrik_success_" + std::to_string(joints), std::to_string(rate));
  }
}

// Each joint turns by the shortest rotation from its old to its new bone direction: its own change of
// orientation has no twist about its bone.
TEST(FabrikSolver, KeepsEveryBonesTwist) {
  for (unsigned seed = 1; seed <= 20; ++seed) {
    BoundSolver bound = bindChain(SolverKind::kFabrik, 6, seed);
    const IkTarget target = reachableTarget(bound.skeleton, bound.chain, seed);
    Pose pose;
    ASSERT_TRUE(solveFromStart(bound, target, pose).converged);
    const std::vector<Quat> before = worldRotations(bound.skeleton, bound.start);
    const std::vector<Quat> after = worldRotations(bound.skeleton, pose);
    for (size_t i = 0; i + 1 < bound.chain.joints.size(); ++i) {
      const int joint = bound.chain.joints[i];
      const Eigen::Vector3d axis =
          bound.skeleton.restPose[bound.chain.joints[i + 1]].translation.cast<double>().normalized();
      const Eigen::Quaterniond change = (before[joint].conjugate() * after[joint]).cast<double>();
      Eigen::Quaterniond swing, twist;
      swingTwistDecompose(change, axis, swing, twist);
      EXPECT_LT(twist.angularDistance(Eigen::Quaterniond::Identity()), 1e-4)
          << "seed " << seed << " bone " << i;
    }
  }
}

TEST(FabrikSolver, UnreachableTargetNeedsOneIteration) {
  BoundSolver bound = bindChain(SolverKind::kFabrik, 10, 4);
  const IkTarget target = targetAtDistance(rootOf(bound, bound.start), reachOf(bound, bound.start), 3.0f, 4);
  Pose pose;
  const SolveResult result = solveFromStart(bound, target, pose);
  EXPECT_EQ(result.iterations, 1);
  EXPECT_LT(largestBendFrom(bound, pose, target.position), 1e-5);
}

// A chain lying straight along the root–target line is a dead end for plain reaching passes; the solver
// bends it out and converges.
TEST(FabrikSolver, FoldsAStraightChainTowardsATargetOnItsLine) {
  Skeleton skeleton = makeChainSkeleton(6, 0.1f, 2);
  for (Transform& rest : skeleton.restPose) rest.rotation = Quat::Identity();
  const IkChain chain = chainOf(skeleton);
  BoundSolver bound = bindSolver(SolverKind::kFabrik, {}, skeleton, chain, Pose::rest(skeleton));
  IkTarget target;
  target.position = rootOf(bound, bound.start) + Vec3(0.0f, 0.25f, 0.0f);
  Pose pose;
  const SolveResult result = solveFromStart(bound, target, pose);
  EXPECT_TRUE(result.converged) << result.positionError;
}

TEST(FabrikSolver, TracksAMovingTargetInFewIterations) {
  BoundSolver bound = bindChain(SolverKind::kFabrik, 10, 8);
  const float reach = reachOf(bound, bound.start);
  SolveParameters parameters;
  parameters.tolerance = 1e-3 * reach;
  Pose pose = bound.start;
  const Vec3 root = rootOf(bound, pose);
  const Vec3 centre = root + 0.6f * (effectorOf(bound, pose) - root).normalized() * reach;
  long iterations = 0;
  for (int frame = 0; frame < 200; ++frame) {
    IkTarget target;
    const float phase = 0.05f * static_cast<float>(frame);
    target.position =
        centre + 0.2f * reach * Vec3(std::sin(phase), std::cos(phase) - 1.0f, 0.3f * std::sin(2 * phase));
    const Result<SolveResult> result = bound.solver->solve(pose, target, parameters);
    ASSERT_TRUE(result.ok());
    EXPECT_TRUE(result->converged) << "frame " << frame;
    iterations += result->iterations;
  }
  EXPECT_LT(static_cast<double>(iterations) / 200.0, 3.0);
}

TEST(FabrikSolver, RespectsLimits) {
  int met = 0;
  const int cases = 100;
  for (unsigned seed = 1; seed <= cases; ++seed) {
    Skeleton skeleton = makeChainSkeleton(6, 0.1f, seed);
    IkChain chain = chainOf(skeleton);
    addMixedLimits(chain);
    // The start pose is outside the limits; the solve must still end inside them.
    BoundSolver bound =
        bindSolver(SolverKind::kFabrik, {}, skeleton, chain, bentPose(skeleton, seed + 50, 2.0f));
    for (const IkTarget& target :
         {limitedReachableTarget(skeleton, chain, seed),
          targetAtDistance(rootOf(bound, bound.start), reachOf(bound, bound.start), 2.0f, seed)}) {
      Pose pose;
      SolveParameters parameters;
      parameters.tolerance = 1e-3 * reachOf(bound, bound.start);
      const SolveResult result = solveFromStart(bound, target, pose, parameters);
      ASSERT_TRUE(allFinite(pose));
      EXPECT_LE(limitViolation(bound, pose), 1e-4) << "seed " << seed;
      if (result.reachable && result.converged) ++met;
    }
  }
  RecordProperty("fabrik_limited_success", std::to_string(met));
  // Reaching with limits in one pass plus a CCD finish meets only some targets the limited chain can reach.
  EXPECT_GE(met, cases / 10);
}

}  // namespace
}  // namespace rigforge::testing
