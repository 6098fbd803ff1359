#include "rigforge/rig/synthetic_humanoid.hpp"

#include <gtest/gtest.h>

#include "mesh_test_util.hpp"
#include "rigforge/io/character_file.hpp"
#include "rigforge/kinematics/forward_kinematics.hpp"
#include "support/gltf_validator.hpp"
#include "support/test_paths.hpp"

namespace rigforge {
namespace {

using J = HumanoidJoint;

Vec3 joint(const SyntheticHumanoid& h, J j) { return h.jointPositions[static_cast<int>(j)]; }

TEST(SyntheticHumanoid, TPoseIsWatertightWithItsSkeletonInside) {
  Result<SyntheticHumanoid> humanoid = generateHumanoid(tPose());
  ASSERT_TRUE(humanoid.ok()) << humanoid.error().toString();
  const Primitive& mesh = humanoid->mesh;
  EXPECT_GT(mesh.vertexCount(), 5000);
  EXPECT_LT(mesh.vertexCount(), 50000);
  EXPECT_EQ(testing::countBadEdges(mesh.indices), 0);
  EXPECT_GT(testing::signedVolume(mesh.positions, mesh.indices), 0.0);
  EXPECT_NEAR(humanoid->height, 1.75f, 0.02f);
  float minY = 1e9f, minX = 1e9f, maxX = -1e9f;
  for (const Vec3& p : mesh.positions) {
    minY = std::min(minY, p.y());
    minX = std::min(minX, p.x());
    maxX = std::max(maxX, p.x());
  }
  EXPECT_NEAR(minY, 0.0f, 1e-6f);
  EXPECT_NEAR(maxX - minX, humanoid->height, 0.12f * humanoid->height) << "T-pose arm span ≈ height";
  EXPECT_NEAR(maxX, -minX, 0.01f) << "left-right symmetric";
  for (int j = 0; j < kHumanoidJointCount; ++j) {
    if (static_cast<J>(j) == J::kHeadTop) continue;  // on the surface by definition
    EXPECT_GT(testing::windingNumber(mesh.positions, mesh.indices, humanoid->jointPositions[j]), 0.5)
        << humanoidJointName(static_cast<J>(j)) << " is outside the mesh";
  }
  EXPECT_GT(joint(*humanoid, J::kLeftHand).x(), 0.6f) << "left is +X";
  EXPECT_GT(joint(*humanoid, J::kLeftToeBase).z(), joint(*humanoid, J::kLeftFoot).z()) << "facing +Z";
}

// The designed reference skin: normalized, each limb's middle on its own bone alone, blends only near joints,
// and attachable as a skin that leaves the rest pose in place.
TEST(SyntheticHumanoid, ReferenceSkinWeighsEachPartByItsBoneAndBlendsAtJoints) {
  Result<SyntheticHumanoid> humanoid = generateHumanoid(aPose());
  ASSERT_TRUE(humanoid.ok());
  const VertexInfluences& skin = humanoid->referenceSkin;
  ASSERT_EQ(skin.perVertex, 4);
  ASSERT_EQ(skin.vertexCount(), humanoid->mesh.vertexCount());
  const Vec3 midForearm = 0.5f * (joint(*humanoid, J::kLeftForeArm) + joint(*humanoid, J::kLeftHand));
  const Vec3 elbow = joint(*humanoid, J::kLeftForeArm);
  int forearm = 0, blendedAtElbow = 0;
  for (int v = 0; v < skin.vertexCount(); ++v) {
    float total = 0.0f;
    for (int k = 0; k < 4; ++k) total += skin.weights[v * 4 + k];
    ASSERT_NEAR(total, 1.0f, 1e-5f);
    const Vec3& p = humanoid->mesh.positions[v];
    if ((p - midForearm).norm() < 0.04f) {
      ++forearm;
      EXPECT_EQ(skin.joints[v * 4], static_cast<int>(J::kLeftForeArm));
      EXPECT_GT(skin.weights[v * 4], 0.99f);
    }
    if ((p - elbow).norm() < 0.06f && skin.weights[v * 4] < 0.8f) ++blendedAtElbow;
  }
  EXPECT_GT(forearm, 20);
  EXPECT_GT(blendedAtElbow, 10) << "the elbow blends upper arm and forearm";
  Result<Character> character = toCharacterWithReferenceSkin(*humanoid);
  ASSERT_TRUE(character.ok()) << character.error().toString();
  ASSERT_EQ(character->skins.size(), 1u);
  EXPECT_EQ(character->instances[0].skin, 0);
  EXPECT_TRUE(character->validate().ok());
}

TEST(SyntheticHumanoid, SkeletonMatchesJointPositionsAndBoneAxesPointAtChildren) {
  SyntheticHumanoidParams params = aPose();
  params.elbowBend = 30.0f;
  params.kneeBend = 20.0f;
  params.legSpread = 10.0f;
  Result<SyntheticHumanoid> humanoid = generateHumanoid(params);
  ASSERT_TRUE(humanoid.ok()) << humanoid.error().toString();
  const Skeleton& skeleton = humanoid->skeleton;
  ASSERT_TRUE(skeleton.validate().ok()) << skeleton.validate().error().toString();
  ASSERT_EQ(skeleton.jointCount(), kHumanoidJointCount);
  EXPECT_EQ(skeleton.findJoint("LeftForeArm"), static_cast<int>(J::kLeftForeArm));
  const std::vector<Mat4> model = computeModelMatrices(skeleton, Pose::rest(skeleton));
  for (int j = 0; j < kHumanoidJointCount; ++j) {
    const Vec3 position = model[j].topRightCorner<3, 1>();
    EXPECT_LT((position - humanoid->jointPositions[j]).norm(), 1e-4f) << skeleton.jointNames[j];
    for (int child : skeleton.children(j)) {
      if (j == static_cast<int>(J::kHips) && child != static_cast<int>(J::kSpine)) continue;
      if (j == static_cast<int>(J::kSpine2) && child != static_cast<int>(J::kNeck)) continue;
      const Vec3 yAxis = model[j].block<3, 1>(0, 1);
      const Vec3 toChild = (humanoid->jointPositions[child] - position).normalized();
      EXPECT_GT(yAxis.dot(toChild), 0.9999f) << skeleton.jointNames[j] << " +Y does not point at its child";
    }
  }
  // Elbow bend is forward, knee bend backward, feet on the floor.
  EXPECT_GT(joint(*humanoid, J::kLeftHand).z(), joint(*humanoid, J::kLeftForeArm).z() + 0.05f);
  EXPECT_LT(joint(*humanoid, J::kLeftFoot).z(), joint(*humanoid, J::kLeftLeg).z() - 0.05f);
  float minY = 1e9f;
  for (const Vec3& p : humanoid->mesh.positions) minY = std::min(minY, p.y());
  EXPECT_NEAR(minY, 0.0f, 1e-6f);
  EXPECT_NEAR(joint(*humanoid, J::kLeftArm).x(), -joint(*humanoid, J::kRightArm).x(), 1e-5f);
}

TEST(SyntheticHumanoid, HeightProportionsAndResolutionFollowTheParameters) {
  SyntheticHumanoidParams tall = tPose();
  tall.height = 2.0f;
  tall.voxelSize = 0.02f;
  SyntheticHumanoidParams shortFine = aPose();
  shortFine.height = 1.5f;
  shortFine.voxelSize = 0.008f;
  Result<SyntheticHumanoid> a = generateHumanoid(tall);
  Result<SyntheticHumanoid> b = generateHumanoid(shortFine);
  ASSERT_TRUE(a.ok() && b.ok());
  EXPECT_NEAR(a->height, 2.0f, 0.03f);
  EXPECT_NEAR(b->height, 1.5f, 0.02f);
  EXPECT_LT(a->mesh.vertexCount(), b->mesh.vertexCount()) << "finer voxels give more vertices";
  SyntheticHumanoidParams longLegs = aPose();
  longLegs.legRatio = 0.55f;
  Result<SyntheticHumanoid> c = generateHumanoid(longLegs);
  ASSERT_TRUE(c.ok());
  EXPECT_NEAR(joint(*c, J::kLeftUpLeg).y() / c->height, 0.55f, 0.02f);
}

TEST(SyntheticHumanoid, SameParametersGiveTheSameMesh) {
  const SyntheticHumanoidParams params = randomHumanoidParams(42, 0.015f);
  EXPECT_EQ(params.height, randomHumanoidParams(42).height);
  EXPECT_NE(params.height, randomHumanoidParams(43).height);
  Result<SyntheticHumanoid> a = generateHumanoid(params);
  Result<SyntheticHumanoid> b = generateHumanoid(params);
  ASSERT_TRUE(a.ok() && b.ok());
  EXPECT_EQ(a->mesh.positions, b->mesh.positions);
  EXPECT_EQ(a->mesh.indices, b->mesh.indices);
}

TEST(SyntheticHumanoid, RejectsOutOfRangeParameters) {
  SyntheticHumanoidParams params;
  params.height = 2.5f;
  Result<SyntheticHumanoid> tooTall = generateHumanoid(params);
  ASSERT_FALSE(tooTall.ok());
  EXPECT_EQ(tooTall.error().location, "SyntheticHumanoidParams.height");
  params = {};
  params.voxelSize = std::numeric_limits<float>::quiet_NaN();
  EXPECT_FALSE(generateHumanoid(params).ok());
  params.voxelSize = 1e-4f;
  Result<SyntheticHumanoid> tooFine = generateHumanoid(params);
  ASSERT_FALSE(tooFine.ok());
  EXPECT_NE(tooFine.error().message.find("400 million"), std::string::npos);
}

TEST(SyntheticHumanoid, ExportsAsAValidGlb) {
  Result<SyntheticHumanoid> humanoid = generateHumanoid(tPose());
  ASSERT_TRUE(humanoid.ok());
  const std::string path = testing::outputDir("synthetic_humanoid") + "/t_pose.glb";
  ASSERT_TRUE(saveCharacter(toCharacter(*humanoid), path).ok());
  EXPECT_TRUE(testing::passesGltfValidator(path));
}

}  // namespace
}  // namespace rigforge
