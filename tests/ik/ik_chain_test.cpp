#include "rigforge/ik/ik_chain.hpp"

#include <gtest/gtest.h>

#include "ik_test_chains.hpp"

namespace rigforge {
namespace {

Skeleton branchedSkeleton() {
  Skeleton skeleton;
  skeleton.name = "branched";
  const int hips = skeleton.addJoint("hips", kNoParent);
  const int spine = skeleton.addJoint("spine", hips);
  skeleton.addJoint("head", spine);
  const int thigh = skeleton.addJoint("thigh", hips);
  const int knee = skeleton.addJoint("knee", thigh);
  skeleton.addJoint("foot", knee);
  return skeleton;
}

TEST(MakeChain, WalksFromTheEffectorUpToTheRoot) {
  const Skeleton skeleton = branchedSkeleton();
  const Result<IkChain> leg = makeChain(skeleton, "hips", "foot");
  ASSERT_TRUE(leg) << leg.error().toString();
  EXPECT_EQ(leg->joints, (std::vector<int>{0, 3, 4, 5}));
  EXPECT_TRUE(validateChain(skeleton, *leg));
  const Result<IkChain> single = makeChain(skeleton, "knee", "knee");
  ASSERT_TRUE(single);
  EXPECT_EQ(single->joints, std::vector<int>{4});
}

TEST(MakeChain, RejectsMissingJointsAndOtherBranches) {
  const Skeleton skeleton = branchedSkeleton();
  EXPECT_FALSE(makeChain(skeleton, "hip", "foot"));
  EXPECT_FALSE(makeChain(skeleton, "hips", "toe"));
  const Result<IkChain> across = makeChain(skeleton, "spine", "foot");
  ASSERT_FALSE(across);
  EXPECT_NE(across.error().message.find("another branch"), std::string::npos);
}

TEST(ValidateChain, RejectsWrongOrderBranchesAndBadConstraints) {
  const Skeleton skeleton = branchedSkeleton();
  IkChain chain;
  chain.joints = {5, 4, 3};
  const Status reversed = validateChain(skeleton, chain);
  ASSERT_FALSE(reversed);
  EXPECT_NE(reversed.error().message.find("parent"), std::string::npos);
  chain.joints = {0, 1, 4};
  EXPECT_FALSE(validateChain(skeleton, chain)) << "a jump to another branch";
  chain.joints = {};
  EXPECT_FALSE(validateChain(skeleton, chain));
  chain.joints = {0, 99};
  EXPECT_FALSE(validateChain(skeleton, chain));
  chain.joints = {3, 4, 5};
  JointConstraint outside;
  outside.joint = 1;
  chain.constraints = {outside};
  EXPECT_FALSE(validateChain(skeleton, chain));
  chain.constraints = {};
  chain.weight = -1.0f;
  EXPECT_FALSE(validateChain(skeleton, chain));
}

}  // namespace
}  // namespace rigforge
