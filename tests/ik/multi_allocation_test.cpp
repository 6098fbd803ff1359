#include <gtest/gtest.h>

#include <array>
#include <atomic>
#include <cstdlib>
#include <new>

#include "multi_test_rigs.hpp"
#include "rigforge/ik/armature_solver.hpp"

// Counts every heap allocation of this test program, so that a solve can be checked to make none.
namespace {
std::atomic<long> allocations{0};
}  // namespace

// GCC cannot see that these replacements pair malloc with free.
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic ignored "-Wmismatched-new-delete"
#endif

void* operator new(std::size_t size) {
  ++allocations;
  if (void* memory = std::malloc(size == 0 ? 1 : size)) return memory;
  throw std::bad_alloc();
}
void* operator new[](std::size_t size) { return operator new(size); }
void operator delete(void* memory) noexcept { std::free(memory); }
void operator delete[](void* memory) noexcept { std::free(memory); }
void operator delete(void* memory, std::size_t) noexcept { std::free(memory); }
void operator delete[](void* memory, std::size_t) noexcept { std::free(memory); }

namespace rigforge {
namespace {

class NoAllocation : public ::testing::TestWithParam<ArmatureMode> {};

TEST_P(NoAllocation, SolveAllocatesNothingAfterBind) {
  const Skeleton skeleton = testing::multiTestSkeleton();
  IkArmature armature = testing::twoArmArmature(skeleton, GetParam());
  if (GetParam() == ArmatureMode::kPriority) {
    armature.chains[0] = {testing::chainOf(skeleton, "hips", "chest", "spine"), 0};
    armature.chains[1] = {testing::chainOf(skeleton, "leftShoulder", "leftHand", "left"), 1};
  }
  armature.settings.nullSpaceGain = 0.1;
  JointConstraint elbow;
  elbow.joint = skeleton.findJoint("leftForeArm");
  elbow.kind = ConstraintKind::kHinge;
  elbow.axis = Vec3::UnitY();
  elbow.minAngle = -1.0f;
  elbow.maxAngle = 1.0f;
  for (ArmatureChain& entry : armature.chains) {
    if (entry.chain.name == "left") entry.chain.constraints = {elbow};
  }
  ArmatureSolver solver;
  ASSERT_TRUE(solver.bind(skeleton, armature).ok());
  const Pose goal = testing::randomPose(skeleton, 3, 0.5f);
  std::array<IkTarget, 2> targets;
  targets[0].position = testing::jointPosition(skeleton, goal, "leftHand");
  targets[1].position = testing::jointPosition(skeleton, goal, "rightHand") + Vec3(0.0f, 0.0f, 2.0f);
  targets[1].orientation = Quat(Eigen::AngleAxisf(0.3f, Vec3::UnitX()));
  std::array<SolveResult, 2> results;
  Pose pose = Pose::rest(skeleton);
  ASSERT_TRUE(solver.solve(pose, targets, {}, results).ok());  // warm-up
  pose = Pose::rest(skeleton);
  const long before = allocations.load();
  Result<ArmatureSolveSummary> summary = solver.solve(pose, targets, {}, results);
  const long made = allocations.load() - before;
  ASSERT_TRUE(summary.ok());
  EXPECT_EQ(made, 0) << toString(GetParam());
}

INSTANTIATE_TEST_SUITE_P(Armature, NoAllocation,
                         ::testing::Values(ArmatureMode::kMultiFabrik, ArmatureMode::kJacobian,
                                           ArmatureMode::kSequential, ArmatureMode::kPriority),
                         [](const auto& param) {
                           std::string name(toString(param.param));
                           std::erase(name, '-');
                           return name;
                         });

}  // namespace
}  // namespace rigforge
