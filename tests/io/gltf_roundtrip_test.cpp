// Import → export → import of every glTF sample under assimp's glTF2 folder: tinygltf-accepted files round
// trip without loss (GLB and .gltf) and every export passes the Khronos glTF-Validator; files rejected by
// tinygltf or RigForge give a clear error naming the file, never a crash.
#include <gtest/gtest.h>
#include <tiny_gltf.h>

#include <filesystem>
#include <map>

#include "io/gltf_compare.hpp"
#include "rigforge/io/gltf.hpp"
#include "support/gltf_validator.hpp"
#include "support/test_paths.hpp"

namespace rigforge {
namespace {

std::vector<std::string> sampleFiles() {
  std::vector<std::string> files;
  for (const auto& entry : std::filesystem::recursive_directory_iterator(testing::modelPath("glTF2"))) {
    const std::string extension = entry.path().extension().string();
    if (entry.is_regular_file() && (extension == ".gltf" || extension == ".glb"))
      files.push_back(entry.path().string());
  }
  std::sort(files.begin(), files.end());
  return files;
}

bool ignoreImage(tinygltf::Image*, const int, std::string*, std::string*, int, int, const unsigned char*, int,
                 void*) {
  return true;
}

bool tinygltfAccepts(const std::string& path) {
  tinygltf::TinyGLTF loader;
  loader.SetImageLoader(ignoreImage, nullptr);
  tinygltf::Model model;
  std::string error;
  std::string warning;
  return path.ends_with(".glb") ? loader.LoadBinaryFromFile(&model, &error, &warning, path)
                                : loader.LoadASCIIFromFile(&model, &error, &warning, path);
}

// Files tinygltf accepts that RigForge rejects on purpose, with the JSON location its error must name.
const std::map<std::string, std::string>& expectedRejections() {
  static const std::map<std::string, std::string> rejections = {
      {"BoxWithInfinites-glTF-Binary/BoxWithInfinites.glb", "attributes.POSITION"},
      {"IndexOutOfRange/IndexOutOfRange.gltf", "indices"},
      {"IndexOutOfRange/AllIndicesOutOfRange.gltf", "indices"},
      {"RecursiveNodes/RecursiveNodes.gltf", "nodes["},
      {"draco/2CylinderEngine.gltf", "extensionsRequired[0]"},  // KHR_draco_mesh_compression
      {"BoxTextured-glTF-techniqueWebGL/BoxTextured.gltf", "extensionsRequired[0]"},    // KHR_technique_webgl
      {"glTF-Asset-Generator/Mesh_PrimitiveMode/Mesh_PrimitiveMode_00.gltf", ".mode"},  // POINTS
      {"glTF-Asset-Generator/Mesh_PrimitiveMode/Mesh_PrimitiveMode_01.gltf", ".mode"},  // LINES
      {"glTF-Asset-Generator/Mesh_PrimitiveMode/Mesh_PrimitiveMode_02.gltf", ".mode"},  // LINE_LOOP
      {"glTF-Asset-Generator/Mesh_PrimitiveMode/Mesh_PrimitiveMode_03.gltf", ".mode"},  // LINE_STRIP
      {"glTF-Asset-Generator/Mesh_PrimitiveMode/Mesh_PrimitiveMode_07.gltf", ".mode"},  // POINTS
      {"glTF-Asset-Generator/Mesh_PrimitiveMode/Mesh_PrimitiveMode_08.gltf", ".mode"},  // LINES
      {"glTF-Asset-Generator/Mesh_PrimitiveMode/Mesh_PrimitiveMode_09.gltf", ".mode"},  // LINE_LOOP
      {"glTF-Asset-Generator/Mesh_PrimitiveMode/Mesh_PrimitiveMode_10.gltf", ".mode"},  // LINE_STRIP
      {"IncorrectVertexArrays/Cube.gltf", ".mode"},                                     // LINES
      {"wrongTypes/badArray.gltf", "meshes[0].primitives"},
      {"wrongTypes/badExtension.gltf", "extensions.KHR_texture_transform"},
      {"wrongTypes/badNumber.gltf", "normalTexture.scale"},
      {"wrongTypes/badObject.gltf", "pbrMetallicRoughness"},
      {"wrongTypes/badString.gltf", "scenes[0].name"},
      {"wrongTypes/badUint.gltf", "baseColorTexture.index"},
      {"SchemaFailures/sceneWrongType.gltf", "scene"},
  };
  return rejections;
}

TEST(GltfRoundTrip, EverySampleRoundTripsOrFailsClearly) {
  const std::vector<std::string> files = sampleFiles();
  ASSERT_GT(files.size(), 30u);
  const std::string out = testing::outputDir("gltf_roundtrip");
  int roundTripped = 0;
  for (size_t f = 0; f < files.size(); ++f) {
    const std::string& path = files[f];
    const std::string fileName = std::filesystem::relative(path, testing::modelPath("glTF2")).string();
    SCOPED_TRACE(path);
    Result<Character> first = loadGltf(path);
    const auto rejection = expectedRejections().find(fileName);
    if (!tinygltfAccepts(path) || rejection != expectedRejections().end()) {
      ASSERT_FALSE(first.ok()) << "expected an error for " << path;
      EXPECT_EQ(first.error().file, path);
      EXPECT_FALSE(first.error().message.empty());
      if (rejection != expectedRejections().end()) {
        EXPECT_NE(first.error().location.find(rejection->second), std::string::npos)
            << first.error().toString();
      }
      continue;
    }
    if (!first.ok()) {
      ADD_FAILURE() << first.error().toString();
      continue;
    }
    for (bool binary : {true, false}) {
      const std::string exported = out + "/" + std::to_string(f) + "_" +
                                   std::filesystem::path(path).stem().string() + (binary ? ".glb" : ".gltf");
      ASSERT_TRUE(saveGltf(*first, exported, GltfWriteOptions{binary}).ok());
      EXPECT_TRUE(testing::passesGltfValidator(exported));
      Result<Character> second = loadGltf(exported);
      if (!second.ok()) {
        ADD_FAILURE() << second.error().toString();
        continue;
      }
      EXPECT_TRUE(testing::sameCharacter(*first, *second));
      EXPECT_EQ(second->source.format, binary ? "GLB" : "glTF");
    }
    ++roundTripped;
  }
  EXPECT_GE(roundTripped, 20);
}

}  // namespace
}  // namespace rigforge
