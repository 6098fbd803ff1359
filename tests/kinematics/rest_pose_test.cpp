#include "rigforge/kinematics/rest_pose.hpp"

#include <gtest/gtest.h>

#include "synthetic_character.hpp"

namespace rigforge {
namespace {

TEST(RestPose, PoseAsRestKeepsThePosedMesh) {
  Character character = testing::makeSyntheticCharacter();
  const Pose pose = samplePose(character.skeletons[0], character.clips[0], 0.45f);
  std::vector<Pose> poses = testing::restPoses(character);
  poses[0] = pose;
  std::vector<Vec3> posedNormals;
  const std::vector<Vec3> posed = testing::worldVertices(character, poses, &posedNormals);
  const std::vector<Vec3> restBefore = testing::worldVertices(character, testing::restPoses(character));
  ASSERT_GT(testing::maxDistance(posed, restBefore), 0.01f);  // the pose really moves the mesh

  ASSERT_TRUE(applyPoseAsRestPose(character, 0, pose).ok());
  EXPECT_TRUE(character.validate().ok());
  // At the new rest pose every skin matrix is the identity, so skinned vertices are the baked ones, and they
  // equal the vertices posed before (rigid meshes follow their node to the same place too).
  std::vector<Vec3> restNormals;
  const std::vector<Vec3> rest =
      testing::worldVertices(character, testing::restPoses(character), &restNormals);
  EXPECT_LT(testing::maxDistance(rest, posed), 1e-5f);
  EXPECT_LT(testing::maxDistance(restNormals, posedNormals), 1e-5f);
  EXPECT_LT(
      testing::maxDistance(character.meshes[0].primitives[0].positions,
                           std::vector<Vec3>(rest.begin(), rest.begin() + character.meshes[0].vertexCount())),
      1e-5f);
  for (int joint = 0; joint < pose.jointCount(); ++joint) {
    EXPECT_EQ(character.skeletons[0].restPose[joint].translation, pose.local[joint].translation);
  }
  // Posing the new rest character with the same clip still works and keeps unit normals.
  std::vector<Vec3> normals;
  testing::worldVertices(character, testing::clipPoses(character, 0, 0.1f), &normals);
  for (const Vec3& normal : normals) EXPECT_NEAR(normal.norm(), 1.0f, 1e-5f);
}

TEST(RestPose, RejectsWrongPoseSizeAndSkeletonIndex) {
  Character character = testing::makeSyntheticCharacter();
  const Character before = character;
  Pose pose = Pose::rest(character.skeletons[0]);
  pose.local.pop_back();
  EXPECT_FALSE(applyPoseAsRestPose(character, 0, pose).ok());
  EXPECT_FALSE(applyPoseAsRestPose(character, 3, Pose::rest(character.skeletons[0])).ok());
  pose = Pose::rest(character.skeletons[0]);
  pose.local[2].scale = Vec3::Zero();  // singular: no inverse bind matrix exists
  EXPECT_FALSE(applyPoseAsRestPose(character, 0, pose).ok());
  EXPECT_EQ(character.meshes[0].primitives[0].positions, before.meshes[0].primitives[0].positions);
  EXPECT_EQ(character.skins[0].inverseBindMatrices, before.skins[0].inverseBindMatrices);
}

TEST(RestPose, InverseBindMatricesGiveBackTheLocalRest) {
  testing::SyntheticOptions options;
  options.seed = 1234;
  options.jointScales = true;
  Character character = testing::makeSyntheticCharacter(options);
  const std::vector<Transform> original = character.skeletons[0].restPose;
  std::mt19937 random(99);
  for (Transform& rest : character.skeletons[0].restPose) {
    rest.translation += testing::randomVector(random, 0.2f);
    rest.rotation = rest.rotation * testing::randomRotation(random, 0.5f);
  }
  ASSERT_TRUE(restPoseFromInverseBindMatrices(character, 0).ok());
  const Skeleton& skeleton = character.skeletons[0];
  const int skinned = static_cast<int>(character.skins[0].joints.size());
  for (int joint = 0; joint < skeleton.jointCount(); ++joint) {
    const Transform& rest = skeleton.restPose[joint];
    if (joint >= skinned) {  // not in the skin: the perturbed value is kept
      EXPECT_NE(rest.translation, original[joint].translation);
      continue;
    }
    EXPECT_LT((rest.translation - original[joint].translation).norm(), 1e-4f) << "joint " << joint;
    EXPECT_LT(rest.rotation.angularDistance(original[joint].rotation), 1e-3f) << "joint " << joint;
    EXPECT_LT((rest.scale - original[joint].scale).norm(), 1e-4f) << "joint " << joint;
  }
  EXPECT_TRUE(character.source.warnings.empty());
}

TEST(RestPose, SingularInverseBindMatrixIsAnError) {
  Character character = testing::makeSyntheticCharacter();
  character.skins[0].inverseBindMatrices[3].setZero();
  const Status status = restPoseFromInverseBindMatrices(character, 0);
  ASSERT_FALSE(status.ok());
  EXPECT_NE(status.error().location.find("inverseBindMatrices[3]"), std::string::npos)
      << status.error().toString();
  EXPECT_FALSE(restPoseFromInverseBindMatrices(character, 5).ok());
}

}  // namespace
}  // namespace rigforge
