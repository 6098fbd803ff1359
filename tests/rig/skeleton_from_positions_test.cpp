#include "skeleton_from_positions.hpp"

#include <gtest/gtest.h>

#include "rigforge/kinematics/forward_kinematics.hpp"

namespace rigforge {
namespace {

TEST(SkeletonFromPositions, ReordersParentsFirstAndPointsYAtTheChild) {
  // Given child-first: hand, forearm, shoulder (root).
  const std::vector<std::string> names = {"hand", "forearm", "shoulder", "tip"};
  const std::vector<int> parents = {1, 2, -1, 0};
  const std::vector<Vec3> positions = {Vec3(0.6f, 1.4f, 0.0f), Vec3(0.3f, 1.4f, 0.1f), Vec3(0.0f, 1.4f, 0.0f),
                                       Vec3(0.8f, 1.4f, 0.0f)};
  Result<SkeletonFromPositions> built = skeletonFromPositions(names, parents, positions);
  ASSERT_TRUE(built) << built.error().toString();
  const Skeleton& skeleton = built->skeleton;
  EXPECT_TRUE(skeleton.validate());
  EXPECT_EQ(skeleton.jointNames, (std::vector<std::string>{"shoulder", "forearm", "hand", "tip"}));
  EXPECT_EQ(built->newIndexOf, (std::vector<int>{2, 1, 0, 3}));
  const std::vector<Mat4> model = computeModelMatrices(skeleton, Pose::rest(skeleton));
  for (int input = 0; input < 4; ++input) {
    const Vec3 at = model[built->newIndexOf[input]].topRightCorner<3, 1>();
    EXPECT_NEAR((at - positions[input]).norm(), 0.0f, 1e-5f) << names[input];
  }
  for (int j = 0; j + 1 < 4; ++j) {
    const Vec3 y = model[j].topLeftCorner<3, 3>() * Vec3::UnitY();
    const Vec3 toChild = (model[j + 1].topRightCorner<3, 1>() - model[j].topRightCorner<3, 1>()).normalized();
    EXPECT_NEAR(y.dot(toChild), 1.0f, 1e-5f) << skeleton.jointNames[j];
    const Vec3 z = model[j].topLeftCorner<3, 3>() * Vec3::UnitZ();
    EXPECT_GT(z.z(), 0.9f) << "roll keeps +Z forward";
  }
  EXPECT_TRUE(skeleton.restPose[3].rotation.isApprox(Quat::Identity())) << "a leaf keeps its parent's frame";
}

TEST(SkeletonFromPositions, ABoneAlongZRollsAboutX) {
  Result<SkeletonFromPositions> built =
      skeletonFromPositions({"heel", "toe"}, {-1, 0}, {Vec3(0, 0, 0), Vec3(0, 0, 0.2f)});
  ASSERT_TRUE(built);
  const Mat3 frame = built->skeleton.restPose[0].rotation.toRotationMatrix();
  EXPECT_NEAR(frame.col(1).z(), 1.0f, 1e-6f);
  EXPECT_NEAR(std::abs(frame.col(0).x()), 1.0f, 1e-6f);
  EXPECT_NEAR(frame.determinant(), 1.0f, 1e-5f);
}

TEST(SkeletonFromPositions, RejectsCyclesDuplicatesAndNaN) {
  EXPECT_FALSE(skeletonFromPositions({"a", "b"}, {1, 0}, {Vec3::Zero(), Vec3::Ones()}));
  EXPECT_FALSE(skeletonFromPositions({"a", "a"}, {-1, 0}, {Vec3::Zero(), Vec3::Ones()}));
  EXPECT_FALSE(skeletonFromPositions({"a", "b"}, {-1, 0}, {Vec3::Zero(), Vec3(NAN, 0, 0)}));
  EXPECT_FALSE(skeletonFromPositions({"a", "b"}, {-1, 5}, {Vec3::Zero(), Vec3::Ones()}));
  EXPECT_FALSE(skeletonFromPositions({"a"}, {-1, 0}, {Vec3::Zero()}));
}

}  // namespace
}  // namespace rigforge
