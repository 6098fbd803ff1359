#include "rigforge/rig/weights_skin.hpp"

#include <gtest/gtest.h>

#include "rig/weights_shapes.hpp"
#include "rigforge/io/character_file.hpp"
#include "rigforge/kinematics/forward_kinematics.hpp"
#include "rigforge/kinematics/skinning.hpp"
#include "rigforge/rig/weights.hpp"
#include "support/gltf_validator.hpp"
#include "support/test_paths.hpp"

namespace rigforge {
namespace {

// A static two-bone cylinder on a chain skeleton, with heat weights attached: a skinned Character.
Character makeSkinnedCylinder() {
  const testing::ShapeMesh shape = testing::makeCylinder(0.1f, 0.0f, 2.0f, 20, 12);
  Character character;
  character.name = "cylinder";
  character.skeletons.push_back(testing::makeChain(2, 1.0f));
  Mesh mesh;
  mesh.name = "tube";
  Primitive primitive;
  primitive.positions = shape.positions;
  primitive.indices = shape.indices;
  mesh.primitives.push_back(primitive);
  character.meshes.push_back(mesh);
  character.instances.push_back({0, 0, -1, -1});
  WeightsOptions options;
  options.joints = {0, 1};
  Result<SkinWeights> weights =
      computeSkinWeights({shape.positions, shape.indices}, character.skeletons[0], options);
  EXPECT_TRUE(weights.ok());
  Result<Skin> skin = makeRestPoseSkin(character.skeletons[0], 0, options.joints, "tube_skin");
  EXPECT_TRUE(skin.ok());
  EXPECT_TRUE(remapInfluencesToSkin(weights->influences, *skin).ok());
  EXPECT_TRUE(attachSkin(character, 0, *skin, {weights->influences}).ok());
  return character;
}

TEST(WeightsSkin, RestPoseSkinLeavesTheMeshInPlaceAndBendsAtTheJoint) {
  Character character = makeSkinnedCylinder();
  ASSERT_TRUE(character.validate().ok()) << character.validate().error().toString();
  ASSERT_EQ(character.instances[0].skin, 0);
  const Skin& skin = character.skins[0];
  const Skeleton& skeleton = character.skeletons[0];
  const Primitive& primitive = character.meshes[0].primitives[0];
  Pose pose = Pose::rest(skeleton);
  std::vector<Mat4> matrices(skin.joints.size());
  computeSkinMatrices(skin, computeModelMatrices(skeleton, pose), matrices);
  Primitive rest;
  ASSERT_TRUE(skinPrimitive(primitive, matrices, rest).ok());
  for (int v = 0; v < primitive.vertexCount(); ++v)
    EXPECT_LT((rest.positions[v] - primitive.positions[v]).norm(), 1e-5f);
  // Bend the second joint 90° about +Z: the top end swings to −X, the bottom stays.
  pose.local[1].rotation = Quat(Eigen::AngleAxisf(1.5707963f, Vec3::UnitZ()));
  computeSkinMatrices(skin, computeModelMatrices(skeleton, pose), matrices);
  Primitive bent;
  ASSERT_TRUE(skinPrimitive(primitive, matrices, bent).ok());
  const int topCentre = primitive.vertexCount() - 1;
  const int bottomCentre = primitive.vertexCount() - 2;
  EXPECT_NEAR(bent.positions[topCentre].x(), -1.0f, 0.05f);
  EXPECT_NEAR(bent.positions[topCentre].y(), 1.0f, 0.05f);
  EXPECT_LT((bent.positions[bottomCentre] - primitive.positions[bottomCentre]).norm(), 1e-4f);
  const std::string out = testing::outputDir("weights_skin") + "/tube.glb";
  ASSERT_TRUE(saveCharacter(character, out).ok());
  EXPECT_TRUE(testing::passesGltfValidator(out));
}

TEST(WeightsSkin, TransferToTheOriginalMeshFollowsTheMap) {
  VertexInfluences welded;
  welded.perVertex = 4;
  welded.joints = {3, 0, 0, 0, 5, 3, 0, 0};
  welded.weights = {1, 0, 0, 0, 0.75f, 0.25f, 0, 0};
  const std::vector<std::uint32_t> map = {1, 0, 1};
  Result<VertexInfluences> original = transferInfluences(welded, map);
  ASSERT_TRUE(original.ok());
  EXPECT_EQ(original->vertexCount(), 3);
  EXPECT_EQ(original->joints[0], 5);
  EXPECT_EQ(original->joints[4], 3);
  EXPECT_FLOAT_EQ(original->weights[9], 0.25f);
  const std::vector<std::uint32_t> bad = {2};
  EXPECT_FALSE(transferInfluences(welded, bad).ok());
}

TEST(WeightsSkin, MismatchesAreRejectedWithoutChange) {
  Character character = makeSkinnedCylinder();
  const Character before = character;
  Skin skin = character.skins[0];
  EXPECT_FALSE(attachSkin(character, 3, skin, {}).ok());
  EXPECT_FALSE(attachSkin(character, 0, skin, {}).ok());
  VertexInfluences shortInfluences;
  shortInfluences.perVertex = 4;
  shortInfluences.joints = {0, 0, 0, 0};
  shortInfluences.weights = {1, 0, 0, 0};
  EXPECT_FALSE(attachSkin(character, 0, skin, {shortInfluences}).ok());
  EXPECT_EQ(character.skins.size(), before.skins.size());
  EXPECT_EQ(character.meshes[0].primitives[0].influences.weights,
            before.meshes[0].primitives[0].influences.weights);
  VertexInfluences foreign = before.meshes[0].primitives[0].influences;
  foreign.joints[0] = 2;  // skeleton joint 2 is not in the skin
  foreign.weights[0] = 1.0f;
  EXPECT_FALSE(remapInfluencesToSkin(foreign, skin).ok());
  const std::vector<int> repeated = {0, 0};
  EXPECT_FALSE(makeRestPoseSkin(character.skeletons[0], 0, repeated, "x").ok());
}

}  // namespace
}  // namespace rigforge
