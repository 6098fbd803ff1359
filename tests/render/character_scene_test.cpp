#include "rigforge/render/character_scene.hpp"

#include <gtest/gtest.h>

#include "heat_map.hpp"
#include "rigforge/io/character_file.hpp"
#include "support/test_paths.hpp"
#include "synthetic_figure.hpp"

namespace rigforge {
namespace {

TEST(HeatMap, RampRunsFromBlueToRed) {
  EXPECT_GT(heatColor(0.0f).z(), 0.9f);
  EXPECT_LT(heatColor(0.0f).x(), 0.1f);
  EXPECT_GT(heatColor(1.0f).x(), 0.9f);
  EXPECT_LT(heatColor(1.0f).z(), 0.1f);
  EXPECT_GT(heatColor(0.5f).y(), 0.8f);
  EXPECT_EQ(heatColor(2.0f), heatColor(1.0f));
  EXPECT_EQ(heatColor(std::nanf("")), heatColor(0.0f));
}

TEST(CharacterPoser, BvhGivesABareSkeletonThatMoves) {
  Result<Character> character = loadCharacter(testing::modelPath("BVH/01_01.bvh"));
  ASSERT_TRUE(character.ok()) << character.error().toString();
  CharacterSceneOptions options;
  options.clip = 0;
  Result<std::unique_ptr<CharacterPoser>> poser = CharacterPoser::create(*character, options);
  ASSERT_TRUE(poser.ok()) << poser.error().toString();
  const Scene first = (*poser)->pose(character->clips[0].startTime());
  const Scene later = (*poser)->pose(character->clips[0].startTime() + 10.0f);
  EXPECT_TRUE(first.meshes.empty());
  ASSERT_EQ(first.skeletons.size(), 1u);
  EXPECT_EQ(first.skeletons[0].jointPositions.size(), character->skeletons[0].parents.size());
  float moved = 0.0f;
  for (size_t j = 0; j < first.skeletons[0].jointPositions.size(); ++j) {
    moved =
        std::max(moved, (first.skeletons[0].jointPositions[j] - later.skeletons[0].jointPositions[j]).norm());
  }
  EXPECT_GT(moved, 0.1f);
}

// BCN_Epileptic's skins hang below Assimp's "$dummy_root": that helper gets no ball and no bone to the
// pelvis, every joint a skin uses stays visible; a bare BVH skeleton hides nothing.
TEST(CharacterPoser, JointsAboveTheSkinAreHidden) {
  Result<Character> bcn = loadCharacter(testing::modelPath("X/BCN_Epileptic.X"));
  ASSERT_TRUE(bcn.ok()) << bcn.error().toString();
  Result<std::unique_ptr<CharacterPoser>> poser = CharacterPoser::create(*bcn, {});
  ASSERT_TRUE(poser.ok()) << poser.error().toString();
  const Scene scene = (*poser)->pose(0.0f);
  ASSERT_FALSE(scene.skeletons.empty());
  const SceneSkeleton& drawn = scene.skeletons[0];
  const Skeleton& skeleton = bcn->skeletons[0];
  ASSERT_EQ(drawn.hidden.size(), static_cast<size_t>(skeleton.jointCount()));
  const int dummy = skeleton.findJoint("$dummy_root");
  ASSERT_GE(dummy, 0);
  EXPECT_EQ(drawn.hidden[dummy], 1);
  for (const Skin& skin : bcn->skins) {
    if (skin.skeleton != 0) continue;
    for (int joint : skin.joints) EXPECT_EQ(drawn.hidden[joint], 0) << skeleton.jointNames[joint];
  }

  Result<Character> bvh = loadCharacter(testing::modelPath("BVH/01_01.bvh"));
  ASSERT_TRUE(bvh.ok());
  Result<std::unique_ptr<CharacterPoser>> bare = CharacterPoser::create(*bvh, {});
  ASSERT_TRUE(bare.ok());
  const Scene bareScene = (*bare)->pose(0.0f);
  for (std::uint8_t hidden : bareScene.skeletons.at(0).hidden) EXPECT_EQ(hidden, 0);
}

TEST(CharacterPoser, SkinsTheMeshWithTheClip) {
  const Character figure = testing::syntheticFigure();
  CharacterSceneOptions options;
  options.clip = 0;
  Result<std::unique_ptr<CharacterPoser>> poser = CharacterPoser::create(figure, options);
  ASSERT_TRUE(poser.ok()) << poser.error().toString();
  const Scene rest = (*poser)->pose(0.0f);
  const Scene raised = (*poser)->pose(1.0f);
  ASSERT_EQ(rest.meshes.size(), 1u);
  // At rest the highest vertex is the head's box; with the left arm raised by 80° the hand box goes higher.
  const auto highest = [](const SceneMesh& mesh) {
    float top = -1e9f;
    for (const Vec3& p : mesh.positions) top = std::max(top, p.y());
    return top;
  };
  EXPECT_NEAR(highest(rest.meshes[0]), 1.75f + 0.05f, 1e-4f);
  EXPECT_GT(highest(raised.meshes[0]), 1.45f + 0.5f);
  EXPECT_EQ(rest.meshes[0].indices, figure.meshes[0].primitives[0].indices);
  for (const Vec4& color : rest.meshes[0].colors) EXPECT_NEAR(color.x(), std::pow(0.5f, 1.0f / 2.2f), 1e-5f);
}

TEST(CharacterPoser, WeightsOfAJointColourItsBoxRedAndTheRestBlue) {
  const Character figure = testing::syntheticFigure();
  CharacterSceneOptions options;
  options.weightsJoint = "neck";  // the box from neck to head is skinned to the neck
  Result<std::unique_ptr<CharacterPoser>> poser = CharacterPoser::create(figure, options);
  ASSERT_TRUE(poser.ok()) << poser.error().toString();
  const Scene scene = (*poser)->pose(0.0f);
  ASSERT_EQ(scene.meshes.size(), 1u);
  int red = 0;
  int blue = 0;
  for (size_t v = 0; v < scene.meshes[0].positions.size(); ++v) {
    const Vec4& color = scene.meshes[0].colors[v];
    if (scene.meshes[0].positions[v].y() > 1.6f) {
      EXPECT_EQ(color, heatColor(1.0f));
      ++red;
    } else if (scene.meshes[0].positions[v].y() < 1.3f) {
      EXPECT_EQ(color, heatColor(0.0f));
      ++blue;
    }
  }
  EXPECT_EQ(red, 12);  // the top face and the upper corners of the four side faces
  EXPECT_GT(blue, 50);
}

TEST(CharacterPoser, UnknownJointOrBareSkeletonIsAUsageErrorNamingTheFile) {
  const Character figure = testing::syntheticFigure();
  CharacterSceneOptions options;
  options.weightsJoint = "tail";
  Result<std::unique_ptr<CharacterPoser>> poser = CharacterPoser::create(figure, options);
  ASSERT_FALSE(poser.ok());
  EXPECT_EQ(poser.error().code, ErrorCode::kUsage);
  EXPECT_EQ(poser.error().file, "synthetic-figure");
  EXPECT_NE(poser.error().message.find("\"tail\""), std::string::npos);
  EXPECT_NE(poser.error().message.find("hips"), std::string::npos);

  Result<Character> bvh = loadCharacter(testing::modelPath("BVH/01_01.bvh"));
  ASSERT_TRUE(bvh.ok());
  options.weightsJoint = bvh->skeletons[0].jointNames[1];
  Result<std::unique_ptr<CharacterPoser>> bare = CharacterPoser::create(*bvh, options);
  ASSERT_FALSE(bare.ok());
  EXPECT_NE(bare.error().toString().find("01_01.bvh"), std::string::npos);
  EXPECT_NE(bare.error().message.find("bare skeleton"), std::string::npos);
}

TEST(CharacterPoser, ClipOutOfRangeIsAnError) {
  const Character figure = testing::syntheticFigure();
  CharacterSceneOptions options;
  options.clip = 3;
  EXPECT_FALSE(CharacterPoser::create(figure, options).ok());
}

}  // namespace
}  // namespace rigforge
