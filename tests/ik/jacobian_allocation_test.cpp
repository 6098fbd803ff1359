// Checks that a bound Jacobian-family solver never allocates inside `solve`. Eigen allocates with malloc, not
// operator new, so this executable counts calls to malloc itself (forwarding to glibc's implementation);
// under a sanitizer, which owns malloc, the test is skipped.
#include <gtest/gtest.h>

#include <cstddef>
#include <functional>

#include "jacobian_test_util.hpp"

#if defined(__has_feature)
#if __has_feature(address_sanitizer) || __has_feature(memory_sanitizer) || __has_feature(thread_sanitizer)
#define RIGFORGE_UNDER_SANITIZER 1
#endif
#endif
#if defined(__SANITIZE_ADDRESS__) || defined(__SANITIZE_THREAD__)
#define RIGFORGE_UNDER_SANITIZER 1
#endif

namespace {
bool gCounting = false;
long gAllocations = 0;
}  // namespace

#if !defined(RIGFORGE_UNDER_SANITIZER) && defined(__GLIBC__)
extern "C" {
void* __libc_malloc(std::size_t size);
void* __libc_calloc(std::size_t count, std::size_t size);
void* __libc_realloc(void* pointer, std::size_t size);
void* __libc_memalign(std::size_t alignment, std::size_t size);

void* malloc(std::size_t size) {
  if (gCounting) ++gAllocations;
  return __libc_malloc(size);
}
void* calloc(std::size_t count, std::size_t size) {
  if (gCounting) ++gAllocations;
  return __libc_calloc(count, size);
}
void* realloc(void* pointer, std::size_t size) {
  if (gCounting) ++gAllocations;
  return __libc_realloc(pointer, size);
}
void* memalign(std::size_t alignment, std::size_t size) {
  if (gCounting) ++gAllocations;
  return __libc_memalign(alignment, size);
}
void* aligned_alloc(std::size_t alignment, std::size_t size) {
  if (gCounting) ++gAllocations;
  return __libc_memalign(alignment, size);
}
int posix_memalign(void** out, std::size_t alignment, std::size_t size) {
  if (gCounting) ++gAllocations;
  *out = __libc_memalign(alignment, size);
  return *out == nullptr ? 12 : 0;
}
}
#define RIGFORGE_COUNTS_MALLOC 1
#endif

namespace rigforge {
namespace {

class JacobianAllocation : public ::testing::TestWithParam<SolverKind> {};

long allocationsDuring(const std::function<void()>& work) {
  gAllocations = 0;
  gCounting = true;
  work();
  gCounting = false;
  return gAllocations;
}

TEST_P(JacobianAllocation, SolveDoesNotAllocateAfterBind) {
#ifndef RIGFORGE_COUNTS_MALLOC
  GTEST_SKIP() << "malloc is owned by a sanitizer here";
#else
  ASSERT_GT(allocationsDuring([] {  // the counter sees Eigen's allocations
              Eigen::VectorXd probe = Eigen::VectorXd::Zero(100);
              asm volatile("" : : "r"(probe.data()) : "memory");
            }),
            0);
  const Skeleton skeleton = testing::makeChainSkeleton(10, 0.1f, 4);
  IkChain chain = testing::chainOf(skeleton);
  JointConstraint hinge;
  hinge.joint = chain.joints[2];
  hinge.kind = ConstraintKind::kHinge;
  hinge.axis = Vec3(1.0f, 0.0f, 0.0f);
  hinge.minAngle = -0.3f;
  hinge.maxAngle = 0.3f;
  chain.constraints.push_back(hinge);
  JointConstraint cone;
  cone.joint = chain.joints[5];
  cone.coneAngle = 0.4f;
  chain.constraints.push_back(cone);
  auto solver = testing::boundSolver(GetParam(), skeleton, chain);
  ASSERT_NE(solver, nullptr);
  std::vector<IkTarget> targets;
  std::vector<Pose> poses;
  for (unsigned seed = 1; seed <= 6; ++seed) {
    IkTarget target = testing::reachableTarget(skeleton, chain, seed);
    if (seed % 2 == 0) target.orientation = Quat(Eigen::AngleAxisf(0.4f * seed, Vec3::UnitY()));
    if (seed == 5) target.position *= 5.0f;  // out of reach
    targets.push_back(target);
    poses.push_back(testing::bentPose(skeleton, seed));
  }
  const long count = allocationsDuring([&] {
    for (size_t i = 0; i < targets.size(); ++i) {
      const Result<SolveResult> result = solver->solve(poses[i], targets[i], {});
      if (!result.ok()) gAllocations += 1000;
    }
  });
  EXPECT_EQ(count, 0);
#endif
}

INSTANTIATE_TEST_SUITE_P(Kinds, JacobianAllocation, ::testing::ValuesIn(testing::kJacobianKinds),
                         [](const auto& test) { return testing::kindName(test.param); });

}  // namespace
}  // namespace rigforge
