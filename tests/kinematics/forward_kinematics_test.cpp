#include "rigforge/kinematics/forward_kinematics.hpp"

#include <gtest/gtest.h>

#include "support/test_math.hpp"
#include "synthetic_character.hpp"

namespace rigforge {
namespace {

using testing::aboutZ;
using testing::expectNear;
using testing::kHalfPi;

TEST(ForwardKinematics, HandComputedChainWithRotationsAndScale) {
  // root at (1,0,0) turned 90° about Z; child 1 m along the root's x; grandchild scaled by 2 and offset
  // (0,1,0).
  Skeleton skeleton;
  skeleton.addJoint("root", kNoParent, Transform{Vec3(1, 0, 0), aboutZ(kHalfPi)});
  skeleton.addJoint("child", 0, Transform{Vec3(1, 0, 0), aboutZ(kHalfPi), Vec3::Constant(2.0f)});
  skeleton.addJoint("grandchild", 1, Transform{Vec3(0, 1, 0)});
  const std::vector<Vec3> positions = computeJointPositions(skeleton, Pose::rest(skeleton));
  ASSERT_EQ(positions.size(), 3u);
  expectNear(positions[0], Vec3(1, 0, 0));
  // The root's x axis points along world +y.
  expectNear(positions[1], Vec3(1, 1, 0));
  // The child is turned 180° in total and scaled by 2: its local (0,1,0) is world (0,-2,0).
  expectNear(positions[2], Vec3(1, -1, 0));
  const std::vector<Mat4> model = computeModelMatrices(skeleton, Pose::rest(skeleton));
  expectNear(model[2].col(0).head<3>(), Vec3(-2, 0, 0));
  EXPECT_EQ(model[2].row(3), Eigen::RowVector4f(0, 0, 0, 1));
}

TEST(ForwardKinematics, SeveralRootsAndTheRootMatrix) {
  Skeleton skeleton;
  skeleton.addJoint("a", kNoParent, Transform{Vec3(0, 1, 0)});
  skeleton.addJoint("b", kNoParent, Transform{Vec3(2, 0, 0), aboutZ(kHalfPi)});
  skeleton.addJoint("bChild", 1, Transform{Vec3(0, 0.5f, 0)});
  skeleton.addJoint("aChild", 0, Transform{Vec3(0, 0, 3)});
  Pose pose = Pose::rest(skeleton);
  std::vector<Mat4> model(4);
  Mat4 root = Mat4::Identity();
  root.topLeftCorner<3, 3>() = Quat(Eigen::AngleAxisf(kHalfPi, Vec3::UnitY())).toRotationMatrix();
  root.topRightCorner<3, 1>() = Vec3(10, 0, 0);
  ForwardKinematicsJob job{skeleton.parents, pose.local, model};
  ASSERT_TRUE(job.validate().ok());
  job.run();
  expectNear(model[2].topRightCorner<3, 1>(), Vec3(1.5f, 0, 0));
  expectNear(model[3].topRightCorner<3, 1>(), Vec3(0, 1, 3));
  job.root = &root;
  ASSERT_TRUE(job.validate().ok());
  job.run();
  // 90° about Y maps (x, y, z) to (z, y, −x), then the offset 10 along x.
  expectNear(model[0].topRightCorner<3, 1>(), Vec3(10, 1, 0));
  expectNear(model[2].topRightCorner<3, 1>(), Vec3(10, 0, -1.5f));
  expectNear(model[3].topRightCorner<3, 1>(), Vec3(13, 1, 0));
}

TEST(ForwardKinematics, MatchesProductOfTrsMatrices) {
  testing::SyntheticOptions options;
  options.jointScales = true;
  const Character character = testing::makeSyntheticCharacter(options);
  const Skeleton& skeleton = character.skeletons[0];
  const Pose pose = samplePose(skeleton, character.clips[0], 0.37f);
  const std::vector<Mat4> model = computeModelMatrices(skeleton, pose);
  for (int joint = 0; joint < skeleton.jointCount(); ++joint) {
    Mat4 expected = pose.local[joint].matrix();
    for (int parent = skeleton.parents[joint]; parent != kNoParent; parent = skeleton.parents[parent]) {
      expected = pose.local[parent].matrix() * expected;
    }
    EXPECT_LT((model[joint] - expected).cwiseAbs().maxCoeff(), 1e-5f) << "joint " << joint;
  }
}

TEST(ForwardKinematics, ValidateRejectsSizeMismatch) {
  const std::vector<int> parents{kNoParent, 0};
  const std::vector<Transform> local(1);
  std::vector<Mat4> model(2);
  const ForwardKinematicsJob job{parents, local, model};
  const Status status = job.validate();
  ASSERT_FALSE(status.ok());
  EXPECT_NE(status.error().message.find("expected 2"), std::string::npos) << status.error().message;
}

TEST(ForwardKinematics, ValidateRejectsMissingOutput) {
  const std::vector<int> parents{kNoParent, 0};
  const std::vector<Transform> local(2);
  const ForwardKinematicsJob job{parents, local, {}};
  EXPECT_FALSE(job.validate().ok());
}

TEST(ForwardKinematics, ValidateRejectsChildBeforeParent) {
  const std::vector<int> parents{1, kNoParent};
  const std::vector<Transform> local(2);
  std::vector<Mat4> model(2);
  const ForwardKinematicsJob job{parents, local, model};
  const Status status = job.validate();
  ASSERT_FALSE(status.ok());
  EXPECT_NE(status.error().message.find("joint 0"), std::string::npos) << status.error().message;
}

TEST(ForwardKinematics, ValidateRejectsSelfParentAndNegativeIndex) {
  const std::vector<Transform> local(2);
  std::vector<Mat4> model(2);
  const std::vector<int> self{kNoParent, 1};
  EXPECT_FALSE((ForwardKinematicsJob{self, local, model}.validate().ok()));
  const std::vector<int> negative{kNoParent, -7};
  EXPECT_FALSE((ForwardKinematicsJob{negative, local, model}.validate().ok()));
}

TEST(ForwardKinematics, ValidateRejectsProjectiveOrNonFiniteRoot) {
  const std::vector<int> parents{kNoParent};
  const std::vector<Transform> local(1);
  std::vector<Mat4> model(1);
  Mat4 root = Mat4::Identity();
  root(3, 0) = 0.5f;
  EXPECT_FALSE((ForwardKinematicsJob{parents, local, model, &root}.validate().ok()));
  root = Mat4::Identity();
  root(0, 3) = std::numeric_limits<float>::infinity();
  EXPECT_FALSE((ForwardKinematicsJob{parents, local, model, &root}.validate().ok()));
}

TEST(ForwardKinematics, InvalidSkeletonGivesIdentityFromConvenience) {
  Skeleton skeleton;
  skeleton.addJoint("a", kNoParent, Transform{Vec3(1, 2, 3)});
  Pose pose;  // wrong size: no joints
  const std::vector<Mat4> model = computeModelMatrices(skeleton, pose);
  ASSERT_EQ(model.size(), 1u);
  EXPECT_TRUE(model[0].isIdentity());
}

}  // namespace
}  // namespace rigforge
