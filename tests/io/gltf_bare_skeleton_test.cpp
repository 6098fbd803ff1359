// A skeleton without a mesh (a BVH motion, a synthetic two-root rig) is written with a skin of its own per
// root, bound at the rest pose, so that viewers import it as an armature; the file stays validator-clean,
// its clip stays one animation, and it reads back as the bare skeleton it came from, which writes the same
// skin again. Skeletons that already have a skin or a mesh get nothing added.
#include <gtest/gtest.h>
#include <tiny_gltf.h>

#include <cstring>
#include <numeric>

#include "io/gltf_compare.hpp"
#include "io/gltf_synthetic.hpp"
#include "rigforge/document/atomic_file.hpp"
#include "rigforge/io/character_file.hpp"
#include "rigforge/io/gltf.hpp"
#include "rigforge/kinematics/forward_kinematics.hpp"
#include "support/gltf_validator.hpp"
#include "support/test_paths.hpp"

namespace rigforge {
namespace {

tinygltf::Model parsedGlb(const std::string& bytes) {
  tinygltf::TinyGLTF loader;
  tinygltf::Model model;
  std::string error;
  std::string warning;
  const bool parsed = loader.LoadBinaryFromMemory(&model, &error, &warning,
                                                  reinterpret_cast<const unsigned char*>(bytes.data()),
                                                  static_cast<unsigned int>(bytes.size()));
  EXPECT_TRUE(parsed) << error;
  return model;
}

// The inverse bind matrices of `skin`, read from its accessor (tightly packed float MAT4, as written).
std::vector<Mat4> writtenBindMatrices(const tinygltf::Model& model, const tinygltf::Skin& skin) {
  const tinygltf::Accessor& accessor = model.accessors.at(static_cast<size_t>(skin.inverseBindMatrices));
  const tinygltf::BufferView& view = model.bufferViews.at(static_cast<size_t>(accessor.bufferView));
  const unsigned char* data =
      model.buffers.at(static_cast<size_t>(view.buffer)).data.data() + view.byteOffset + accessor.byteOffset;
  std::vector<Mat4> matrices(accessor.count);
  for (size_t k = 0; k < accessor.count; ++k) std::memcpy(matrices[k].data(), data + 64 * k, 64);
  return matrices;
}

// Every written inverse bind matrix undoes its joint's rest model matrix.
float maxBindError(const Skeleton& skeleton, const std::vector<int>& nodeJoints,
                   const std::vector<Mat4>& ibms) {
  const std::vector<Mat4> model = computeModelMatrices(skeleton, Pose::rest(skeleton));
  float worst = 0.0f;
  for (size_t k = 0; k < ibms.size(); ++k) {
    const Mat4 product = ibms[k] * model[static_cast<size_t>(nodeJoints[k])];
    worst = std::max(worst, (product - Mat4::Identity()).cwiseAbs().maxCoeff());
  }
  return worst;
}

TEST(GltfBareSkeleton, ABvhSkeletonGetsOneSkinOverEveryJointAndReadsBackBare) {
  Result<Character> walk = loadCharacter(testing::modelPath("BVH/01_01.bvh"));
  ASSERT_TRUE(walk.ok()) << walk.error().toString();
  const Skeleton& skeleton = walk->skeletons[0];
  ASSERT_EQ(skeleton.jointCount(), 38) << "31 joints and 7 end sites";
  const std::string path = testing::outputDir("gltf_bare_skeleton_bvh") + "/walk.glb";
  ASSERT_TRUE(saveCharacter(*walk, path).ok());
  EXPECT_TRUE(testing::passesGltfValidator(path));

  Result<std::string> bytes = readFileText(path);
  ASSERT_TRUE(bytes.ok());
  const tinygltf::Model model = parsedGlb(*bytes);
  EXPECT_TRUE(model.meshes.empty());
  ASSERT_EQ(model.nodes.size(), 38u);
  ASSERT_EQ(model.skins.size(), 1u);
  std::vector<int> everyNode(38);
  std::iota(everyNode.begin(), everyNode.end(), 0);
  EXPECT_EQ(model.skins[0].joints, everyNode);
  const std::vector<Mat4> ibms = writtenBindMatrices(model, model.skins[0]);
  ASSERT_EQ(ibms.size(), 38u);
  EXPECT_LT(maxBindError(skeleton, everyNode, ibms), 1e-5f);
  // The whole clip is one animation: one channel per written track.
  ASSERT_EQ(model.animations.size(), 1u);
  size_t tracks = 0;
  for (const JointTracks& joint : walk->clips[0].tracks) {
    tracks += (joint.translation.empty() ? 0 : 1) + (joint.rotation.empty() ? 0 : 1) +
              (joint.scale.empty() ? 0 : 1);
  }
  EXPECT_EQ(model.animations[0].channels.size(), tracks);

  Result<Character> back = loadCharacter(path);
  ASSERT_TRUE(back.ok()) << back.error().toString();
  ASSERT_EQ(back->skeletons.size(), 1u);
  EXPECT_EQ(back->skeletons[0].jointNames, skeleton.jointNames);
  EXPECT_TRUE(back->skins.empty());
  EXPECT_TRUE(testing::sameCharacter(*walk, *back, 1e-5f));
  // Written again, the skeleton gets the same skin, not a second one.
  Result<std::string> again = gltfToText(*back);
  ASSERT_TRUE(again.ok());
  const tinygltf::Model rewritten = parsedGlb(*again);
  ASSERT_EQ(rewritten.skins.size(), 1u);
  EXPECT_EQ(rewritten.skins[0].joints, everyNode);
  EXPECT_EQ(rewritten.nodes.size(), 38u);
  EXPECT_TRUE(writtenBindMatrices(rewritten, rewritten.skins[0]) == ibms);
}

// Two chains side by side, the second animated: glTF requires a skin's joints to share a root.
Character twoRootRig() {
  Character character;
  character.name = "pair";
  Skeleton skeleton;
  skeleton.name = "pair";
  for (const float x : {-0.5f, 0.5f}) {
    Transform base;
    base.translation = Vec3(x, 0.0f, 0.0f);
    base.rotation = Quat(Eigen::AngleAxisf(0.3f * x, Vec3::UnitZ()));
    int parent = skeleton.addJoint(x < 0.0f ? "left_root" : "right_root", kNoParent, base);
    for (int k = 1; k < 3; ++k) {
      Transform link;
      link.translation = Vec3(0.0f, 0.4f, 0.0f);
      link.scale = Vec3::Constant(1.0f + 0.1f * static_cast<float>(k));
      parent = skeleton.addJoint((x < 0.0f ? "left_" : "right_") + std::to_string(k), parent, link);
    }
  }
  character.skeletons.push_back(std::move(skeleton));
  AnimationClip clip;
  clip.name = "sway";
  JointTracks& tracks = clip.tracksFor(4);
  tracks.rotation.times = {0.0f, 1.0f};
  tracks.rotation.values = {Quat::Identity(), Quat(Eigen::AngleAxisf(0.5f, Vec3::UnitX()))};
  character.clips.push_back(std::move(clip));
  return character;
}

TEST(GltfBareSkeleton, EveryRootGetsASkinOfItsOwnSubtree) {
  const Character pair = twoRootRig();
  ASSERT_TRUE(pair.validate().ok());
  const std::string path = testing::outputDir("gltf_bare_skeleton_roots") + "/pair.gltf";
  ASSERT_TRUE(saveCharacter(pair, path).ok());
  EXPECT_TRUE(testing::passesGltfValidator(path));
  Result<std::string> bytes = gltfToText(pair);
  ASSERT_TRUE(bytes.ok());
  const tinygltf::Model model = parsedGlb(*bytes);
  ASSERT_EQ(model.skins.size(), 2u);
  EXPECT_EQ(model.skins[0].joints, (std::vector<int>{0, 1, 2}));
  EXPECT_EQ(model.skins[1].joints, (std::vector<int>{3, 4, 5}));
  EXPECT_EQ(model.skins[0].name, "left_root");
  for (const tinygltf::Skin& skin : model.skins) {
    EXPECT_LT(maxBindError(pair.skeletons[0], skin.joints, writtenBindMatrices(model, skin)), 1e-5f);
  }
  Result<Character> back = loadGltf(path);
  ASSERT_TRUE(back.ok()) << back.error().toString();
  EXPECT_TRUE(back->skins.empty());
  EXPECT_TRUE(testing::sameCharacter(pair, *back));
}

TEST(GltfBareSkeleton, SkinnedAndStaticMeshesGetNoSkinAdded) {
  const Character skinned = testing::syntheticSkinnedCylinder(4, 6, 3, 4, 3);
  Result<std::string> written = gltfToText(skinned);
  ASSERT_TRUE(written.ok());
  EXPECT_EQ(parsedGlb(*written).skins.size(), 1u);

  Character rigid = skinned;
  rigid.skins.clear();
  rigid.instances[0].skin = -1;
  for (Primitive& primitive : rigid.meshes[0].primitives) primitive.influences = {};
  ASSERT_TRUE(rigid.validate().ok()) << rigid.validate().error().toString();
  written = gltfToText(rigid);
  ASSERT_TRUE(written.ok());
  EXPECT_TRUE(parsedGlb(*written).skins.empty());
}

// Skins no mesh uses but bound away from the rest pose carry information: they are kept as read.
TEST(GltfBareSkeleton, UnusedSkinsBoundAwayFromTheRestPoseAreKept) {
  Character pair = twoRootRig();
  const std::vector<Mat4> model = computeModelMatrices(pair.skeletons[0], Pose::rest(pair.skeletons[0]));
  for (const int root : {0, 3}) {
    Skin skin;
    skin.name = pair.skeletons[0].jointNames[static_cast<size_t>(root)];
    for (int joint = root; joint < root + 3; ++joint) {
      skin.joints.push_back(joint);
      skin.inverseBindMatrices.push_back(model[static_cast<size_t>(joint)].inverse());
    }
    pair.skins.push_back(std::move(skin));
  }
  pair.skins[1].inverseBindMatrices[2](1, 3) += 0.05f;
  Result<std::string> written = gltfToText(pair);
  ASSERT_TRUE(written.ok());
  EXPECT_EQ(parsedGlb(*written).skins.size(), 2u) << "the skeleton has skins: nothing is added";
  Result<Character> back = parseGltf(*written, "bind.glb", "");
  ASSERT_TRUE(back.ok()) << back.error().toString();
  EXPECT_EQ(back->skins.size(), 2u);
  EXPECT_TRUE(testing::sameCharacter(pair, *back));
}

}  // namespace
}  // namespace rigforge
