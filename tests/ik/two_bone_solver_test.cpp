#include <gtest/gtest.h>

#include <random>

#include "ccd_robustness_suite.hpp"
#include "solver_families.hpp"

namespace rigforge::testing {
namespace {

INSTANTIATE_TEST_SUITE_P(TwoBone, HeuristicRobustness,
                         ::testing::Values(RobustnessCase{"twoBone", SolverKind::kTwoBone, {}, 3},
                                           RobustnessCase{"twoBonePole", SolverKind::kTwoBone,
                                                          [] {
                                                            SolverSettings settings;
                                                            settings.poleVector = Vec3(0.0f, 1.0f, 2.0f);
                                                            return settings;
                                                          }(),
                                                          3}),
                         robustnessName);

// A leg: thigh 0.45 m and shin 0.4 m hanging down from a hip at 1 m, the knee slightly bent forward.
struct Leg {
  Skeleton skeleton;
  IkChain chain;
  Pose start;
};

Leg makeLeg(float thigh = 0.45f, float shin = 0.4f) {
  Leg leg;
  Transform pelvis;
  pelvis.translation = Vec3(0.0f, 1.0f, 0.0f);
  const int root = leg.skeleton.addJoint("pelvis", kNoParent, pelvis);
  Transform hip;
  hip.translation = Vec3(0.1f, -0.05f, 0.0f);
  const int hipJoint = leg.skeleton.addJoint("hip", root, hip);
  Transform knee;
  knee.translation = Vec3(0.0f, -thigh, 0.0f);
  const int kneeJoint = leg.skeleton.addJoint("knee", hipJoint, knee);
  Transform ankle;
  ankle.translation = Vec3(0.0f, -shin, 0.0f);
  const int ankleJoint = leg.skeleton.addJoint("ankle", kneeJoint, ankle);
  leg.chain.name = "leg";
  leg.chain.joints = {hipJoint, kneeJoint, ankleJoint};
  leg.start = Pose::rest(leg.skeleton);
  leg.start.local[hipJoint].rotation = Quat(Eigen::AngleAxisf(-0.2f, Vec3::UnitX()));
  leg.start.local[kneeJoint].rotation = Quat(Eigen::AngleAxisf(0.4f, Vec3::UnitX()));
  return leg;
}

BoundSolver bindLeg(const SolverSettings& settings = {}, const Leg& leg = makeLeg()) {
  return bindSolver(SolverKind::kTwoBone, settings, leg.skeleton, leg.chain, leg.start);
}

TEST(TwoBoneSolver, BindRejectsChainsThatAreNotThreeJoints) {
  for (const int joints : {1, 2, 4}) {
    const Skeleton skeleton = makeChainSkeleton(joints);
    const std::unique_ptr<ChainSolver> solver = createTwoBoneSolver({});
    const Status status = solver->bind(skeleton, chainOf(skeleton));
    ASSERT_FALSE(status.ok());
    EXPECT_NE(status.error().message.find("expected a chain of 3 joints"), std::string::npos);
    EXPECT_NE(status.error().message.find("found " + std::to_string(joints)), std::string::npos);
    Pose pose = Pose::rest(skeleton);
    EXPECT_FALSE(solver->solve(pose, IkTarget{}, {}).ok());
  }
}

TEST(TwoBoneSolver, IsExactOnReachableTargets) {
  for (unsigned seed = 1; seed <= 500; ++seed) {
    BoundSolver bound = bindChain(SolverKind::kTwoBone, 3, seed);
    const IkTarget target = reachableTarget(bound.skeleton, bound.chain, seed, 2.5f);
    Pose pose;
    const SolveResult result = solveFromStart(bound, target, pose);
    EXPECT_TRUE(result.converged);
    EXPECT_LE(result.iterations, 1);
    EXPECT_LT((effectorOf(bound, pose) - target.position).norm(), 1e-5f) << "seed " << seed;
  }
}

TEST(TwoBoneSolver, UnequalBonesFoldAsFarAsTheyCan) {
  BoundSolver bound = bindLeg({}, makeLeg(0.45f, 0.3f));
  IkTarget target;
  target.position = rootOf(bound, bound.start) + Vec3(0.0f, -0.05f, 0.0f);
  Pose pose;
  const SolveResult result = solveFromStart(bound, target, pose);
  ASSERT_TRUE(allFinite(pose));
  EXPECT_NEAR((effectorOf(bound, pose) - rootOf(bound, pose)).norm(), 0.15f, 1e-5f);
  EXPECT_NEAR(result.positionError, 0.1, 1e-5);
}

TEST(TwoBoneSolver, KneeBendsTowardsThePole) {
  std::mt19937 rng(5);
  std::uniform_real_distribution<float> coordinate(-1.0f, 1.0f);
  for (int trial = 0; trial < 100; ++trial) {
    SolverSettings settings;
    settings.poleVector = Vec3(coordinate(rng), 1.0f + coordinate(rng), 2.0f * coordinate(rng));
    BoundSolver bound = bindLeg(settings);
    const Vec3 hip = rootOf(bound, bound.start);
    IkTarget target;
    target.position =
        hip + Vec3(0.3f * coordinate(rng), -0.6f + 0.1f * coordinate(rng), 0.3f * coordinate(rng));
    Pose pose;
    ASSERT_TRUE(solveFromStart(bound, target, pose).converged);
    const Vec3 knee = jointPositions(bound, pose)[bound.chain.joints[1]];
    const Vec3 line = (target.position - hip).normalized();
    Vec3 towardsPole = settings.poleVector - hip;
    towardsPole -= line.dot(towardsPole) * line;
    Vec3 kneeOffset = knee - hip;
    kneeOffset -= line.dot(kneeOffset) * line;
    // In the plane of hip, target and pole, on the pole's side.
    EXPECT_GT(kneeOffset.normalized().dot(towardsPole.normalized()), 1.0f - 1e-4f) << "trial " << trial;
  }
}

TEST(TwoBoneSolver, WithoutAPoleKeepsTheCurrentBendPlane) {
  BoundSolver bound = bindLeg();
  const std::vector<Vec3> before = jointPositions(bound, bound.start);
  const Vec3 hip = before[bound.chain.joints[0]];
  const Vec3 normal =
      (before[bound.chain.joints[1]] - hip).cross(before[bound.chain.joints[2]] - hip).normalized();
  IkTarget target;
  target.position = hip + Vec3(0.0f, -0.5f, 0.3f);  // in the leg's own plane (x = hip.x)
  Pose pose;
  ASSERT_TRUE(solveFromStart(bound, target, pose).converged);
  const Vec3 knee = jointPositions(bound, pose)[bound.chain.joints[1]];
  EXPECT_NEAR((knee - hip).dot(normal), 0.0f, 1e-5f);
  // Still bent forward (+Z), like the start pose.
  EXPECT_GT(knee.z(), hip.z() + 0.5f * (target.position.z() - hip.z()));
}

TEST(TwoBoneSolver, StraightLegGetsAStableBendDirection) {
  Leg leg = makeLeg();
  leg.start = Pose::rest(leg.skeleton);
  BoundSolver bound = bindLeg({}, leg);
  IkTarget target;
  target.position = rootOf(bound, bound.start) + Vec3(0.0f, -0.6f, 0.0f);
  Pose first, second;
  ASSERT_TRUE(solveFromStart(bound, target, first).converged);
  ASSERT_TRUE(solveFromStart(bound, target, second).converged);
  EXPECT_TRUE(samePose(first, second));
  // Nearby targets bend the same way.
  IkTarget nearby = target;
  nearby.position += Vec3(1e-4f, 0.0f, 1e-4f);
  Pose third;
  ASSERT_TRUE(solveFromStart(bound, nearby, third).converged);
  const Vec3 a = jointPositions(bound, first)[bound.chain.joints[1]];
  const Vec3 b = jointPositions(bound, third)[bound.chain.joints[1]];
  EXPECT_LT((a - b).norm(), 1e-3f);
}

// The reached distance eases out over the soft zone: continuous, increasing, never snapping to full length.
TEST(TwoBoneSolver, SoftReachEasesOutContinuously) {
  SolverSettings settings;
  settings.softReach = 0.1;
  BoundSolver bound = bindLeg(settings);
  const Vec3 hip = rootOf(bound, bound.start);
  const float full = 0.85f;
  float previous = 0.0f;
  const float step = 0.002f;
  for (float distance = 0.5f; distance < 1.3f; distance += step) {
    IkTarget target;
    target.position = hip + distance * Vec3(0.0f, -1.0f, 0.2f).normalized();
    Pose pose;
    const SolveResult result = solveFromStart(bound, target, pose);
    ASSERT_TRUE(allFinite(pose));
    const float reached = (effectorOf(bound, pose) - hip).norm();
    if (distance <= 0.9f * full) {
      EXPECT_NEAR(reached, distance, 1e-5f);
      EXPECT_TRUE(result.converged);
    }
    EXPECT_LT(reached, full);
    if (distance > 0.5f) {
      EXPECT_GE(reached, previous - 1e-6f);
      EXPECT_LE(reached - previous, step + 1e-5f) << "at " << distance;
    }
    previous = reached;
  }
  EXPECT_GT(previous, full - 0.01f);
}

TEST(TwoBoneSolver, OrientationTargetSetsTheEffectorRotation) {
  BoundSolver bound = bindLeg();
  IkTarget target;
  target.position = rootOf(bound, bound.start) + Vec3(0.1f, -0.7f, 0.1f);
  target.orientation = Quat(Eigen::AngleAxisf(0.8f, Vec3(0.0f, 1.0f, 1.0f).normalized()));
  Pose pose;
  const SolveResult result = solveFromStart(bound, target, pose);
  EXPECT_TRUE(result.converged);
  EXPECT_LT(result.orientationError, 1e-5);
}

TEST(TwoBoneSolver, RespectsAKneeHinge) {
  Leg leg = makeLeg();
  JointConstraint knee;
  knee.joint = leg.chain.joints[1];
  knee.kind = ConstraintKind::kHinge;
  knee.axis = Vec3::UnitX();
  knee.minAngle = 0.0f;
  knee.maxAngle = 2.5f;
  leg.chain.constraints.push_back(knee);
  JointConstraint hip;
  hip.joint = leg.chain.joints[0];
  hip.coneAngle = 1.2f;
  leg.chain.constraints.push_back(hip);
  BoundSolver bound = bindLeg({}, leg);
  std::mt19937 rng(2);
  std::uniform_real_distribution<float> coordinate(-1.0f, 1.0f);
  for (int trial = 0; trial < 100; ++trial) {
    IkTarget target;
    target.position =
        rootOf(bound, bound.start) + 0.8f * Vec3(coordinate(rng), coordinate(rng), coordinate(rng));
    Pose pose;
    solveFromStart(bound, target, pose);
    ASSERT_TRUE(allFinite(pose));
    EXPECT_LE(limitViolation(bound, pose), 1e-4) << "trial " << trial;
  }
}

}  // namespace
}  // namespace rigforge::testing
