// Export of synthetic characters: validator-clean GLB and .gltf, 8 influences, every interpolation, images
// written byte for byte, atomic writes that never clobber an existing file on failure.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "io/gltf_compare.hpp"
#include "io/gltf_synthetic.hpp"
#include "rigforge/document/atomic_file.hpp"
#include "rigforge/io/gltf.hpp"
#include "support/gltf_validator.hpp"
#include "support/test_paths.hpp"

namespace rigforge {
namespace {

// A 1×1 PNG file's bytes (never decoded: only carried through).
const std::vector<std::uint8_t> kPng = {
    0x89, 'P',  'N',  'G',  0x0D, 0x0A, 0x1A, 0x0A, 0,    0,    0,    13,   'I',  'H',  'D',  'R', 0, 0,
    0,    1,    0,    0,    0,    1,    8,    6,    0,    0,    0,    0x1F, 0x15, 0xC4, 0x89, 0,   0, 0,
    13,   'I',  'D',  'A',  'T',  0x78, 0x9C, 0x63, 0xF8, 0xCF, 0xC0, 0xF0, 0x1F, 0,    5,    0,   1, 0xFF,
    0x89, 0x99, 0x3D, 0x1D, 0,    0,    0,    0,    'I',  'E',  'N',  'D',  0xAE, 0x42, 0x60, 0x82};

Character texturedCylinder(int influences) {
  Character character = testing::syntheticSkinnedCylinder(6, 8, 5, influences, 10);
  character.images.push_back(Image{"albedo", "image/png", "", kPng});
  character.samplers.push_back(Sampler{"linear", 9729, 9987, 33071, 10497});
  character.textures.push_back(Texture{"albedo", 0, 0});
  character.materials[0].baseColorTexture.texture = 0;
  character.materials[0].baseColorTexture.extensionsJson =
      R"({"KHR_texture_transform":{"offset":[0.5,0.0],"scale":[2.0,2.0]}})";
  return character;
}

TEST(GltfWriter, SyntheticCharactersRoundTripAndValidate) {
  const std::string out = testing::outputDir("gltf_writer");
  for (int influences : {4, 8}) {
    const Character character = texturedCylinder(influences);
    ASSERT_TRUE(character.validate().ok()) << character.validate().error().toString();
    for (bool binary : {true, false}) {
      const std::string path = out + "/cylinder" + std::to_string(influences) + (binary ? ".glb" : ".gltf");
      const Status written = saveGltf(character, path, GltfWriteOptions{binary});
      ASSERT_TRUE(written.ok()) << written.error().toString();
      EXPECT_TRUE(testing::passesGltfValidator(path));
      Result<Character> back = loadGltf(path);
      ASSERT_TRUE(back.ok()) << back.error().toString();
      EXPECT_TRUE(testing::sameCharacter(character, *back));
      EXPECT_TRUE(back->source.warnings.empty()) << back->source.warnings.front();
      EXPECT_EQ(back->meshes[0].primitives[0].influences.perVertex, influences);
      EXPECT_EQ(back->clips[0].findTracks(0)->translation.interpolation, Interpolation::kCubicSpline);
      EXPECT_EQ(back->clips[0].findTracks(0)->scale.interpolation, Interpolation::kStep);
      EXPECT_EQ(back->images[0].bytes, kPng);
    }
  }
}

TEST(GltfWriter, GeneratorIsRigForgeAndJsonHasNoEmptyArrays) {
  Result<std::string> text = gltfToText(texturedCylinder(4), GltfWriteOptions{false});
  ASSERT_TRUE(text.ok());
  EXPECT_NE(text->find("\"generator\": \"RigForge\""), std::string::npos);
  EXPECT_EQ(text->find("[]"), std::string::npos);
  EXPECT_NE(text->find("KHR_texture_transform"), std::string::npos);
  EXPECT_NE(text->find("\"extensionsUsed\""), std::string::npos);
}

TEST(GltfWriter, RejectsAnInvalidCharacterAndLeavesTheTargetUntouched) {
  const std::string out = testing::outputDir("gltf_writer_invalid");
  const std::string path = out + "/keep.glb";
  ASSERT_TRUE(writeFileAtomically(path, "previous").ok());
  Character broken = texturedCylinder(4);
  broken.meshes[0].primitives[0].indices.push_back(100000);
  broken.meshes[0].primitives[0].indices.push_back(0);
  broken.meshes[0].primitives[0].indices.push_back(1);
  const Status status = saveGltf(broken, path);
  ASSERT_FALSE(status.ok());
  EXPECT_EQ(status.error().file, path);
  Result<std::string> kept = readFileText(path);
  ASSERT_TRUE(kept.ok());
  EXPECT_EQ(*kept, "previous");
}

TEST(GltfWriter, WritesLargeMeshesWithUnsignedIntIndices) {
  const Character character = testing::syntheticSkinnedCylinder(300, 250, 3, 4, 2);
  ASSERT_GT(character.meshes[0].vertexCount(), 65535);
  const std::string path = testing::outputDir("gltf_writer_large") + "/large.glb";
  ASSERT_TRUE(saveGltf(character, path).ok());
  EXPECT_TRUE(testing::passesGltfValidator(path));
  Result<Character> back = loadGltf(path);
  ASSERT_TRUE(back.ok()) << back.error().toString();
  EXPECT_TRUE(testing::sameCharacter(character, *back));
}

TEST(GltfWriter, TrustsTheImageSignatureOverADeclaredMimeType) {
  Character character = texturedCylinder(4);
  character.images[0].mimeType = "image/jpg";
  const std::string path = testing::outputDir("gltf_writer_mime") + "/mislabelled.glb";
  ASSERT_TRUE(saveGltf(character, path).ok());
  EXPECT_TRUE(testing::passesGltfValidator(path));
  Result<Character> back = loadGltf(path);
  ASSERT_TRUE(back.ok()) << back.error().toString();
  EXPECT_EQ(back->images[0].mimeType, "image/png");
  EXPECT_EQ(back->images[0].bytes, kPng);
}

TEST(GltfWriter, RefusesAnUndecodableImageAndLeavesNoFile) {
  Character character = texturedCylinder(4);
  character.images[0].mimeType = "image/x-bogus";
  character.images[0].bytes = {1, 2, 3, 4, 5, 6, 7, 8};
  const std::string path = testing::outputDir("gltf_writer_bad_image") + "/bad.glb";
  const Status status = saveGltf(character, path);
  ASSERT_FALSE(status.ok());
  EXPECT_EQ(status.error().code, ErrorCode::kUnsupported);
  EXPECT_EQ(status.error().location, "images[0]");
  EXPECT_FALSE(std::filesystem::exists(path));
}

}  // namespace
}  // namespace rigforge
