#include "rigforge/core/character.hpp"

#include <gtest/gtest.h>

namespace rigforge {
namespace {

// A small valid character: a two-joint skeleton, a skinned triangle, a clip, a material with a texture.
Character makeCharacter() {
  Character character;
  Skeleton& skeleton = character.skeletons.emplace_back();
  skeleton.name = "rig";
  skeleton.addJoint("hips", kNoParent, Transform{Vec3(0, 1, 0)});
  skeleton.addJoint("spine", 0, Transform{Vec3(0, 0.2f, 0)});
  Skin& skin = character.skins.emplace_back();
  skin.joints = {0, 1};
  skin.inverseBindMatrices = {Mat4::Identity(), Mat4::Identity()};
  Mesh& mesh = character.meshes.emplace_back();
  Primitive& primitive = mesh.primitives.emplace_back();
  primitive.positions = {Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(0, 1, 0)};
  primitive.normals = {Vec3::UnitZ(), Vec3::UnitZ(), Vec3::UnitZ()};
  primitive.indices = {0, 1, 2};
  primitive.influences.perVertex = 4;
  primitive.influences.joints = {0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0};
  primitive.influences.weights = {1, 0, 0, 0, 1, 0, 0, 0, 0.5f, 0.5f, 0, 0};
  primitive.material = 0;
  character.instances.push_back(MeshInstance{0, 0, -1, 0});
  character.materials.emplace_back().baseColorTexture.texture = 0;
  character.textures.push_back(Texture{"albedo", 0, -1});
  character.images.push_back(Image{"albedo", "image/png", "albedo.png", {}});
  AnimationClip& clip = character.clips.emplace_back();
  clip.name = "idle";
  clip.tracksFor(1).rotation.times = {0.0f};
  clip.tracksFor(1).rotation.values = {Quat::Identity()};
  return character;
}

void expectInvalid(const Character& character, const std::string& where) {
  const Status status = character.validate();
  ASSERT_FALSE(status.ok()) << "expected a failure at " << where;
  EXPECT_NE(status.error().toString().find(where), std::string::npos) << status.error().toString();
}

TEST(Character, ValidCharacterPasses) {
  const Character character = makeCharacter();
  EXPECT_TRUE(character.validate().ok()) << character.validate().error().toString();
  EXPECT_EQ(character.findClip("idle"), 0);
  EXPECT_EQ(character.findClip("run"), -1);
}

TEST(Character, CatchesBadInstanceReferences) {
  Character character = makeCharacter();
  character.instances[0].mesh = 3;
  expectInvalid(character, "instances[0]");
  character = makeCharacter();
  character.instances[0].skin = 2;
  expectInvalid(character, "instances[0]");
  character = makeCharacter();
  character.instances[0].node = 9;
  expectInvalid(character, "instances[0]");
  character = makeCharacter();
  character.instances[0].skeleton = 1;
  expectInvalid(character, "instances[0]");
}

TEST(Character, CatchesBadSkins) {
  Character character = makeCharacter();
  character.skins[0].joints[1] = 5;
  expectInvalid(character, "skins[0]");
  character = makeCharacter();
  character.skins[0].inverseBindMatrices.pop_back();
  expectInvalid(character, "skins[0]");
  character = makeCharacter();
  character.skins[0].skeleton = 4;
  expectInvalid(character, "skins[0]");
  character = makeCharacter();
  character.skins[0].inverseBindMatrices[0](0, 0) = std::numeric_limits<float>::quiet_NaN();
  expectInvalid(character, "skins[0]");
}

TEST(Character, CatchesBadInfluencesAndPrimitives) {
  Character character = makeCharacter();
  character.meshes[0].primitives[0].influences.joints[4] = 2;  // the skin has two joints
  expectInvalid(character, "meshes[0].primitives[0]");
  character = makeCharacter();
  character.meshes[0].primitives[0].indices[2] = 3;
  expectInvalid(character, "meshes[0].primitives[0]");
  character = makeCharacter();
  character.meshes[0].primitives[0].normals.pop_back();
  expectInvalid(character, "meshes[0].primitives[0]");
  character = makeCharacter();
  character.meshes[0].primitives[0].influences.perVertex = 3;
  expectInvalid(character, "meshes[0].primitives[0]");
  character = makeCharacter();
  character.meshes[0].primitives[0].material = 1;
  expectInvalid(character, "meshes[0].primitives[0]");
  character = makeCharacter();
  character.meshes[0].primitives[0].positions[1].y() = std::numeric_limits<float>::infinity();
  expectInvalid(character, "meshes[0].primitives[0]");
}

TEST(Character, CatchesBadClipsTexturesAndMaterials) {
  Character character = makeCharacter();
  character.clips[0].skeleton = 2;
  expectInvalid(character, "clips[0]");
  character = makeCharacter();
  character.clips[0].tracks[0].joint = 7;
  expectInvalid(character, "clip 'idle'");
  character = makeCharacter();
  character.textures[0].image = 3;
  expectInvalid(character, "textures[0]");
  character = makeCharacter();
  character.textures[0].sampler = 0;
  expectInvalid(character, "textures[0]");
  character = makeCharacter();
  character.materials[0].normalTexture.texture = 4;
  expectInvalid(character, "materials[0]");
}

TEST(Character, CatchesBrokenSkeletons) {
  Character character = makeCharacter();
  character.skeletons[0].parents[0] = 1;
  expectInvalid(character, "skeleton 'rig'");
}

TEST(Character, MeshOnlyCharacterNeedsNoSkeleton) {
  Character character;
  character.meshes.emplace_back().primitives.emplace_back().positions = {Vec3::Zero()};
  character.instances.push_back(MeshInstance{0, 0, -1, -1});
  EXPECT_TRUE(character.validate().ok()) << character.validate().error().toString();
}

}  // namespace
}  // namespace rigforge
