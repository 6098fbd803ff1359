// BVH → glTF → BVH keeps the motion: every joint's world position in every frame within 1e-4 m of the
// original, for the three real BVH files.
#include <gtest/gtest.h>

#include "bvh_test_util.hpp"
#include "rigforge/io/character_file.hpp"
#include "support/gltf_validator.hpp"
#include "support/test_paths.hpp"

namespace rigforge {
namespace {

class BvhThroughGltf : public ::testing::TestWithParam<const char*> {};

TEST_P(BvhThroughGltf, KeepsJointWorldPositions) {
  Result<Character> original = loadCharacter(testing::modelPath(std::string("BVH/") + GetParam() + ".bvh"));
  ASSERT_TRUE(original.ok()) << original.error().toString();
  const std::string dir = testing::outputDir(std::string("bvh_gltf_bvh_") + GetParam());

  const std::string glb = dir + "/motion.glb";
  ASSERT_TRUE(saveCharacter(*original, glb).ok());
  EXPECT_TRUE(testing::passesGltfValidator(glb));
  Result<Character> viaGltf = loadCharacter(glb);
  ASSERT_TRUE(viaGltf.ok()) << viaGltf.error().toString();

  const std::string bvh = dir + "/motion.bvh";
  ASSERT_TRUE(saveCharacter(*viaGltf, bvh).ok());
  Result<Character> back = loadCharacter(bvh);
  ASSERT_TRUE(back.ok()) << back.error().toString();

  const AnimationClip& clip = original->clips.at(0);
  const int frames = clip.maxKeyCount();
  const float frameTime = clip.duration() / static_cast<float>(frames - 1);
  ASSERT_EQ(back->clips.at(0).maxKeyCount(), frames);
  EXPECT_LT(testing::maxPositionError(*original, *viaGltf, frames, frameTime), 1e-4f);
  EXPECT_LT(testing::maxPositionError(*original, *back, frames, frameTime), 1e-4f);
}

INSTANTIATE_TEST_SUITE_P(RealData, BvhThroughGltf, ::testing::Values("01_01", "01_03", "Boxing_Toes"));

}  // namespace
}  // namespace rigforge
