#include <gtest/gtest.h>

#include <array>
#include <limits>

#include "multi_test_rigs.hpp"
#include "rigforge/ik/armature_solver.hpp"
#include "rigforge/ik/chain_solver.hpp"

namespace rigforge {
namespace {

using testing::allFinite;
using testing::chainOf;
using testing::jointPosition;
using testing::multiTestSkeleton;
using testing::randomPose;

SolveParameters loose() {
  SolveParameters parameters;
  parameters.maxIterations = 100;
  parameters.tolerance = 1e-3;
  return parameters;
}

TEST(SequentialMode, SolvesIndependentLimbsEachWithItsOwnSolver) {
  const Skeleton skeleton = multiTestSkeleton();
  IkArmature armature;
  armature.chains.push_back({chainOf(skeleton, "leftArm", "leftHand", "left", SolverKind::kFabrik), 0});
  armature.chains.push_back(
      {chainOf(skeleton, "rightArm", "rightHand", "right", SolverKind::kDampedLeastSquares), 0});
  armature.chains.push_back({chainOf(skeleton, "leftUpLeg", "leftFoot", "leg", SolverKind::kTwoBone), 0});
  ArmatureSolver solver;
  ASSERT_TRUE(solver.bind(skeleton, armature).ok());
  int converged = 0;
  for (unsigned seed = 0; seed < 20; ++seed) {
    const Pose goal = testing::withRest(skeleton, randomPose(skeleton, 400 + seed, 0.6f),
                                        {"hips", "spine", "chest", "leftShoulder", "rightShoulder"});
    std::array<IkTarget, 3> targets;
    targets[0].position = jointPosition(skeleton, goal, "leftHand");
    targets[1].position = jointPosition(skeleton, goal, "rightHand");
    targets[2].position = jointPosition(skeleton, goal, "leftFoot");
    std::array<SolveResult, 3> results;
    Pose pose = Pose::rest(skeleton);
    Result<ArmatureSolveSummary> summary = solver.solve(pose, targets, loose(), results);
    ASSERT_TRUE(summary.ok()) << summary.error().toString();
    EXPECT_EQ(summary->iterations, 1);  // no chain moves another: one pass
    EXPECT_TRUE(allFinite(pose));
    if (summary->converged) ++converged;
  }
  EXPECT_GE(converged, 18);
}

TEST(SequentialMode, ChainsThatShareJointsAreRepeatedAndTheLastChainWins) {
  // Both arms from the hips share the spine: each later chain moves the earlier one's effector, so the stage
  // runs up to `passes` times; each pass ends with the last chain of the order solved.
  const Skeleton skeleton = multiTestSkeleton();
  IkArmature armature = testing::twoArmArmature(skeleton, ArmatureMode::kSequential);
  for (ArmatureChain& entry : armature.chains) entry.chain.solver = SolverKind::kDampedLeastSquares;
  armature.settings.passes = 5;
  ArmatureSolver solver;
  ASSERT_TRUE(solver.bind(skeleton, armature).ok());
  int repeated = 0;
  for (unsigned seed = 0; seed < 10; ++seed) {
    const Pose goal = randomPose(skeleton, 500 + seed, 0.5f);
    std::array<IkTarget, 2> targets;
    targets[0].position = jointPosition(skeleton, goal, "leftHand");
    targets[1].position = jointPosition(skeleton, goal, "rightHand");
    std::array<SolveResult, 2> results;
    Pose pose = Pose::rest(skeleton);
    Result<ArmatureSolveSummary> summary = solver.solve(pose, targets, loose(), results);
    ASSERT_TRUE(summary.ok());
    EXPECT_LE(summary->iterations, 5);
    if (summary->iterations > 1) ++repeated;
    EXPECT_TRUE(results[1].converged) << seed;
    EXPECT_EQ(summary->converged, results[0].converged && results[1].converged);
  }
  EXPECT_GT(repeated, 0);
}

TEST(SequentialMode, RejectsNaNTargetsAndKeepsThePose) {
  const Skeleton skeleton = multiTestSkeleton();
  ArmatureSolver solver;
  ASSERT_TRUE(solver.bind(skeleton, testing::twoArmArmature(skeleton, ArmatureMode::kSequential)).ok());
  std::array<IkTarget, 2> targets;
  targets[0].position = Vec3(std::numeric_limits<float>::quiet_NaN(), 0.0f, 0.0f);
  std::array<SolveResult, 2> results;
  const Pose start = randomPose(skeleton, 1, 0.3f);
  Pose pose = start;
  ASSERT_FALSE(solver.solve(pose, targets, {}, results).ok());
  for (int j = 0; j < skeleton.jointCount(); ++j) {
    EXPECT_EQ(pose.local[j].rotation.coeffs(), start.local[j].rotation.coeffs());
  }
}

// Spine (priority 0) from the hips to the chest, arms (priority 1) from the chest to the hands.
IkArmature spineAndArms(const Skeleton& skeleton) {
  IkArmature armature;
  armature.mode = ArmatureMode::kPriority;
  armature.chains.push_back(
      {chainOf(skeleton, "chest", "leftHand", "left", SolverKind::kDampedLeastSquares), 1});
  armature.chains.push_back({chainOf(skeleton, "hips", "chest", "spine", SolverKind::kFabrik), 0});
  armature.chains.push_back(
      {chainOf(skeleton, "chest", "rightHand", "right", SolverKind::kDampedLeastSquares), 1});
  return armature;
}

TEST(PriorityMode, SpineIsSolvedFirstAndStaysFixedForTheLimbs) {
  const Skeleton skeleton = multiTestSkeleton();
  ArmatureSolver solver;
  ASSERT_TRUE(solver.bind(skeleton, spineAndArms(skeleton)).ok());
  std::unique_ptr<ChainSolver> spineAlone = createSolver(SolverKind::kFabrik);
  ASSERT_TRUE(spineAlone->bind(skeleton, chainOf(skeleton, "hips", "chest", "spine")).ok());
  int armsConverged = 0;
  for (unsigned seed = 0; seed < 10; ++seed) {
    const Pose goal = randomPose(skeleton, 600 + seed, 0.4f);
    std::array<IkTarget, 3> targets;
    targets[0].position = jointPosition(skeleton, goal, "leftHand");
    targets[1].position = jointPosition(skeleton, goal, "chest");
    // With the chest's orientation too, the spine puts the shoulders where the goal had them.
    Quat chest = Quat::Identity();
    for (const char* name : {"hips", "spine", "chest"})
      chest = chest * goal.local[skeleton.findJoint(name)].rotation;
    targets[1].orientation = chest.normalized();
    targets[2].position = jointPosition(skeleton, goal, "rightHand");
    std::array<SolveResult, 3> results;
    const Pose start = randomPose(skeleton, 700 + seed, 0.2f);
    Pose pose = start;
    Result<ArmatureSolveSummary> summary = solver.solve(pose, targets, loose(), results);
    ASSERT_TRUE(summary.ok()) << summary.error().toString();
    Pose reference = start;
    ASSERT_TRUE(spineAlone->solve(reference, targets[1], loose()).ok());
    for (const char* name : {"hips", "spine", "chest"}) {
      const int joint = skeleton.findJoint(name);
      EXPECT_TRUE(pose.local[joint].rotation.isApprox(reference.local[joint].rotation, 1e-6f)) << name;
    }
    EXPECT_TRUE(results[1].converged) << seed;
    // The hands' targets came from a pose whose chest also turned, so a few lie beyond the arms' reach.
    if (results[0].converged || !results[0].reachable) ++armsConverged;
    if (results[2].converged || !results[2].reachable) ++armsConverged;
  }
  EXPECT_GE(armsConverged, 18);
}

TEST(PriorityMode, RejectsALimbThatRunsThroughTheSpine) {
  const Skeleton skeleton = multiTestSkeleton();
  IkArmature armature;
  armature.mode = ArmatureMode::kPriority;
  armature.chains.push_back({chainOf(skeleton, "spine", "chest", "spine"), 0});
  armature.chains.push_back({chainOf(skeleton, "hips", "leftHand", "left"), 1});
  ArmatureSolver solver;
  const Status status = solver.bind(skeleton, armature);
  ASSERT_FALSE(status.ok());
  EXPECT_NE(status.error().message.find("spine"), std::string::npos) << status.error().toString();
  armature.chains[1] = {chainOf(skeleton, "spine", "chest", "again"), 1};
  EXPECT_FALSE(solver.bind(skeleton, armature).ok());
}

}  // namespace
}  // namespace rigforge
