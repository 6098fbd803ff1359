// Every real file RigForge reads through Assimp or BVH, exported as GLB and as .gltf, passes the Khronos
// glTF-Validator and reads back with the same skeleton, skins, clips and vertex counts.
#include <gtest/gtest.h>

#include <filesystem>

#include "rigforge/io/character_file.hpp"
#include "support/gltf_validator.hpp"
#include "support/test_paths.hpp"

namespace rigforge {
namespace {

class ExportRealFile : public ::testing::TestWithParam<const char*> {};

int totalVertices(const Character& character) {
  int count = 0;
  for (const Mesh& mesh : character.meshes) count += mesh.vertexCount();
  return count;
}

TEST_P(ExportRealFile, ValidatesAndReadsBack) {
  const std::string source = testing::modelPath(GetParam());
  Result<Character> original = loadCharacter(source);
  ASSERT_TRUE(original.ok()) << original.error().toString();
  std::string stem = std::filesystem::path(source).filename().string();
  const std::string dir = testing::outputDir("export_real_" + stem);
  for (const char* extension : {".glb", ".gltf"}) {
    const std::string path = dir + "/" + stem + extension;
    const Status saved = saveCharacter(*original, path);
    ASSERT_TRUE(saved.ok()) << saved.error().toString();
    EXPECT_TRUE(testing::passesGltfValidator(path));
    Result<Character> back = loadCharacter(path);
    ASSERT_TRUE(back.ok()) << back.error().toString();
    EXPECT_EQ(back->skins.size(), original->skins.size());
    EXPECT_EQ(back->clips.size(), original->clips.size());
    EXPECT_EQ(totalVertices(*back), totalVertices(*original));
    EXPECT_EQ(back->images.size(), original->images.size());
    for (const Image& image : back->images) {
      EXPECT_TRUE(image.mimeType == "image/png" || image.mimeType == "image/jpeg") << image.mimeType;
    }
    for (size_t c = 0; c < original->clips.size() && c < back->clips.size(); ++c) {
      EXPECT_NEAR(back->clips[c].duration(), original->clips[c].duration(), 1e-5) << original->clips[c].name;
    }
  }
}

INSTANTIATE_TEST_SUITE_P(RealData, ExportRealFile,
                         ::testing::Values("BVH/01_01.bvh", "BVH/Boxing_Toes.bvh", "X/BCN_Epileptic.X",
                                           "X/Testwuson.X", "BLEND/HUMAN.blend", "Collada/duck.dae",
                                           "OBJ/spider.obj", "PLY/cube.ply", "FBX/huesitos.fbx",
                                           "FBX/animation_with_skeleton.fbx", "IQM/mrfixit.iqm",
                                           "MD5/SimpleCube.md5mesh", "SMD/WusonSMD.smd"),
                         [](const ::testing::TestParamInfo<const char*>& param) {
                           std::string name = std::filesystem::path(param.param).stem().string();
                           for (char& c : name) {
                             if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
                           }
                           return name;
                         });

}  // namespace
}  // namespace rigforge
