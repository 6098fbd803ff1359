#include <gtest/gtest.h>

#include <array>
#include <limits>

#include "chain_state.hpp"
#include "multi_test_rigs.hpp"
#include "rigforge/ik/armature_solver.hpp"

namespace rigforge {
namespace {

using testing::allFinite;
using testing::chainOf;
using testing::jointPosition;
using testing::multiTestSkeleton;
using testing::randomPose;
using testing::twoArmArmature;

// Targets both hands can reach at once: the hands of a random pose.
std::array<IkTarget, 2> handTargets(const Skeleton& skeleton, unsigned seed) {
  const Pose goal = randomPose(skeleton, seed, 0.6f);
  std::array<IkTarget, 2> targets;
  targets[0].position = jointPosition(skeleton, goal, "leftHand");
  targets[1].position = jointPosition(skeleton, goal, "rightHand");
  return targets;
}

class TreeModes : public ::testing::TestWithParam<ArmatureMode> {};

TEST_P(TreeModes, ReachesTwoHandTargetsThroughASharedSpine) {
  const Skeleton skeleton = multiTestSkeleton();
  ArmatureSolver solver;
  ASSERT_TRUE(solver.bind(skeleton, twoArmArmature(skeleton, GetParam())).ok());
  SolveParameters parameters;
  parameters.maxIterations = 200;
  parameters.tolerance = 1e-3;
  int converged = 0;
  constexpr int kTrials = 40;
  for (unsigned seed = 0; seed < kTrials; ++seed) {
    Pose pose = randomPose(skeleton, 1000 + seed, 0.3f);
    const std::array<IkTarget, 2> targets = handTargets(skeleton, seed);
    std::array<SolveResult, 2> results;
    Result<ArmatureSolveSummary> summary = solver.solve(pose, targets, parameters, results);
    ASSERT_TRUE(summary.ok()) << summary.error().toString();
    ASSERT_TRUE(allFinite(pose));
    EXPECT_EQ(summary->converged, results[0].converged && results[1].converged);
    EXPECT_NEAR(results[0].positionError,
                (jointPosition(skeleton, pose, "leftHand") - targets[0].position).norm(), 1e-5);
    if (summary->converged) ++converged;
  }
  EXPECT_GE(converged, kTrials * 9 / 10) << toString(GetParam());
}

TEST_P(TreeModes, UnreachableTargetGivesAStraightArmPointingAtIt) {
  const Skeleton skeleton = multiTestSkeleton();
  IkArmature armature;
  armature.mode = GetParam();
  armature.chains.push_back({chainOf(skeleton, "leftArm", "leftHand", "left"), 0});
  ArmatureSolver solver;
  ASSERT_TRUE(solver.bind(skeleton, armature).ok());
  Pose pose = randomPose(skeleton, 7, 0.5f);
  const Vec3 shoulder = jointPosition(skeleton, pose, "leftArm");
  std::array<IkTarget, 1> targets;
  targets[0].position = shoulder + Vec3(2.0f, 1.0f, 0.5f);
  std::array<SolveResult, 1> results;
  SolveParameters parameters;
  parameters.maxIterations = 500;
  ASSERT_TRUE(solver.solve(pose, targets, parameters, results).ok());
  EXPECT_FALSE(results[0].reachable);
  EXPECT_FALSE(results[0].converged);
  const Vec3 elbow = jointPosition(skeleton, pose, "leftForeArm");
  const Vec3 hand = jointPosition(skeleton, pose, "leftHand");
  const Vec3 towards = (targets[0].position - shoulder).normalized();
  EXPECT_GT((elbow - shoulder).normalized().dot(towards), 0.999f);
  EXPECT_GT((hand - shoulder).normalized().dot(towards), 0.999f);
  // Solving again from the result does not move it (no oscillation).
  Pose again = pose;
  ASSERT_TRUE(solver.solve(again, targets, parameters, results).ok());
  EXPECT_LT((jointPosition(skeleton, again, "leftHand") - hand).norm(), 1e-4f);
}

TEST_P(TreeModes, DeterministicAndNeverNaN) {
  const Skeleton skeleton = multiTestSkeleton();
  ArmatureSolver solver;
  ASSERT_TRUE(solver.bind(skeleton, twoArmArmature(skeleton, GetParam())).ok());
  std::array<IkTarget, 2> targets = handTargets(skeleton, 3);
  targets[1].position = jointPosition(skeleton, Pose::rest(skeleton), "hips");  // at the tree root
  std::array<SolveResult, 2> results;
  Pose first = randomPose(skeleton, 11, 0.4f);
  Pose second = first;
  ASSERT_TRUE(solver.solve(first, targets, {}, results).ok());
  ASSERT_TRUE(solver.solve(second, targets, {}, results).ok());
  ASSERT_TRUE(allFinite(first));
  for (int j = 0; j < skeleton.jointCount(); ++j) {
    EXPECT_EQ(first.local[j].rotation.coeffs(), second.local[j].rotation.coeffs()) << j;
  }
}

TEST_P(TreeModes, RejectsNaNAndInfTargetsWithoutTouchingThePose) {
  const Skeleton skeleton = multiTestSkeleton();
  ArmatureSolver solver;
  ASSERT_TRUE(solver.bind(skeleton, twoArmArmature(skeleton, GetParam())).ok());
  const Pose start = randomPose(skeleton, 5, 0.3f);
  for (const float bad : {std::numeric_limits<float>::quiet_NaN(), std::numeric_limits<float>::infinity()}) {
    std::array<IkTarget, 2> targets = handTargets(skeleton, 1);
    targets[1].position.y() = bad;
    std::array<SolveResult, 2> results;
    Pose pose = start;
    Result<ArmatureSolveSummary> summary = solver.solve(pose, targets, {}, results);
    ASSERT_FALSE(summary.ok());
    EXPECT_NE(summary.error().location.find("right"), std::string::npos) << summary.error().toString();
    for (int j = 0; j < skeleton.jointCount(); ++j) {
      EXPECT_EQ(pose.local[j].rotation.coeffs(), start.local[j].rotation.coeffs());
    }
  }
  std::array<IkTarget, 1> tooFew;
  std::array<SolveResult, 1> result;
  Pose pose = start;
  EXPECT_FALSE(solver.solve(pose, tooFew, {}, result).ok());
  Pose wrongSize;
  std::array<IkTarget, 2> targets = handTargets(skeleton, 1);
  std::array<SolveResult, 2> results;
  EXPECT_FALSE(solver.solve(wrongSize, targets, {}, results).ok());
  ArmatureSolver unbound;
  EXPECT_FALSE(unbound.solve(pose, targets, {}, results).ok());
}

TEST_P(TreeModes, ZeroLengthBoneSingleJointAndScaledLegStayFinite) {
  Skeleton skeleton = multiTestSkeleton(1.7f);
  skeleton.restPose[skeleton.findJoint("leftForeArm")].translation = Vec3::Zero();  // elbow on the shoulder
  IkArmature armature;
  armature.mode = GetParam();
  armature.chains.push_back({chainOf(skeleton, "leftArm", "leftHand", "arm"), 0});
  armature.chains.push_back({chainOf(skeleton, "head", "head", "head"), 0});
  armature.chains.push_back({chainOf(skeleton, "leftUpLeg", "leftFoot", "leg"), 0});
  ArmatureSolver solver;
  ASSERT_TRUE(solver.bind(skeleton, armature).ok());
  const Pose goal =
      testing::withRest(skeleton, randomPose(skeleton, 21, 0.5f), {"hips", "spine", "chest", "leftShoulder"});
  std::array<IkTarget, 3> targets;
  targets[0].position = jointPosition(skeleton, goal, "leftHand");
  targets[1].position = jointPosition(skeleton, Pose::rest(skeleton), "head");
  targets[2].position = jointPosition(skeleton, goal, "leftFoot");
  std::array<SolveResult, 3> results;
  Pose pose = Pose::rest(skeleton);
  SolveParameters parameters;
  parameters.maxIterations = 200;
  parameters.tolerance = 1e-3;
  ASSERT_TRUE(solver.solve(pose, targets, parameters, results).ok());
  EXPECT_TRUE(allFinite(pose));
  EXPECT_TRUE(results[1].converged);
  // The leg's up-leg scale of 1.7 lengthens its bones; the target came from the same scaled skeleton.
  EXPECT_LT(results[2].positionError, 1e-3) << toString(GetParam());
  EXPECT_LT(results[0].positionError, 1e-3) << toString(GetParam());
}

TEST_P(TreeModes, HingeAndConeLimitsHoldAfterTheSolve) {
  const Skeleton skeleton = multiTestSkeleton();
  IkArmature armature = twoArmArmature(skeleton, GetParam());
  JointConstraint elbow;
  elbow.joint = skeleton.findJoint("leftForeArm");
  elbow.kind = ConstraintKind::kHinge;
  elbow.axis = Vec3::UnitY();
  elbow.minAngle = 0.0f;
  elbow.maxAngle = 2.0f;
  JointConstraint shoulder;
  shoulder.joint = skeleton.findJoint("leftArm");
  shoulder.kind = ConstraintKind::kBallSocket;
  shoulder.coneAngle = 0.6f;
  armature.chains[0].chain.constraints = {elbow, shoulder};
  ArmatureSolver solver;
  ASSERT_TRUE(solver.bind(skeleton, armature).ok());
  IkChain left = armature.chains[0].chain;
  ChainState state;
  ASSERT_TRUE(state.bind(skeleton, left).ok());
  for (unsigned seed = 0; seed < 10; ++seed) {
    std::array<IkTarget, 2> targets = handTargets(skeleton, 50 + seed);
    targets[0].position += Vec3(0.1f, -0.2f, 0.3f);
    std::array<SolveResult, 2> results;
    Pose pose = Pose::rest(skeleton);
    ASSERT_TRUE(solver.solve(pose, targets, {}, results).ok());
    state.load(pose);
    EXPECT_LE(state.maxConstraintViolation(), 1e-4) << seed;
  }
}

TEST_P(TreeModes, ZeroWeightChainIsCarriedNotSolved) {
  const Skeleton skeleton = multiTestSkeleton();
  IkArmature armature;
  armature.mode = GetParam();
  armature.chains.push_back({chainOf(skeleton, "leftArm", "leftHand", "left"), 0});
  armature.chains.push_back({chainOf(skeleton, "rightArm", "rightHand", "right"), 0});
  armature.chains[1].chain.weight = 0.0f;
  ArmatureSolver solver;
  ASSERT_TRUE(solver.bind(skeleton, armature).ok());
  const Pose goal = testing::withRest(skeleton, randomPose(skeleton, 9, 0.5f),
                                      {"hips", "spine", "chest", "leftShoulder", "rightShoulder"});
  std::array<IkTarget, 2> targets;
  targets[0].position = jointPosition(skeleton, goal, "leftHand");
  targets[1].position = jointPosition(skeleton, goal, "rightHand");
  std::array<SolveResult, 2> results;
  Pose pose = Pose::rest(skeleton);
  // Multi-effector FABRIK on this target converges near the default 50 iterations (how near depends on the
  // compiler's rounding); what is tested is the zero-weight chain, so the left chain gets room to converge.
  SolveParameters parameters;
  parameters.maxIterations = 200;
  Result<ArmatureSolveSummary> summary = solver.solve(pose, targets, parameters, results);
  ASSERT_TRUE(summary.ok());
  for (const char* name : {"rightArm", "rightForeArm", "rightHand"}) {
    EXPECT_TRUE(pose.local[skeleton.findJoint(name)].rotation.isApprox(Quat::Identity())) << name;
  }
  EXPECT_GT(results[1].positionError, 1e-3);
  EXPECT_TRUE(results[0].converged);
  EXPECT_TRUE(summary->converged);
}

INSTANTIATE_TEST_SUITE_P(Armature, TreeModes,
                         ::testing::Values(ArmatureMode::kMultiFabrik, ArmatureMode::kJacobian),
                         [](const auto& param) {
                           return param.param == ArmatureMode::kMultiFabrik ? std::string("MultiFabrik")
                                                                            : std::string("Jacobian");
                         });

TEST(JacobianMode, NullSpaceTaskKeepsThePoseCloserToTheReference) {
  const Skeleton skeleton = multiTestSkeleton();
  const auto deviation = [&](const Pose& pose) {
    double total = 0.0;
    for (const char* name : {"hips", "spine", "chest", "leftShoulder", "leftArm", "leftForeArm"}) {
      total += pose.local[skeleton.findJoint(name)].rotation.angularDistance(Quat::Identity());
    }
    return total;
  };
  double free = 0.0;
  double pulled = 0.0;
  int bothConverged = 0;
  for (unsigned seed = 0; seed < 10; ++seed) {
    std::array<IkTarget, 1> targets;
    targets[0].position = jointPosition(skeleton, randomPose(skeleton, 300 + seed, 0.5f), "leftHand");
    std::array<SolveResult, 1> results;
    std::array<bool, 2> converged{};
    for (const double gain : {0.0, 0.5}) {
      IkArmature armature;
      armature.mode = ArmatureMode::kJacobian;
      armature.settings.nullSpaceGain = gain;
      armature.chains.push_back({chainOf(skeleton, "hips", "leftHand", "left"), 0});
      ArmatureSolver solver;
      ASSERT_TRUE(solver.bind(skeleton, armature).ok());
      // Start away from the reference (the rest pose): without the pull the start's redundant part stays.
      Pose pose = randomPose(skeleton, 800 + seed, 0.5f);
      SolveParameters parameters;
      parameters.maxIterations = 300;
      parameters.tolerance = 1e-3;
      ASSERT_TRUE(solver.solve(pose, targets, parameters, results).ok());
      converged[gain > 0.0] = results[0].converged;
      (gain > 0.0 ? pulled : free) += deviation(pose);
    }
    if (converged[0] && converged[1]) ++bothConverged;
  }
  EXPECT_GE(bothConverged, 8);
  EXPECT_LT(pulled, 0.8 * free);
}

TEST(ArmatureValidation, RejectsBadArmatures) {
  const Skeleton skeleton = multiTestSkeleton();
  ArmatureSolver solver;
  IkArmature empty;
  EXPECT_FALSE(solver.bind(skeleton, empty).ok());
  IkArmature armature = twoArmArmature(skeleton, ArmatureMode::kMultiFabrik);
  armature.chains[1].chain.name = "left";
  EXPECT_FALSE(solver.bind(skeleton, armature).ok());
  armature = twoArmArmature(skeleton, ArmatureMode::kMultiFabrik);
  armature.order = {0, 0};
  EXPECT_FALSE(solver.bind(skeleton, armature).ok());
  armature.order = {1, 0};
  EXPECT_TRUE(solver.bind(skeleton, armature).ok());
  std::swap(armature.chains[0].chain.joints[1], armature.chains[0].chain.joints[2]);  // wrong order
  const Status status = solver.bind(skeleton, armature);
  ASSERT_FALSE(status.ok());
  EXPECT_NE(status.error().location.find("chains/0"), std::string::npos) << status.error().toString();
  armature = twoArmArmature(skeleton, ArmatureMode::kJacobian);
  armature.settings.damping = 0.0;
  EXPECT_FALSE(solver.bind(skeleton, armature).ok());
  for (const ArmatureMode mode : allArmatureModes()) {
    EXPECT_EQ(parseArmatureMode(toString(mode)), mode);
  }
  EXPECT_FALSE(parseArmatureMode("fabrik-multi"));
}

}  // namespace
}  // namespace rigforge
