#include <gtest/gtest.h>

#include <limits>

#include "jacobian_layout.hpp"
#include "jacobian_test_util.hpp"
#include "solver_families.hpp"

namespace rigforge {
namespace {

using testing::kJacobianKinds;

class JacobianRobustness : public ::testing::TestWithParam<SolverKind> {};

// The distance of `point` from the ray that starts at `origin` along unit `direction`.
float distanceFromRay(const Vec3& point, const Vec3& origin, const Vec3& direction) {
  const Vec3 offset = point - origin;
  return (offset - std::max(0.0f, offset.dot(direction)) * direction).norm();
}

TEST_P(JacobianRobustness, UnreachableTargetsGiveAStraightChainPointingAtThem) {
  const Skeleton skeleton = testing::makeChainSkeleton(6, 0.12f, 3);
  const IkChain chain = testing::chainOf(skeleton);
  for (unsigned seed = 1; seed <= 20; ++seed) {
    Pose pose = testing::bentPose(skeleton, seed);
    const std::vector<Vec3> start = testing::chainPositions(skeleton, chain, pose);
    const float reach = static_cast<float>(testing::chainReach(skeleton, chain, pose));
    const IkTarget target = testing::targetAtDistance(start[0], reach, 1.5f, seed);
    auto solver = testing::boundSolver(GetParam(), skeleton, chain);
    ASSERT_NE(solver, nullptr);
    const Result<SolveResult> result = solver->solve(pose, target, {});
    ASSERT_TRUE(result.ok()) << result.error().toString();
    EXPECT_FALSE(result->reachable);
    EXPECT_FALSE(result->converged);
    EXPECT_NEAR(result->positionError, 0.5 * reach, 1e-4);
    const std::vector<Vec3> solved = testing::chainPositions(skeleton, chain, pose);
    const Vec3 direction = (target.position - solved[0]).normalized();
    for (size_t i = 1; i < solved.size(); ++i) {
      EXPECT_LT(distanceFromRay(solved[i], solved[0], direction), 1e-4f) << "seed " << seed << " joint " << i;
    }
    // Solving again from the solution does not move the chain: no spinning, no oscillation.
    Pose again = pose;
    ASSERT_TRUE(solver->solve(again, target, {}).ok());
    for (int joint : chain.joints) {
      EXPECT_LT(again.local[joint].rotation.angularDistance(pose.local[joint].rotation), 1e-4f);
    }
  }
}

TEST_P(JacobianRobustness, UnreachableTargetsWithLimitsNeverOscillate) {
  const Skeleton skeleton = testing::makeChainSkeleton(5, 0.1f, 7);
  IkChain chain = testing::chainOf(skeleton);
  for (int joint : chain.joints) {
    JointConstraint cone;
    cone.joint = joint;
    cone.coneAngle = 0.4f;
    chain.constraints.push_back(cone);
  }
  const Pose start = testing::bentPose(skeleton, 4, 0.3f);
  const Vec3 root = testing::chainPositions(skeleton, chain, start)[0];
  const IkTarget target = testing::targetAtDistance(root, 0.4f, 2.0f, 9);
  double previous = std::numeric_limits<double>::infinity();
  for (int budget = 1; budget <= 60; budget += 3) {
    Pose pose = start;
    auto solver = testing::boundSolver(GetParam(), skeleton, chain);
    SolveParameters parameters;
    parameters.maxIterations = budget;
    const Result<SolveResult> result = solver->solve(pose, target, parameters);
    ASSERT_TRUE(result.ok());
    EXPECT_LE(result->positionError, previous + 1e-9) << "budget " << budget;
    previous = result->positionError;
    EXPECT_LE(testing::violationOf(skeleton, chain, pose), 1e-4);
  }
}

TEST_P(JacobianRobustness, TargetExactlyAtReachIsReached) {
  const Skeleton skeleton = testing::makeChainSkeleton(5, 0.1f, 8);
  const IkChain chain = testing::chainOf(skeleton);
  for (unsigned seed = 1; seed <= 10; ++seed) {
    Pose pose = testing::bentPose(skeleton, seed);
    const std::vector<Vec3> start = testing::chainPositions(skeleton, chain, pose);
    const float reach = static_cast<float>(testing::chainReach(skeleton, chain, pose));
    const IkTarget target = testing::targetAtDistance(start[0], reach, 1.0f, seed + 100);
    auto solver = testing::boundSolver(GetParam(), skeleton, chain);
    const Result<SolveResult> result = solver->solve(pose, target, {});
    ASSERT_TRUE(result.ok());
    EXPECT_TRUE(result->converged) << "seed " << seed << " error " << result->positionError;
    EXPECT_TRUE(result->reachable);
  }
}

TEST_P(JacobianRobustness, TargetAtTheRootIsDefinedAndNeverWorse) {
  const Skeleton skeleton = testing::makeChainSkeleton(5, 0.1f, 8);
  const IkChain chain = testing::chainOf(skeleton);
  for (unsigned seed = 1; seed <= 10; ++seed) {
    for (const bool straight : {false, true}) {
      Pose pose = straight ? Pose::rest(skeleton) : testing::bentPose(skeleton, seed);
      const std::vector<Vec3> start = testing::chainPositions(skeleton, chain, pose);
      IkTarget target;
      target.position = start[0];
      const double before = (start.back() - start[0]).norm();
      auto solver = testing::boundSolver(GetParam(), skeleton, chain);
      const Result<SolveResult> result = solver->solve(pose, target, {});
      ASSERT_TRUE(result.ok());
      EXPECT_TRUE(testing::allFinite(pose));
      EXPECT_LE(result->positionError, before + 1e-6);
      EXPECT_TRUE(result->reachable);
    }
  }
}

TEST_P(JacobianRobustness, StraightChainFoldsBackToATargetAtItsRoot) {
  // Straight along the target direction, every column is orthogonal to the error: the solver must bend out.
  const Skeleton skeleton = testing::makeChainSkeleton(5, 0.1f, 8);
  const IkChain chain = testing::chainOf(skeleton);
  Pose pose = Pose::rest(skeleton);
  ChainState state;
  ASSERT_TRUE(state.bind(skeleton, chain));
  state.load(pose);
  straightenTowards(state, state.position(0) + Eigen::Vector3d(0.3, 0.2, 0.1));
  state.store(pose);
  const std::vector<Vec3> start = testing::chainPositions(skeleton, chain, pose);
  IkTarget target;
  target.position = start[0] + 1e-3f * (start.back() - start[0]);
  auto solver = testing::boundSolver(GetParam(), skeleton, chain);
  SolveParameters parameters;
  parameters.maxIterations = GetParam() == SolverKind::kJacobianTranspose ? 2000 : 200;
  parameters.tolerance = 1e-3 * testing::chainReach(skeleton, chain, pose);
  const Result<SolveResult> result = solver->solve(pose, target, parameters);
  ASSERT_TRUE(result.ok());
  EXPECT_TRUE(result->converged) << "error " << result->positionError;
}

TEST_P(JacobianRobustness, ZeroLengthBonesConvergeWithoutNaN) {
  Skeleton skeleton = testing::makeChainSkeleton(6, 0.1f, 5);
  const IkChain chain = testing::chainOf(skeleton);
  skeleton.restPose[chain.joints[2]].translation = Vec3::Zero();
  skeleton.restPose[chain.joints[4]].translation = Vec3::Zero();
  int converged = 0;
  for (unsigned seed = 1; seed <= 20; ++seed) {
    Pose pose = testing::bentPose(skeleton, seed);
    const IkTarget target = testing::reachableTarget(skeleton, chain, seed);
    auto solver = testing::boundSolver(GetParam(), skeleton, chain);
    SolveParameters parameters;
    parameters.maxIterations = GetParam() == SolverKind::kJacobianTranspose ? 400 : 100;
    const Result<SolveResult> result = solver->solve(pose, target, parameters);
    ASSERT_TRUE(result.ok());
    EXPECT_TRUE(testing::allFinite(pose));
    converged += result->converged ? 1 : 0;
  }
  EXPECT_GE(converged, 19);
}

TEST_P(JacobianRobustness, AllZeroLengthBonesKeepThePose) {
  Skeleton skeleton = testing::makeChainSkeleton(4, 0.0f, 5);
  const IkChain chain = testing::chainOf(skeleton);
  Pose pose = testing::bentPose(skeleton, 2);
  IkTarget target;
  target.position = Vec3(0.3f, 1.2f, -0.1f);
  auto solver = testing::boundSolver(GetParam(), skeleton, chain);
  const Result<SolveResult> result = solver->solve(pose, target, {});
  ASSERT_TRUE(result.ok());
  EXPECT_TRUE(testing::allFinite(pose));
  EXPECT_FALSE(result->reachable);
}

TEST_P(JacobianRobustness, SingleJointChainTurnsOnlyForOrientation) {
  const Skeleton skeleton = testing::makeChainSkeleton(1, 0.1f, 5);
  const IkChain chain = testing::chainOf(skeleton);
  ASSERT_EQ(chain.joints.size(), 1u);
  Pose pose = testing::bentPose(skeleton, 2);
  const Pose start = pose;
  IkTarget target;
  target.position = Vec3(0.3f, 1.2f, -0.1f);
  auto solver = testing::boundSolver(GetParam(), skeleton, chain);
  Result<SolveResult> result = solver->solve(pose, target, {});
  ASSERT_TRUE(result.ok());
  EXPECT_TRUE(testing::allFinite(pose));
  EXPECT_LT(pose.local[chain.joints[0]].rotation.angularDistance(start.local[chain.joints[0]].rotation),
            1e-6f);

  target.position = testing::chainPositions(skeleton, chain, pose)[0];
  target.orientation = Quat(Eigen::AngleAxisf(1.0f, Vec3(1.0f, 2.0f, -1.0f).normalized()));
  SolveParameters parameters;
  parameters.maxIterations = 200;
  result = solver->solve(pose, target, parameters);
  ASSERT_TRUE(result.ok());
  EXPECT_TRUE(result->converged) << "orientation error " << result->orientationError;
  EXPECT_LT(testing::effectorOrientation(skeleton, chain, pose).angularDistance(*target.orientation), 2e-3f);
}

TEST_P(JacobianRobustness, NonFiniteTargetsAreRejectedAndThePoseIsUntouched) {
  const Skeleton skeleton = testing::makeChainSkeleton(4, 0.1f, 5);
  const IkChain chain = testing::chainOf(skeleton);
  auto solver = testing::boundSolver(GetParam(), skeleton, chain);
  const Pose start = testing::bentPose(skeleton, 3);
  const float nan = std::numeric_limits<float>::quiet_NaN();
  const float inf = std::numeric_limits<float>::infinity();
  std::vector<IkTarget> bad(4);
  bad[0].position = Vec3(nan, 0.0f, 0.0f);
  bad[1].position = Vec3(0.0f, inf, 0.0f);
  bad[2].position = Vec3(0.1f, 1.0f, 0.0f);
  bad[2].orientation = Quat(nan, 0.0f, 0.0f, 0.0f);
  bad[3].position = Vec3(0.1f, 1.0f, 0.0f);
  bad[3].positionWeight = -inf;
  for (const IkTarget& target : bad) {
    Pose pose = start;
    const Result<SolveResult> result = solver->solve(pose, target, {});
    ASSERT_FALSE(result.ok());
    EXPECT_FALSE(result.error().message.empty());
    for (int joint = 0; joint < skeleton.jointCount(); ++joint) {
      EXPECT_EQ(pose.local[joint].rotation.coeffs(), start.local[joint].rotation.coeffs());
    }
  }
}

TEST_P(JacobianRobustness, UnboundSolverAndWrongPoseSizeAreErrors) {
  const Skeleton skeleton = testing::makeChainSkeleton(4, 0.1f, 5);
  const IkChain chain = testing::chainOf(skeleton);
  auto unbound = createJacobianSolver(GetParam(), {});
  ASSERT_NE(unbound, nullptr);
  EXPECT_EQ(unbound->kind(), GetParam());
  Pose pose = Pose::rest(skeleton);
  EXPECT_FALSE(unbound->solve(pose, IkTarget{}, {}).ok());
  auto solver = testing::boundSolver(GetParam(), skeleton, chain);
  Pose small;
  small.local.resize(2);
  const Result<SolveResult> result = solver->solve(small, IkTarget{}, {});
  ASSERT_FALSE(result.ok());
  EXPECT_EQ(result.error().code, ErrorCode::kUsage);
}

TEST_P(JacobianRobustness, BindRejectsABrokenChain) {
  const Skeleton skeleton = testing::makeChainSkeleton(4, 0.1f, 5);
  IkChain chain = testing::chainOf(skeleton);
  std::swap(chain.joints[1], chain.joints[2]);
  auto solver = createJacobianSolver(GetParam(), {});
  EXPECT_FALSE(solver->bind(skeleton, chain).ok());
}

TEST_P(JacobianRobustness, NonUnitScalesConverge) {
  for (const Vec3& scale : {Vec3(1.6f, 1.6f, 1.6f), Vec3(0.5f, 0.5f, 0.5f), Vec3(1.0f, 1.5f, 0.8f)}) {
    const Skeleton skeleton = testing::makeChainSkeleton(5, 0.1f, 5, 1, scale);
    const IkChain chain = testing::chainOf(skeleton);
    int converged = 0;
    for (unsigned seed = 1; seed <= 20; ++seed) {
      Pose pose = testing::bentPose(skeleton, seed);
      const IkTarget target = testing::reachableTarget(skeleton, chain, seed);
      auto solver = testing::boundSolver(GetParam(), skeleton, chain);
      SolveParameters parameters;
      parameters.maxIterations = GetParam() == SolverKind::kJacobianTranspose ? 400 : 100;
      parameters.tolerance = 1e-3 * testing::chainReach(skeleton, chain, pose);
      const Result<SolveResult> result = solver->solve(pose, target, parameters);
      ASSERT_TRUE(result.ok());
      EXPECT_TRUE(testing::allFinite(pose));
      converged += result->converged ? 1 : 0;
      const Vec3 effector = testing::chainPositions(skeleton, chain, pose).back();
      EXPECT_NEAR((effector - target.position).norm(), result->positionError, 1e-4);
    }
    EXPECT_GE(converged, 19) << "scale " << scale.transpose();
  }
}

TEST_P(JacobianRobustness, SameInputGivesTheSameOutput) {
  const Skeleton skeleton = testing::makeChainSkeleton(8, 0.1f, 5);
  IkChain chain = testing::chainOf(skeleton);
  JointConstraint cone;
  cone.joint = chain.joints[3];
  cone.coneAngle = 0.5f;
  chain.constraints.push_back(cone);
  const Pose start = testing::bentPose(skeleton, 3);
  IkTarget target = testing::reachableTarget(skeleton, chain, 17);
  target.orientation = Quat(Eigen::AngleAxisf(0.5f, Vec3::UnitZ()));
  Pose first = start;
  Pose second = start;
  auto a = testing::boundSolver(GetParam(), skeleton, chain);
  auto b = testing::boundSolver(GetParam(), skeleton, chain);
  const Result<SolveResult> ra = a->solve(first, target, {});
  ASSERT_TRUE(b->solve(second, IkTarget{}, {}).ok());  // b has solved something else before
  second = start;
  const Result<SolveResult> rb = b->solve(second, target, {});
  ASSERT_TRUE(ra.ok() && rb.ok());
  EXPECT_EQ(ra->iterations, rb->iterations);
  EXPECT_EQ(ra->positionError, rb->positionError);
  for (int joint = 0; joint < skeleton.jointCount(); ++joint) {
    EXPECT_EQ(first.local[joint].rotation.coeffs(), second.local[joint].rotation.coeffs());
  }
}

TEST_P(JacobianRobustness, AlreadySolvedTakesNoIterations) {
  const Skeleton skeleton = testing::makeChainSkeleton(4, 0.1f, 5);
  const IkChain chain = testing::chainOf(skeleton);
  Pose pose = testing::bentPose(skeleton, 3);
  IkTarget target;
  target.position = testing::chainPositions(skeleton, chain, pose).back();
  auto solver = testing::boundSolver(GetParam(), skeleton, chain);
  const Result<SolveResult> result = solver->solve(pose, target, {});
  ASSERT_TRUE(result.ok());
  EXPECT_EQ(result->iterations, 0);
  EXPECT_TRUE(result->converged);
}

TEST(JacobianFactory, OnlyJacobianKindsAreCreated) {
  for (SolverKind kind : allSolverKinds()) {
    const bool jacobian =
        std::find(kJacobianKinds.begin(), kJacobianKinds.end(), kind) != kJacobianKinds.end();
    EXPECT_EQ(createJacobianSolver(kind, {}) != nullptr, jacobian) << toString(kind);
  }
  for (SolverKind kind : kJacobianKinds) EXPECT_EQ(createSolver(kind)->kind(), kind);
}

INSTANTIATE_TEST_SUITE_P(Kinds, JacobianRobustness, ::testing::ValuesIn(kJacobianKinds),
                         [](const auto& test) { return testing::kindName(test.param); });

}  // namespace
}  // namespace rigforge
