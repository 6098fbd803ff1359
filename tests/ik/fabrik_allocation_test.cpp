// Counts heap allocations during solves: after bind, a heuristic solve allocates nothing.
#include <gtest/gtest.h>

#include <atomic>
#include <cstdlib>
#include <new>

#include "ccd_fabrik_checks.hpp"

namespace {
std::atomic<bool> counting{false};
std::atomic<long> allocations{0};
}  // namespace

// The replacement pair below is matched (malloc/free); GCC 12 still reports the free as mismatched.
#pragma GCC diagnostic ignored "-Wmismatched-new-delete"

void* operator new(std::size_t size) {
  if (counting.load(std::memory_order_relaxed)) allocations.fetch_add(1, std::memory_order_relaxed);
  if (void* memory = std::malloc(size == 0 ? 1 : size)) return memory;
  throw std::bad_alloc();
}
void operator delete(void* memory) noexcept { std::free(memory); }
void operator delete(void* memory, std::size_t) noexcept { std::free(memory); }

namespace rigforge::testing {
namespace {

struct AllocationCase {
  SolverKind kind;
  SolverSettings settings;
  int joints;
  bool limits;
};

class SolveAllocations : public ::testing::TestWithParam<AllocationCase> {};

SolverSettings hybridSettings() {
  SolverSettings settings;
  settings.hybridFirst = SolverKind::kFabrik;
  settings.hybridSecond = SolverKind::kCcdBackward;
  return settings;
}

INSTANTIATE_TEST_SUITE_P(Heuristic, SolveAllocations,
                         ::testing::Values(AllocationCase{SolverKind::kFabrik, {}, 10, false},
                                           AllocationCase{SolverKind::kFabrik, {}, 10, true},
                                           AllocationCase{SolverKind::kCcdBackward, {}, 10, true},
                                           AllocationCase{SolverKind::kCcdForward, {}, 10, false},
                                           AllocationCase{SolverKind::kTwoBone, {}, 3, true},
                                           AllocationCase{SolverKind::kHybrid, hybridSettings(), 6, true}));

TEST_P(SolveAllocations, SolveDoesNotAllocate) {
  Skeleton skeleton = makeChainSkeleton(GetParam().joints, 0.1f, 4);
  IkChain chain = chainOf(skeleton);
  if (GetParam().limits) addMixedLimits(chain);
  BoundSolver bound =
      bindSolver(GetParam().kind, GetParam().settings, skeleton, chain, bentPose(skeleton, 5));
  std::vector<IkTarget> targets;
  for (unsigned seed = 1; seed <= 20; ++seed) targets.push_back(reachableTarget(skeleton, chain, seed));
  targets.push_back(targetAtDistance(rootOf(bound, bound.start), reachOf(bound, bound.start), 2.0f, 1));
  targets.push_back(targets.front());
  targets.back().orientation = Quat(Eigen::AngleAxisf(0.5f, Vec3::UnitZ()));
  Pose pose = bound.start;
  allocations = 0;
  counting = true;
  for (const IkTarget& target : targets) {
    std::copy(bound.start.local.begin(), bound.start.local.end(), pose.local.begin());
    const bool ok = bound.solver->solve(pose, target, {}).ok();
    counting = false;
    ASSERT_TRUE(ok);
    counting = true;
  }
  counting = false;
  EXPECT_EQ(allocations.load(), 0);
}

}  // namespace
}  // namespace rigforge::testing
