#include "rigforge/rig/weights_character.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <set>

#include "rig/weights_checks.hpp"
#include "rigforge/io/character_file.hpp"
#include "rigforge/kinematics/forward_kinematics.hpp"
#include "rigforge/kinematics/skinning.hpp"
#include "support/gltf_validator.hpp"
#include "support/test_paths.hpp"

namespace rigforge {
namespace {

// Largest distance between each skinned vertex at the rest pose and its bind-space position (metres).
float restPoseError(const Character& character) {
  float worst = 0.0f;
  for (const MeshInstance& instance : character.instances) {
    if (instance.skin < 0) continue;
    const Skin& skin = character.skins[instance.skin];
    const Skeleton& skeleton = character.skeletons[skin.skeleton];
    const std::vector<Mat4> model = computeModelMatrices(skeleton, Pose::rest(skeleton));
    std::vector<Mat4> skinMatrices(skin.joints.size());
    computeSkinMatrices(skin, model, skinMatrices);
    for (const Primitive& primitive : character.meshes[instance.mesh].primitives) {
      Primitive posed;
      EXPECT_TRUE(skinPrimitive(primitive, skinMatrices, posed).ok());
      for (std::size_t v = 0; v < primitive.positions.size(); ++v) {
        worst = std::max(worst, (posed.positions[v] - primitive.positions[v]).norm());
      }
    }
  }
  return worst;
}

class RealCharacters : public ::testing::TestWithParam<const char*> {};

TEST_P(RealCharacters, HeatWeightsRecomputeAndExportValidates) {
  Result<Character> loaded = loadCharacter(testing::modelPath(GetParam()));
  ASSERT_TRUE(loaded.ok()) << loaded.error().toString();
  Character character = std::move(*loaded);
  std::set<int> oldJoints;
  for (const Skin& skin : character.skins) oldJoints.insert(skin.joints.begin(), skin.joints.end());
  Result<CharacterWeightsReport> report = recomputeCharacterWeights(character);
  ASSERT_TRUE(report.ok()) << report.error().toString();
  ASSERT_FALSE(report->skeletons.empty());
  for (const std::string& warning : report->warnings) std::cout << "warning: " << warning << "\n";
  for (const std::string& sentence : report->skeletons[0].weights.sentences()) std::cout << sentence << "\n";
  ASSERT_TRUE(character.validate().ok()) << character.validate().error().toString();
  ASSERT_EQ(character.skins.size(), 1u);
  EXPECT_EQ(std::set<int>(character.skins[0].joints.begin(), character.skins[0].joints.end()), oldJoints);
  for (const MeshInstance& instance : character.instances) {
    ASSERT_GE(instance.skin, 0);
    for (const Primitive& primitive : character.meshes[instance.mesh].primitives) {
      testing::expectValidInfluences(primitive.influences, primitive.vertexCount());
    }
  }
  EXPECT_LT(restPoseError(character), 1e-4f);
  const std::string out =
      testing::outputDir("weights_" +
                         std::string(::testing::UnitTest::GetInstance()->current_test_info()->name())
                             .substr(std::string("HeatWeightsRecomputeAndExportValidates/").size())) +
      "/reweighted.glb";
  ASSERT_TRUE(saveCharacter(character, out).ok());
  EXPECT_TRUE(testing::passesGltfValidator(out));
  Result<Character> reread = loadCharacter(out);
  ASSERT_TRUE(reread.ok()) << reread.error().toString();
  EXPECT_EQ(reread->skins.size(), character.skins.size());
}

TEST(CharacterWeights, BindPoseJointSourceUsesTheOldSkinsJoints) {
  // simple_skin's rest pose puts both joints at (0, 1, 0); its inverse bind matrices put them at (0.5, 1, 0).
  Result<Character> loaded = loadCharacter(testing::modelPath("glTF2/simple_skin/simple_skin.gltf"));
  ASSERT_TRUE(loaded.ok()) << loaded.error().toString();
  Character rest = *loaded;
  Character bind = *loaded;
  CharacterWeightsOptions options;
  Result<CharacterWeightsReport> restReport = recomputeCharacterWeights(rest, options);
  ASSERT_TRUE(restReport.ok()) << restReport.error().toString();
  EXPECT_FALSE(restReport->warnings.empty());
  options.jointSource = WeightsJointSource::kBind;
  Result<CharacterWeightsReport> bindReport = recomputeCharacterWeights(bind, options);
  ASSERT_TRUE(bindReport.ok()) << bindReport.error().toString();
  EXPECT_TRUE(bindReport->warnings.empty());
  const Mat4 bindMatrix = bind.skins[0].inverseBindMatrices[0].inverse();
  EXPECT_NEAR(bindMatrix(0, 3), 0.5f, 1e-5f);
  EXPECT_LT(restPoseError(bind), 1e-4f);
}

INSTANTIATE_TEST_SUITE_P(Files, RealCharacters,
                         ::testing::Values("X/BCN_Epileptic.X", "glTF2/simple_skin/simple_skin.gltf"));

TEST(CharacterWeights, MotionWithoutMeshIsAUsageError) {
  Result<Character> loaded = loadCharacter(testing::modelPath("BVH/01_01.bvh"));
  ASSERT_TRUE(loaded.ok());
  Character character = std::move(*loaded);
  Result<CharacterWeightsReport> report = recomputeCharacterWeights(character);
  ASSERT_FALSE(report.ok());
  EXPECT_EQ(report.error().code, ErrorCode::kUsage);
}

}  // namespace
}  // namespace rigforge
