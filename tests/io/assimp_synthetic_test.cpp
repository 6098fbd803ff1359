// Scenes built in code and written as Assimp's own binary format (assbin), to reach the repairs that the
// test models do not: more than 8 weights per vertex, weights that do not sum to one, duplicate and empty
// node names, animation keys at identical times and 0 ticks per second.
#include <assimp/scene.h>
#include <gtest/gtest.h>

#include <assimp/Exporter.hpp>

#include "assimp_test_helpers.hpp"

namespace rigforge {
namespace {

constexpr unsigned kNodes = 12;  // bone nodes in the chain
constexpr unsigned kBones = 10;  // of them skinning bones (not the duplicate-named and the unnamed node)

aiNode* makeNode(const char* name, aiNode* parent, const aiVector3D& offset) {
  aiNode* node = new aiNode(name);
  node->mParent = parent;
  node->mTransformation = aiMatrix4x4::Translation(offset, node->mTransformation);
  return node;
}

// A root, a mesh node, and a chain of kNodes nodes (two of them called "bone", one unnamed); kBones of them
// skin one triangle whose first vertex every bone weighs by 0.2 (10 weights summing to 2), the others weighed
// by the first bone alone. One animation at 0 ticks per second with two keys at the same time.
std::string writeScene(const std::string& dir) {
  aiScene scene;
  scene.mRootNode = new aiNode("root");
  aiNode* meshNode = makeNode("body", scene.mRootNode, aiVector3D(0, 0, 0));
  meshNode->mNumMeshes = 1;
  meshNode->mMeshes = new unsigned[1]{0};
  std::vector<aiNode*> bones;
  aiNode* parent = scene.mRootNode;
  const char* names[kNodes] = {"hips", "bone", "bone", "", "b4", "b5", "b6", "b7", "b8", "b9", "b10", "b11"};
  for (unsigned b = 0; b < kNodes; ++b) {
    aiNode* bone = makeNode(names[b], parent, aiVector3D(0, b == 0 ? 0.0f : 0.2f, 0));
    parent->mNumChildren = 1;
    parent->mChildren = new aiNode* [1] { bone };
    bones.push_back(bone);
    parent = bone;
  }
  // The root holds the mesh node and the chain.
  aiNode* chain = scene.mRootNode->mChildren[0];
  delete[] scene.mRootNode->mChildren;
  scene.mRootNode->mNumChildren = 2;
  scene.mRootNode->mChildren = new aiNode* [2] { meshNode, chain };

  aiMesh* mesh = new aiMesh;
  mesh->mPrimitiveTypes = aiPrimitiveType_TRIANGLE;
  mesh->mNumVertices = 3;
  mesh->mVertices = new aiVector3D[3]{{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
  mesh->mNormals = new aiVector3D[3]{{0, 0, 1}, {0, 0, 1}, {0, 0, 1}};
  mesh->mNumFaces = 1;
  mesh->mFaces = new aiFace[1];
  mesh->mFaces[0].mNumIndices = 3;
  mesh->mFaces[0].mIndices = new unsigned[3]{0, 1, 2};
  mesh->mNumBones = kBones;
  mesh->mBones = new aiBone*[kBones];
  aiMatrix4x4 global;
  unsigned made = 0;
  for (unsigned n = 0; n < kNodes; ++n) {
    global = global * bones[n]->mTransformation;
    if (n == 2 || n == 3) continue;  // Assimp requires unique bone names; these nodes are not bones
    aiBone* bone = new aiBone;
    bone->mName = aiString(names[n]);
    bone->mOffsetMatrix = aiMatrix4x4(global).Inverse();
    const unsigned count = made == 0 ? 3 : 1;
    bone->mNumWeights = count;
    bone->mWeights = new aiVertexWeight[count];
    bone->mWeights[0] = aiVertexWeight(0, 0.2f);
    for (unsigned w = 1; w < count; ++w) bone->mWeights[w] = aiVertexWeight(w, 1.0f);
    mesh->mBones[made++] = bone;
  }
  scene.mNumMeshes = 1;
  scene.mMeshes = new aiMesh* [1] { mesh };
  scene.mNumMaterials = 1;
  scene.mMaterials = new aiMaterial* [1] { new aiMaterial };

  aiAnimation* animation = new aiAnimation;
  animation->mName = aiString("wave");
  animation->mTicksPerSecond = 0.0;
  animation->mDuration = 50.0;
  aiNodeAnim* channel = new aiNodeAnim;
  channel->mNodeName = aiString("hips");
  channel->mNumPositionKeys = 3;
  channel->mPositionKeys = new aiVectorKey[3]{{0.0, {0, 0, 0}}, {25.0, {0, 1, 0}}, {25.0, {0, 2, 0}}};
  channel->mNumRotationKeys = 1;
  channel->mRotationKeys = new aiQuatKey[1]{{0.0, aiQuaternion()}};
  animation->mNumChannels = 1;
  animation->mChannels = new aiNodeAnim* [1] { channel };
  scene.mNumAnimations = 1;
  scene.mAnimations = new aiAnimation* [1] { animation };

  const std::string path = dir + "/synthetic.assbin";
  Assimp::Exporter exporter;
  EXPECT_EQ(exporter.Export(&scene, "assbin", path), AI_SUCCESS) << exporter.GetErrorString();
  return path;
}

TEST(AssimpSynthetic, RepairsAreMadeAndReported) {
  ImportOptions options;
  options.convertToMetresYUp = false;
  Result<Character> result = loadWithAssimp(writeScene(testing::outputDir("assimp_synthetic")), options);
  ASSERT_TRUE(result.ok()) << result.error().toString();
  const Character& character = *result;

  // Names: duplicates made unique, the empty one filled, each with a warning.
  const Skeleton& skeleton = character.skeletons[0];
  EXPECT_GE(skeleton.findJoint("bone"), 0);
  EXPECT_GE(skeleton.findJoint("bone_1"), 0);
  EXPECT_TRUE(testing::hasWarning(character, "renamed 1 nodes"));
  EXPECT_TRUE(testing::hasWarning(character, "gave names to 1 unnamed"));

  // Influences: vertex 0 had 10 weights summing to 2 → the 8 largest kept, normalized, both warned.
  ASSERT_EQ(character.meshes.size(), 1u);
  const Primitive& primitive = character.meshes[0].primitives[0];
  ASSERT_EQ(primitive.influences.perVertex, 8);
  float sum = 0.0f;
  for (int k = 0; k < 8; ++k) sum += primitive.influences.weights[k];
  EXPECT_NEAR(sum, 1.0f, 1e-5f);
  EXPECT_NEAR(primitive.influences.weights[0], 1.0f / 8.0f, 1e-5f);
  EXPECT_TRUE(testing::hasWarning(character, "kept the 8 largest bone weights of 1 vertices"));
  EXPECT_TRUE(testing::hasWarning(character, "did not sum to one"));
  EXPECT_EQ(primitive.influences.weights[8], 1.0f);  // vertex 1: bone 0 alone
  EXPECT_LT(testing::maxDistance(testing::skinnedPositions(character, character.instances[0], primitive),
                                 primitive.positions),
            1e-5f);

  // Clip: 0 ticks per second read at 25, the key repeated at 25 ticks merged (the later value wins).
  ASSERT_EQ(character.clips.size(), 1u);
  const JointTracks* hips = character.clips[0].findTracks(skeleton.findJoint("hips"));
  ASSERT_NE(hips, nullptr);
  ASSERT_EQ(hips->translation.keyCount(), 2);
  EXPECT_FLOAT_EQ(hips->translation.times[1], 1.0f);
  EXPECT_FLOAT_EQ(hips->translation.values[1].y(), 2.0f);
  EXPECT_TRUE(testing::hasWarning(character, "read at 25"));
  EXPECT_TRUE(testing::hasWarning(character, "shared a time"));
}

}  // namespace
}  // namespace rigforge
