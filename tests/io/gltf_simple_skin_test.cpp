// assimp's glTF2/simple_skin: imported with its skin (2 joints), its animation, and joint world transforms
// from RigForge's TRS chain equal to the products of the node matrices read directly with tinygltf.
#include <gtest/gtest.h>
#include <tiny_gltf.h>

#include "rigforge/io/gltf.hpp"
#include "rigforge/kinematics/forward_kinematics.hpp"
#include "support/gltf_validator.hpp"
#include "support/test_paths.hpp"

namespace rigforge {
namespace {

const std::string kPath = testing::modelPath("glTF2/simple_skin/simple_skin.gltf");

// Node i's local matrix as glTF defines it: `matrix`, or T·R·S from its own fields, in double precision.
Eigen::Matrix4d nodeMatrix(const tinygltf::Node& node) {
  if (node.matrix.size() == 16) return Eigen::Map<const Eigen::Matrix4d>(node.matrix.data());
  Eigen::Affine3d affine = Eigen::Affine3d::Identity();
  if (node.translation.size() == 3)
    affine.translate(Eigen::Vector3d(node.translation[0], node.translation[1], node.translation[2]));
  if (node.rotation.size() == 4) {
    affine.rotate(Eigen::Quaterniond(node.rotation[3], node.rotation[0], node.rotation[1], node.rotation[2])
                      .normalized());
  }
  if (node.scale.size() == 3) affine.scale(Eigen::Vector3d(node.scale[0], node.scale[1], node.scale[2]));
  return affine.matrix();
}

TEST(GltfSimpleSkin, ImportsSkinJointsAndAnimation) {
  Result<Character> character = loadGltf(kPath);
  ASSERT_TRUE(character.ok()) << character.error().toString();
  ASSERT_EQ(character->skeletons.size(), 1u);
  EXPECT_EQ(character->skeletons[0].jointCount(), 3);
  ASSERT_EQ(character->skins.size(), 1u);
  EXPECT_EQ(character->skins[0].joints.size(), 2u);
  EXPECT_EQ(character->skins[0].inverseBindMatrices.size(), 2u);
  EXPECT_NEAR(character->skins[0].inverseBindMatrices[1](1, 3), -1.0f, 1e-6f);
  ASSERT_EQ(character->instances.size(), 1u);
  EXPECT_EQ(character->instances[0].skin, 0);
  ASSERT_EQ(character->clips.size(), 1u);
  ASSERT_EQ(character->clips[0].tracks.size(), 1u);
  EXPECT_FALSE(character->clips[0].tracks[0].rotation.empty());
  EXPECT_GT(character->clips[0].duration(), 0.0f);
  const VertexInfluences& influences = character->meshes[0].primitives[0].influences;
  EXPECT_EQ(influences.perVertex, 4);
  EXPECT_EQ(influences.vertexCount(), character->meshes[0].primitives[0].vertexCount());
  const std::string out = testing::outputDir("gltf_simple_skin") + "/simple_skin.glb";
  ASSERT_TRUE(saveGltf(*character, out).ok());
  EXPECT_TRUE(testing::passesGltfValidator(out));
}

TEST(GltfSimpleSkin, WorldTransformsMatchTinygltfNodeMatrices) {
  Result<Character> character = loadGltf(kPath);
  ASSERT_TRUE(character.ok()) << character.error().toString();
  tinygltf::TinyGLTF loader;
  tinygltf::Model model;
  std::string error;
  std::string warning;
  ASSERT_TRUE(loader.LoadASCIIFromFile(&model, &error, &warning, kPath)) << error;

  std::vector<Eigen::Matrix4d> world(model.nodes.size(), Eigen::Matrix4d::Identity());
  std::vector<int> parent(model.nodes.size(), -1);
  for (size_t n = 0; n < model.nodes.size(); ++n) {
    for (int child : model.nodes[n].children) parent[static_cast<size_t>(child)] = static_cast<int>(n);
  }
  for (size_t n = 0; n < model.nodes.size(); ++n) {
    Eigen::Matrix4d matrix = nodeMatrix(model.nodes[n]);
    for (int up = parent[n]; up != -1; up = parent[static_cast<size_t>(up)]) {
      matrix = nodeMatrix(model.nodes[static_cast<size_t>(up)]) * matrix;
    }
    world[n] = matrix;
  }
  const Skeleton& skeleton = character->skeletons[0];
  const std::vector<Mat4> modelSpace = computeModelMatrices(skeleton, Pose::rest(skeleton));
  for (size_t n = 0; n < model.nodes.size(); ++n) {
    const std::string name = model.nodes[n].name.empty() ? "node_" + std::to_string(n) : model.nodes[n].name;
    const int joint = skeleton.findJoint(name);
    ASSERT_GE(joint, 0) << name;
    EXPECT_TRUE(modelSpace[static_cast<size_t>(joint)].cast<double>().isApprox(world[n], 1e-6))
        << name << "\n"
        << modelSpace[static_cast<size_t>(joint)] << "\nvs\n"
        << world[n];
  }
  EXPECT_FALSE(world[2].isIdentity());
}

}  // namespace
}  // namespace rigforge
