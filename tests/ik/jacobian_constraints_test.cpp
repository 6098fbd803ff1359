#include <gtest/gtest.h>

#include "jacobian_layout.hpp"
#include "jacobian_test_util.hpp"

namespace rigforge {
namespace {

using testing::kJacobianKinds;

enum class LimitSet { kHinges, kCones, kTwists, kMixed };

std::string limitName(LimitSet set) {
  switch (set) {
    case LimitSet::kHinges:
      return "hinges";
    case LimitSet::kCones:
      return "cones";
    case LimitSet::kTwists:
      return "twists";
    case LimitSet::kMixed:
      return "mixed";
  }
  return "?";
}

// Limits on every joint of `chain` of one kind (or a mix: hinge, cone + twist, cone alternating).
void addLimits(IkChain& chain, LimitSet set) {
  for (size_t i = 0; i < chain.joints.size(); ++i) {
    JointConstraint limit;
    limit.joint = chain.joints[i];
    const LimitSet kind = set == LimitSet::kMixed ? static_cast<LimitSet>(i % 3) : set;
    switch (kind) {
      case LimitSet::kHinges:
        limit.kind = ConstraintKind::kHinge;
        limit.axis = i % 2 == 0 ? Vec3(1.0f, 0.0f, 0.0f) : Vec3(0.0f, 0.0f, 1.0f);
        limit.minAngle = -0.4f;
        limit.maxAngle = 1.1f;
        chain.constraints.push_back(limit);
        break;
      case LimitSet::kCones:
        limit.kind = ConstraintKind::kBallSocket;
        limit.coneAngle = 0.5f;
        chain.constraints.push_back(limit);
        break;
      default:
        limit.kind = ConstraintKind::kBallSocket;
        limit.coneAngle = 0.9f;
        chain.constraints.push_back(limit);
        limit.kind = ConstraintKind::kTwist;
        limit.minAngle = -0.15f;
        limit.maxAngle = 0.2f;
        chain.constraints.push_back(limit);
        break;
    }
  }
}

// `pose` with the chain projected onto its limits.
Pose projected(const Skeleton& skeleton, const IkChain& chain, Pose pose) {
  ChainState state;
  EXPECT_TRUE(state.bind(skeleton, chain));
  state.load(pose);
  for (int i = 0; i < state.size(); ++i) state.applyConstraints(i);
  state.updateFrom(0);
  state.store(pose);
  return pose;
}

class JacobianLimits : public ::testing::TestWithParam<std::tuple<SolverKind, LimitSet>> {};

TEST_P(JacobianLimits, LimitsHoldAfterEverySolveAndFeasibleTargetsAreReached) {
  const auto [kind, set] = GetParam();
  const Skeleton skeleton = testing::makeChainSkeleton(7, 0.1f, 12);
  IkChain chain = testing::chainOf(skeleton);
  addLimits(chain, set);
  auto solver = testing::boundSolver(kind, skeleton, chain);
  ASSERT_NE(solver, nullptr);
  const int targets = 60;
  int converged = 0;
  for (int t = 0; t < targets; ++t) {
    const unsigned seed = 500u + static_cast<unsigned>(t);
    // A target the limited chain can reach: the effector of a random pose projected onto the limits.
    const Pose source = projected(skeleton, chain, testing::bentPose(skeleton, seed * 31u + 7u, 1.0f));
    IkTarget target;
    target.position = testing::chainPositions(skeleton, chain, source).back();
    Pose pose = testing::bentPose(skeleton, seed, 0.8f);  // the start may violate the limits
    SolveParameters parameters;
    parameters.maxIterations = kind == SolverKind::kJacobianTranspose ? 500 : 100;
    parameters.tolerance = 1e-3 * testing::chainReach(skeleton, chain, pose);
    const Result<SolveResult> result = solver->solve(pose, target, parameters);
    ASSERT_TRUE(result.ok());
    ASSERT_TRUE(testing::allFinite(pose));
    EXPECT_LE(testing::violationOf(skeleton, chain, pose), 1e-4) << "target " << t;
    converged += result->converged ? 1 : 0;
  }
  // Limits make local minima: ask for most, not all, feasible targets.
  EXPECT_GE(converged, targets * 7 / 10) << converged << " of " << targets;
}

TEST_P(JacobianLimits, LimitsHoldForUnreachableAndOrientedTargets) {
  const auto [kind, set] = GetParam();
  const Skeleton skeleton = testing::makeChainSkeleton(5, 0.1f, 13);
  IkChain chain = testing::chainOf(skeleton);
  addLimits(chain, set);
  auto solver = testing::boundSolver(kind, skeleton, chain);
  for (unsigned seed = 1; seed <= 10; ++seed) {
    Pose pose = testing::bentPose(skeleton, seed);
    const Vec3 root = testing::chainPositions(skeleton, chain, pose)[0];
    IkTarget target = testing::targetAtDistance(root, 0.4f, seed % 2 == 0 ? 1.8f : 0.6f, seed);
    target.orientation = Quat(Eigen::AngleAxisf(0.3f * seed, Vec3(1.0f, 1.0f, 0.0f).normalized()));
    const Result<SolveResult> result = solver->solve(pose, target, {});
    ASSERT_TRUE(result.ok());
    ASSERT_TRUE(testing::allFinite(pose));
    EXPECT_LE(testing::violationOf(skeleton, chain, pose), 1e-4) << "seed " << seed;
  }
}

TEST(JacobianLimits, PinnedHingeStaysAtItsLimit) {
  const Skeleton skeleton = testing::makeChainSkeleton(3, 0.2f, 2, 0);
  IkChain chain = testing::chainOf(skeleton);
  JointConstraint hinge;
  hinge.joint = chain.joints[0];
  hinge.kind = ConstraintKind::kHinge;
  hinge.axis = Vec3(0.0f, 0.0f, 1.0f);
  hinge.minAngle = -0.2f;
  hinge.maxAngle = 0.2f;
  chain.constraints.push_back(hinge);
  auto solver = testing::boundSolver(SolverKind::kDampedLeastSquares, skeleton, chain);
  Pose pose = Pose::rest(skeleton);
  const std::vector<Vec3> start = testing::chainPositions(skeleton, chain, pose);
  IkTarget target;  // far to the side the hinge cannot turn to
  target.position = start[0] + Vec3(-0.3f, 0.05f, 0.0f);
  const Result<SolveResult> result = solver->solve(pose, target, {});
  ASSERT_TRUE(result.ok());
  EXPECT_LE(testing::violationOf(skeleton, chain, pose), 1e-4);
  ChainState state;
  ASSERT_TRUE(state.bind(skeleton, chain));
  state.load(pose);
  JacobianLayout layout;
  layout.build(state, skeleton);
  EXPECT_NEAR(std::abs(layout.hingeAngle(state, 0)), 0.2, 1e-4);
}

INSTANTIATE_TEST_SUITE_P(Kinds, JacobianLimits,
                         ::testing::Combine(::testing::ValuesIn(kJacobianKinds),
                                            ::testing::Values(LimitSet::kHinges, LimitSet::kCones,
                                                              LimitSet::kTwists, LimitSet::kMixed)),
                         [](const auto& test) {
                           return testing::kindName(std::get<0>(test.param)) + "_" +
                                  limitName(std::get<1>(test.param));
                         });

}  // namespace
}  // namespace rigforge
