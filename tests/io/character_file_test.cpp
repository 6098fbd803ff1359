#include "rigforge/io/character_file.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "rigforge/document/atomic_file.hpp"
#include "support/test_paths.hpp"

namespace rigforge {
namespace {

std::string copyAs(const std::string& source, const std::string& dir, const std::string& name) {
  const std::string target = dir + "/" + name;
  std::filesystem::copy_file(source, target, std::filesystem::copy_options::overwrite_existing);
  return target;
}

TEST(DetectFormat, RecognisesRealFiles) {
  EXPECT_EQ(*detectFormat(testing::modelPath("BVH/01_01.bvh")), FileFormat::kBvh);
  EXPECT_EQ(*detectFormat(testing::modelPath("glTF2/simple_skin/simple_skin.gltf")), FileFormat::kGltf);
  EXPECT_EQ(*detectFormat(testing::modelPath("glTF2/BoxTextured-glTF-Binary/BoxTextured.glb")),
            FileFormat::kGlb);
  EXPECT_EQ(*detectFormat(testing::modelPath("X/BCN_Epileptic.X")), FileFormat::kAssimp);
}

TEST(DetectFormat, RejectsContentThatContradictsTheExtension) {
  const std::string dir = testing::outputDir("detect_mismatch");
  const std::string glbAsBvh =
      copyAs(testing::modelPath("glTF2/BoxTextured-glTF-Binary/BoxTextured.glb"), dir, "walk.bvh");
  Result<FileFormat> format = detectFormat(glbAsBvh);
  ASSERT_FALSE(format.ok());
  EXPECT_EQ(format.error().file, glbAsBvh);
  EXPECT_NE(format.error().message.find("expected BVH"), std::string::npos) << format.error().toString();

  const std::string bvhAsGlb = copyAs(testing::modelPath("BVH/01_01.bvh"), dir, "walk.glb");
  ASSERT_FALSE(detectFormat(bvhAsGlb).ok());
  const std::string bvhAsObj = copyAs(testing::modelPath("BVH/01_01.bvh"), dir, "scan.obj");
  Result<FileFormat> obj = detectFormat(bvhAsObj);
  ASSERT_FALSE(obj.ok());
  EXPECT_NE(obj.error().message.find("BVH"), std::string::npos);
  Result<Character> loaded = loadCharacter(bvhAsObj);
  EXPECT_FALSE(loaded.ok());
}

TEST(DetectFormat, EmptyMissingAndFolder) {
  const std::string dir = testing::outputDir("detect_empty");
  const std::string empty = dir + "/empty.glb";
  std::ofstream(empty).close();
  Result<FileFormat> format = detectFormat(empty);
  ASSERT_FALSE(format.ok());
  EXPECT_NE(format.error().message.find("empty"), std::string::npos);
  EXPECT_EQ(detectFormat(dir + "/missing.bvh").error().code, ErrorCode::kIo);
  EXPECT_FALSE(detectFormat(dir).ok());
}

TEST(SaveCharacter, RejectsUnknownExtensionWithoutWriting) {
  const std::string dir = testing::outputDir("save_unknown");
  Character character;
  const Status status = saveCharacter(character, dir + "/out.fbx");
  ASSERT_FALSE(status.ok());
  EXPECT_EQ(status.error().code, ErrorCode::kUsage);
  EXPECT_FALSE(std::filesystem::exists(dir + "/out.fbx"));
}

}  // namespace
}  // namespace rigforge
