#include "rigforge/rig/character_rigging.hpp"

#include <gtest/gtest.h>

#include "rigforge/io/gltf.hpp"
#include "rigforge/kinematics/character_transform.hpp"
#include "rigforge/rig/native_rigger.hpp"
#include "rigforge/rig/synthetic_humanoid.hpp"
#include "support/gltf_validator.hpp"
#include "support/test_paths.hpp"

namespace rigforge {
namespace {

TEST(CharacterRigging, AZUpCentimetreScanComesBackUprightInMetresAndSkinned) {
  SyntheticHumanoidParams params = aPose();
  params.voxelSize = 0.015f;
  Result<SyntheticHumanoid> humanoid = generateHumanoid(params);
  ASSERT_TRUE(humanoid);
  Character scan;
  Mesh mesh;
  Primitive body = humanoid->mesh;
  for (Vec3& p : body.positions) p = Vec3(p.x(), -p.z(), p.y()) * 100.0f;  // Z-up, centimetres
  for (Vec3& n : body.normals) n = Vec3(n.x(), -n.z(), n.y());
  mesh.primitives.push_back(body);
  scan.meshes.push_back(mesh);
  scan.source.file = "scan.obj";

  NativeHumanoidRigger rigger;
  CharacterRigOptions options;
  options.rig.weights.method = WeightsMethod::kNearest;
  options.jointNames = {{"LeftForeArm", "leftLowerArm"}, {"Spine", "Hips"}};
  Result<CharacterRig> rig = rigCharacter(scan, rigger, options);
  ASSERT_TRUE(rig) << rig.error().toString();
  const Character& out = rig->character;
  EXPECT_TRUE(out.validate());
  ASSERT_EQ(out.skeletons.size(), 1u);
  EXPECT_EQ(out.skeletons[0].jointCount(), kHumanoidJointCount);
  EXPECT_GE(out.skeletons[0].findJoint("leftLowerArm"), 0) << "renamed";
  EXPECT_LT(out.skeletons[0].findJoint("LeftForeArm"), 0);
  EXPECT_GE(out.skeletons[0].findJoint("Spine"), 0) << "kept: Hips is taken";
  ASSERT_EQ(out.instances.size(), 1u);
  EXPECT_EQ(out.instances[0].skin, 0);
  float top = -1e9f, bottom = 1e9f;
  for (const Vec3& p : out.meshes[0].primitives[0].positions) {
    top = std::max(top, p.y());
    bottom = std::min(bottom, p.y());
  }
  EXPECT_NEAR(top - bottom, humanoid->height, 0.02f * humanoid->height) << "metres, +Y up";
  EXPECT_NEAR(bottom, 0.0f, 0.01f) << "feet on the floor";
  EXPECT_EQ(out.meshes[0].primitives[0].influences.vertexCount(), body.vertexCount());
  EXPECT_FALSE(rig->preparation.empty());
  const std::string path = testing::outputDir("character_rigging") + "/scan.glb";
  ASSERT_TRUE(saveGltf(out, path));
  EXPECT_TRUE(testing::passesGltfValidator(path));
}

TEST(CharacterRigging, ACharacterWithoutMeshesIsAnError) {
  Character empty;
  empty.source.file = "walk.bvh";
  NativeHumanoidRigger rigger;
  Result<CharacterRig> rig = rigCharacter(empty, rigger);
  ASSERT_FALSE(rig);
  EXPECT_EQ(rig.error().file, "walk.bvh");
}

}  // namespace
}  // namespace rigforge
