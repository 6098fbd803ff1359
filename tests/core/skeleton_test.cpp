#include "rigforge/core/skeleton.hpp"

#include <gtest/gtest.h>

namespace rigforge {
namespace {

Skeleton makeChain() {
  Skeleton skeleton;
  skeleton.name = "chain";
  const int hips = skeleton.addJoint("Hips", kNoParent, Transform{Vec3(0, 1, 0)});
  const int spine = skeleton.addJoint("Spine", hips, Transform{Vec3(0, 0.2f, 0)});
  skeleton.addJoint("LeftUpLeg", hips, Transform{Vec3(0.1f, -0.05f, 0)});
  skeleton.addJoint("Head", spine, Transform{Vec3(0, 0.4f, 0)});
  return skeleton;
}

TEST(Skeleton, FindsJointsChildrenAndDepth) {
  const Skeleton skeleton = makeChain();
  EXPECT_EQ(skeleton.findJoint("Spine"), 1);
  EXPECT_EQ(skeleton.findJoint("Tail"), -1);
  EXPECT_EQ(skeleton.children(0), (std::vector<int>{1, 2}));
  EXPECT_EQ(skeleton.depth(3), 2);
  EXPECT_TRUE(skeleton.validate().ok());
}

TEST(Skeleton, RejectsChildBeforeParent) {
  Skeleton skeleton = makeChain();
  skeleton.parents[1] = 3;
  const Status status = skeleton.validate();
  ASSERT_FALSE(status.ok());
  EXPECT_NE(status.error().toString().find("'Spine'"), std::string::npos) << status.error().toString();
}

TEST(Skeleton, RejectsDuplicateNames) {
  Skeleton skeleton = makeChain();
  skeleton.jointNames[3] = "Spine";
  const Status status = skeleton.validate();
  ASSERT_FALSE(status.ok());
  EXPECT_NE(status.error().message.find("unique"), std::string::npos);
}

TEST(Skeleton, RejectsNonFiniteRest) {
  Skeleton skeleton = makeChain();
  skeleton.restPose[2].translation.x() = std::numeric_limits<float>::quiet_NaN();
  EXPECT_FALSE(skeleton.validate().ok());
}

TEST(Skeleton, SeveralRootsAreValid) {
  Skeleton skeleton = makeChain();
  skeleton.addJoint("Prop", kNoParent);
  EXPECT_TRUE(skeleton.validate().ok());
}

}  // namespace
}  // namespace rigforge
