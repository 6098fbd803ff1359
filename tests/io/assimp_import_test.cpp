#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <iterator>

#include "assimp_test_helpers.hpp"
#include "rigforge/kinematics/clip_sampler.hpp"

namespace rigforge {
namespace {

using testing::loadModel;

// Skinning the rest pose with model(joint)·IBM reproduces every skinned primitive's bind-pose vertices (in
// model space: as in glTF, a skinned instance's node transform does not apply).
void expectRestSkinningReproducesMesh(const Character& character, float tolerance) {
  int checked = 0;
  for (const MeshInstance& instance : character.instances) {
    if (instance.skin < 0) continue;
    for (const Primitive& primitive : character.meshes[instance.mesh].primitives) {
      const float error = testing::maxDistance(testing::skinnedPositions(character, instance, primitive),
                                               primitive.positions);
      EXPECT_LT(error, tolerance) << character.meshes[instance.mesh].name;
      ++checked;
    }
  }
  EXPECT_GT(checked, 0);
}

// True when the figure stands along +Y: its Y extent is the largest.
bool standsAlongY(const Vec3& extent) { return extent.y() >= extent.x() && extent.y() >= extent.z(); }

TEST(AssimpImport, EpilepticIsARiggedAnimatedHumanWith54Bones) {
  const Character character = loadModel("X/BCN_Epileptic.X");
  ASSERT_EQ(character.skeletons.size(), 1u);
  EXPECT_EQ(character.source.format, "Direct3D XFile");
  // Every aiNode is a joint: $dummy_root, three mesh frames and 54 bone frames.
  EXPECT_EQ(character.skeletons[0].jointCount(), 58);
  ASSERT_EQ(character.meshes.size(), 3u);  // Torso, Head, Legs: one Mesh per mesh frame
  ASSERT_EQ(character.skins.size(), 3u);
  EXPECT_EQ(character.skins[0].joints.size(), 24u);
  EXPECT_EQ(character.skins[1].joints.size(), 20u);
  EXPECT_EQ(character.skins[2].joints.size(), 10u);
  EXPECT_EQ(testing::boundJointCount(character), 54);
  EXPECT_EQ(character.meshes[0].vertexCount(), 5898);
  EXPECT_EQ(character.meshes[0].triangleCount(), 1966);
  for (const MeshInstance& instance : character.instances) EXPECT_GE(instance.skin, 0);

  ASSERT_EQ(character.clips.size(), 1u);
  const AnimationClip& clip = character.clips[0];
  EXPECT_EQ(clip.name, "Epileptisch");
  EXPECT_NEAR(clip.duration(), 15840.0f / 4800.0f, 1e-4f);  // 15840 ticks at 4800 ticks per second
  EXPECT_EQ(clip.maxKeyCount(), 100);
  EXPECT_EQ(clip.tracks.size(), 57u);  // every node but $dummy_root is animated
}

TEST(AssimpImport, EpilepticEndsUpAHumanHeightAndYUp) {
  const Character character = loadModel("X/BCN_Epileptic.X");
  // As Assimp delivers it the skeleton and the skinned mesh already stand along +Y in metres; only the mesh
  // frames carry a Z-up rotation, which DirectX skinning (like glTF) ignores.
  EXPECT_EQ(character.source.detectedUp, "+Y");
  EXPECT_EQ(character.source.detectedUnit, "m");
  const Vec3 extent = testing::extentOf(testing::allRestPositions(character));
  EXPECT_TRUE(standsAlongY(extent)) << extent.transpose();
  EXPECT_GE(extent.y(), 1.4f);
  EXPECT_LE(extent.y(), 2.1f);

  // The animation stands along +Y too, in the middle of the clip.
  const Skeleton& skeleton = character.skeletons[0];
  const std::vector<Mat4> model = computeModelMatrices(
      skeleton, samplePose(skeleton, character.clips[0], character.clips[0].duration() / 2));
  std::vector<Vec3> joints;
  for (const Skin& skin : character.skins) {
    for (int joint : skin.joints) joints.push_back(model[joint].topRightCorner<3, 1>());
  }
  for (const Vec3& p : joints) ASSERT_TRUE(p.allFinite());
  EXPECT_GT(testing::extentOf(joints).y(), 1.0f);
}

TEST(AssimpImport, EpilepticRestSkinningReproducesTheMeshAndIgnoresItsFrame) {
  const Character character = loadModel("X/BCN_Epileptic.X");
  // The mesh frames hold a quarter turn about X that DirectX skinning ignores (the offsets leave it out): the
  // rest pose reproduces the vertices without it, and placing them by the frame would lay the figure down.
  const Skeleton& skeleton = character.skeletons[0];
  const std::vector<Mat4> model = computeModelMatrices(skeleton, Pose::rest(skeleton));
  const MeshInstance& torso = character.instances[0];
  EXPECT_FALSE(model[torso.node].isIdentity(1e-3f));
  expectRestSkinningReproducesMesh(character, 1e-4f);
  const Primitive& primitive = character.meshes[torso.mesh].primitives[0];
  EXPECT_GT(testing::maxDistance(testing::placedPositions(character, torso, primitive), primitive.positions),
            0.3f);
}

TEST(AssimpImport, FbxSkinnedVerticesGetTheirNodeTransformFoldedIn) {
  // FBX offsets start from the mesh node's space (here scaled by 100 and turned about X): the imported
  // vertices are the file's vertices placed by that node, which is what rest-pose skinning gives.
  ImportOptions raw;
  raw.convertToMetresYUp = false;
  const Character character = loadModel("FBX/huesitos.fbx", raw);
  const MeshInstance& instance = character.instances[0];
  ASSERT_GE(instance.skin, 0);
  const Skeleton& skeleton = character.skeletons[0];
  const std::vector<Mat4> model = computeModelMatrices(skeleton, Pose::rest(skeleton));
  const Mat4& node = model[instance.node];
  const float nodeScale = node.topLeftCorner<3, 3>().col(0).norm();
  EXPECT_NEAR(nodeScale, 100.0f, 1e-2f);

  const Primitive& primitive = character.meshes[instance.mesh].primitives[0];
  // Undo the fold with the node matrix: back to small file-space vertices of a unit-scale cylinder.
  const Mat4 undo = node.inverse();
  Vec3 low = Vec3::Constant(1e9f);
  Vec3 high = -low;
  for (const Vec3& p : primitive.positions) {
    const Vec3 local = (undo * p.homogeneous()).head<3>();
    low = low.cwiseMin(local);
    high = high.cwiseMax(local);
  }
  EXPECT_LT((high - low).maxCoeff(), 10.0f);
  EXPECT_GT(testing::extentOf(primitive.positions).maxCoeff(), 100.0f);
  expectRestSkinningReproducesMesh(character, 1e-3f);
}

TEST(AssimpImport, EpilepticWithoutConversionKeepsFileUnitsAndStillSkinsConsistently) {
  ImportOptions options;
  options.convertToMetresYUp = false;
  const Character character = loadModel("X/BCN_Epileptic.X", options);
  expectRestSkinningReproducesMesh(character, 1e-4f);
  EXPECT_TRUE(testing::hasWarning(character, "conversion was turned off"));
}

TEST(AssimpImport, EpilepticForcedZUpIsRotatedToLieAlongZ) {
  ImportOptions options;
  options.up = UpAxis::kZ;
  const Character character = loadModel("X/BCN_Epileptic.X", options);
  EXPECT_EQ(character.source.detectedUp, "+Z");
  // The figure stood along +Y; converting "from +Z" turns Y into −Z, so it now lies along Z.
  const Vec3 extent = testing::extentOf(testing::allRestPositions(character));
  EXPECT_GT(extent.z(), extent.y());
  expectRestSkinningReproducesMesh(character, 1e-4f);
}

TEST(AssimpImport, TestwusonHasThreeClips) {
  const Character character = loadModel("X/Testwuson.X");
  ASSERT_EQ(character.clips.size(), 3u);
  EXPECT_EQ(character.clips[0].name, "Wuson_Run");
  EXPECT_EQ(character.clips[1].name, "Wuson_Walk");
  EXPECT_EQ(character.clips[2].name, "Wuson_Bind");
  EXPECT_NEAR(character.clips[0].duration(), 4640.0f / 4800.0f, 1e-4f);
  EXPECT_NEAR(character.clips[1].duration(), 17280.0f / 4800.0f, 1e-4f);
  EXPECT_EQ(character.clips[2].duration(), 0.0f);  // a one-key bind pose
  EXPECT_EQ(character.clips[1].maxKeyCount(), 109);
  ASSERT_EQ(character.skins.size(), 1u);
  EXPECT_EQ(character.skins[0].joints.size(), 37u);
  EXPECT_EQ(character.meshes[0].vertexCount(), 11196);
  // Its joints rise along Z in the file: detected as Z-up and turned to +Y.
  EXPECT_EQ(character.source.detectedUp, "+Z");
  EXPECT_TRUE(standsAlongY(testing::extentOf(testing::allRestPositions(character))));
  expectRestSkinningReproducesMesh(character, 1e-4f);
}

TEST(AssimpImport, HumanBlendIsAStaticZUpHuman) {
  const Character character = loadModel("BLEND/HUMAN.blend");
  EXPECT_TRUE(character.skins.empty());
  EXPECT_TRUE(character.clips.empty());
  ASSERT_EQ(character.meshes.size(), 1u);
  // Two aiMeshes of 8560 vertices each in one node (the mesh and its mirrored half): one Mesh, two
  // primitives.
  EXPECT_EQ(character.meshes[0].primitives.size(), 2u);
  EXPECT_EQ(character.meshes[0].vertexCount(), 2 * 8560);
  EXPECT_EQ(character.meshes[0].triangleCount(), 2 * 4280);
  EXPECT_EQ(character.source.detectedUp, "+Z");
  const Vec3 extent = testing::extentOf(testing::allRestPositions(character));
  EXPECT_TRUE(standsAlongY(extent)) << extent.transpose();
  // A human's proportions: about 6.8 times as tall as deep. The file is 10.72 units tall, which no candidate
  // unit makes 1.4-2.1 m; the detection takes the closest by ratio (dm, 1.07 m).
  EXPECT_NEAR(extent.y() / extent.z(), 6.8f, 0.3f);
  EXPECT_EQ(character.source.detectedUnit, "dm");
  EXPECT_NEAR(extent.y(), 1.072f, 0.01f);
  ImportOptions metres;
  metres.metresPerUnit = 0.17f;
  const Character scaled = loadModel("BLEND/HUMAN.blend", metres);
  const float height = testing::extentOf(testing::allRestPositions(scaled)).y();
  EXPECT_GE(height, 1.4f);
  EXPECT_LE(height, 2.1f);
}

TEST(AssimpImport, SpiderObjHasMaterialsWithTexturesFromDisk) {
  const Character character = loadModel("OBJ/spider.obj");
  EXPECT_EQ(character.meshes.size(), 19u);
  ASSERT_EQ(character.materials.size(), 6u);
  const Material& skin = character.materials[1];
  EXPECT_EQ(skin.name, "Skin");
  EXPECT_NEAR(skin.baseColorFactor.x(), 0.83f, 0.01f);
  EXPECT_EQ(skin.metallicFactor, 0.0f);
  ASSERT_TRUE(skin.baseColorTexture.present());
  // Five distinct JPEG files, each loaded once, byte for byte.
  ASSERT_EQ(character.images.size(), 5u);
  const Image& image = character.images[character.textures[skin.baseColorTexture.texture].image];
  EXPECT_EQ(image.mimeType, "image/jpeg");
  EXPECT_EQ(image.uri, "wal67ar_small.jpg");
  std::ifstream file(testing::modelPath("OBJ/wal67ar_small.jpg"), std::ios::binary);
  const std::vector<std::uint8_t> bytes((std::istreambuf_iterator<char>(file)),
                                        std::istreambuf_iterator<char>());
  EXPECT_EQ(image.bytes, bytes);
  for (const Mesh& mesh : character.meshes) {
    for (const Primitive& primitive : mesh.primitives) {
      EXPECT_EQ(primitive.normals.size(), primitive.positions.size());
      EXPECT_EQ(primitive.texcoords0.size(), primitive.positions.size());
      EXPECT_GE(primitive.material, 0);
    }
  }
}

TEST(AssimpImport, PlyCubeKeepsItsEightVerticesAndGetsNormals) {
  const Character character = loadModel("PLY/cube.ply");
  ASSERT_EQ(character.meshes.size(), 1u);
  const Primitive& primitive = character.meshes[0].primitives[0];
  EXPECT_EQ(primitive.vertexCount(), 8);  // no vertex joining or splitting: the scan's own vertices
  EXPECT_EQ(primitive.triangleCount(), 12);
  ASSERT_EQ(primitive.normals.size(), 8u);
  for (const Vec3& normal : primitive.normals) EXPECT_NEAR(normal.norm(), 1.0f, 1e-5f);
  EXPECT_NE(character.source.conversions[0].find("smooth normals generated"), std::string::npos);
  ASSERT_EQ(character.materials.size(), 1u);
  EXPECT_EQ(primitive.material, 0);
}

TEST(AssimpImport, PlyWithVertexColoursKeepsThem) {
  const Character character = loadModel("PLY/float-color.ply");
  ASSERT_FALSE(character.meshes.empty());
  const Primitive& primitive = character.meshes[0].primitives[0];
  ASSERT_EQ(primitive.colors0.size(), primitive.positions.size());
  for (const Vec4& color : primitive.colors0) {
    EXPECT_GE(color.minCoeff(), 0.0f);
    EXPECT_LE(color.maxCoeff(), 1.0f);
  }
}

TEST(AssimpImport, FbxUsesTheFileUnitAndSkinsConsistently) {
  const Character character = loadModel("FBX/huesitos.fbx");
  EXPECT_EQ(character.source.format, "Autodesk FBX");
  EXPECT_FLOAT_EQ(character.source.metresPerUnit, 0.01f);  // UnitScaleFactor 1: centimetres
  EXPECT_EQ(character.source.detectedUnit, "cm");
  ASSERT_EQ(character.skins.size(), 1u);
  EXPECT_EQ(character.skins[0].joints.size(), 9u);
  ASSERT_EQ(character.clips.size(), 1u);
  EXPECT_EQ(character.clips[0].maxKeyCount(), 40);
  EXPECT_NEAR(character.clips[0].duration(), 39.0f / 25.0f, 1e-4f);
  ASSERT_FALSE(character.meshes[0].primitives[0].tangents.empty());
  for (const Vec4& tangent : character.meshes[0].primitives[0].tangents)
    EXPECT_EQ(std::abs(tangent.w()), 1.0f);
  expectRestSkinningReproducesMesh(character, 1e-4f);

  const Character box = loadModel("FBX/box.fbx");
  EXPECT_FLOAT_EQ(box.source.metresPerUnit, 1.0f);  // UnitScaleFactor 100: metres
}

TEST(AssimpImport, FbxWithABindPoseUnlikeItsRestPoseGetsTheBindPoseAndKeepsItsMotion) {
  ImportOptions raw;
  raw.convertToMetresYUp = false;
  const Character character = loadModel("FBX/animation_with_skeleton.fbx", raw);
  expectRestSkinningReproducesMesh(character, 1e-2f);  // centimetres
  bool moved = false;
  for (const std::string& note : character.source.conversions)
    moved |= note.find("bind pose") != std::string::npos;
  EXPECT_TRUE(moved);
  EXPECT_EQ(character.skins[0].joints.size(), 14u);
  EXPECT_EQ(character.meshes[0].primitives[0].influences.perVertex, 8);
}

TEST(AssimpImport, ColladaComesInMetresYUpWithItsTexture) {
  const Character character = loadModel("Collada/duck.dae");
  EXPECT_EQ(character.source.format, "Collada");
  EXPECT_EQ(character.source.detectedUnit, "m");
  EXPECT_EQ(character.source.detectedUp, "+Y");
  ASSERT_EQ(character.images.size(), 1u);
  EXPECT_EQ(character.images[0].uri, "duckCM.tga");
  EXPECT_EQ(character.images[0].mimeType, "image/x-tga");
  EXPECT_EQ(character.meshes[0].vertexCount(), 8500);

  const Character human = loadModel("Collada/human.zae");
  const float height = testing::extentOf(testing::allRestPositions(human)).y();
  EXPECT_GE(height, 1.4f);
  EXPECT_LE(height, 2.1f);
}

TEST(AssimpImport, Md5MeshIsSkinned) {
  const Character character = loadModel("MD5/SimpleCube.md5mesh");
  ASSERT_EQ(character.skins.size(), 1u);
  EXPECT_EQ(character.skins[0].joints.size(), 2u);
  EXPECT_EQ(character.meshes[0].vertexCount(), 36);
  expectRestSkinningReproducesMesh(character, 1e-4f);
}

TEST(AssimpImport, SmdIsSkinnedAndWarnsAboutItsMissingTexture) {
  const Character character = loadModel("SMD/WusonSMD.smd");
  ASSERT_EQ(character.skins.size(), 1u);
  EXPECT_EQ(character.meshes[0].vertexCount(), 11196);
  EXPECT_EQ(character.clips.size(), 1u);
  EXPECT_TRUE(testing::hasWarning(character, "default.bmp"));
  EXPECT_FALSE(character.materials[0].baseColorTexture.present());
  expectRestSkinningReproducesMesh(character, 1e-4f);
}

TEST(AssimpImport, IqmHasTwoTexturedPrimitives) {
  const Character character = loadModel("IQM/mrfixit.iqm");
  ASSERT_EQ(character.meshes.size(), 1u);
  ASSERT_EQ(character.meshes[0].primitives.size(), 2u);
  EXPECT_EQ(character.meshes[0].primitives[0].vertexCount(), 1476);
  ASSERT_EQ(character.images.size(), 2u);
  EXPECT_EQ(character.images[0].mimeType, "image/jpeg");
}

TEST(AssimpImport, XWithUnweightedVerticesAndMissingBonesIsRepairedWithWarnings) {
  const Character character = loadModel("X/anim_test.x");
  EXPECT_TRUE(testing::hasWarning(character, "no bone weighs"));
  EXPECT_TRUE(testing::hasWarning(character, "name no node"));
  expectRestSkinningReproducesMesh(character, 1e-4f);
}

TEST(AssimpImport, PointCloudsAreDroppedWithAClearError) {
  Result<Character> points = loadWithAssimp(testing::modelPath("OBJ/testpoints.obj"));
  ASSERT_FALSE(points.ok());
  EXPECT_EQ(points.error().code, ErrorCode::kUnsupported);
  EXPECT_NE(points.error().message.find("points and lines"), std::string::npos);
}

TEST(AssimpImport, MixedObjDropsLinesWithAWarning) {
  const Character character = loadModel("OBJ/testmixed.obj");
  EXPECT_TRUE(testing::hasWarning(character, "point or line"));
  EXPECT_FALSE(character.meshes.empty());
}

}  // namespace
}  // namespace rigforge
