// Broken glTF input, generated here from a valid export and then damaged, plus the broken files shipped in
// assimp's test models: each gives a clear Error naming the file and a JSON location, never a crash.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <filesystem>
#include <limits>
#include <nlohmann/json.hpp>

#include "io/gltf_synthetic.hpp"
#include "rigforge/document/atomic_file.hpp"
#include "rigforge/io/gltf.hpp"
#include "support/test_paths.hpp"

namespace rigforge {
namespace {

// A valid GLB split into its JSON and BIN chunks, to damage and reassemble.
struct Glb {
  nlohmann::json json;
  std::string bin;

  static Glb from(const std::string& bytes) {
    std::uint32_t jsonLength = 0;
    std::memcpy(&jsonLength, bytes.data() + 12, 4);
    Glb glb;
    glb.json = nlohmann::json::parse(bytes.substr(20, jsonLength));
    glb.bin = bytes.substr(20 + jsonLength + 8);
    return glb;
  }

  std::string bytes() const {
    std::string text = json.dump();
    text.resize((text.size() + 3) & ~size_t{3}, ' ');
    std::string out = "glTF";
    const auto u32 = [&](std::uint32_t v) { out.append(reinterpret_cast<const char*>(&v), 4); };
    u32(2);
    u32(static_cast<std::uint32_t>(12 + 8 + text.size() + 8 + bin.size()));
    u32(static_cast<std::uint32_t>(text.size()));
    out += "JSON" + text;
    u32(static_cast<std::uint32_t>(bin.size()));
    out.append("BIN\0", 4);
    return out + bin;
  }

  // Byte offset in `bin` of the first element of accessor `index`.
  size_t offsetOf(int index) const {
    const nlohmann::json& accessor = json["accessors"][index];
    const nlohmann::json& view = json["bufferViews"][accessor["bufferView"].get<int>()];
    return view.value("byteOffset", 0) + accessor.value("byteOffset", 0);
  }
};

std::string validGlb() {
  Result<std::string> bytes = gltfToText(testing::syntheticSkinnedCylinder(4, 6, 3, 4, 4));
  EXPECT_TRUE(bytes.ok());
  return *bytes;
}

Error readBroken(const std::string& bytes, const std::string& name = "broken.glb") {
  Result<Character> result = parseGltf(bytes, name, "");
  EXPECT_FALSE(result.ok());
  if (result.ok()) return {};
  EXPECT_EQ(result.error().file, name);
  EXPECT_FALSE(result.error().message.empty());
  return result.error();
}

TEST(GltfBadInput, EmptyAndTruncatedFiles) {
  EXPECT_EQ(readBroken("").location, "byte 0");
  const std::string glb = validGlb();
  for (size_t size : {size_t{3}, size_t{11}, size_t{19}, glb.size() / 2, glb.size() - 1}) {
    SCOPED_TRACE(size);
    const Error error = readBroken(glb.substr(0, size));
    EXPECT_EQ(error.code, ErrorCode::kParse);
    EXPECT_FALSE(error.location.empty());
  }
  Result<std::string> text =
      gltfToText(testing::syntheticSkinnedCylinder(4, 6, 3, 4, 4), GltfWriteOptions{false});
  ASSERT_TRUE(text.ok());
  const Error error = readBroken(text->substr(0, text->size() / 2), "broken.gltf");
  EXPECT_EQ(error.code, ErrorCode::kParse);
  EXPECT_EQ(error.location.rfind("byte ", 0), 0u) << error.toString();
}

TEST(GltfBadInput, WrongGlbMagic) {
  std::string glb = validGlb();
  glb[0] = 'X';
  const Error error = readBroken(glb);
  EXPECT_EQ(error.location, "byte 0");
  EXPECT_NE(error.message.find("magic"), std::string::npos);
}

TEST(GltfBadInput, JsonThatIsNotGltf) {
  EXPECT_EQ(readBroken(R"({"hello": 1})", "x.gltf").location, "asset");
  EXPECT_EQ(readBroken("[1, 2, 3]", "x.gltf").location, "(root)");
  EXPECT_EQ(readBroken(R"({"asset": {"version": "1.0"}})", "x.gltf").code, ErrorCode::kUnsupported);
  EXPECT_EQ(readBroken(R"({"asset": {"version": "2.0"}, "meshes": [3]})", "x.gltf").location, "meshes[0]");
}

TEST(GltfBadInput, MissingAndRefusedExternalBuffers) {
  const std::string dir = testing::outputDir("gltf_bad_missing_buffer");
  const std::string path = dir + "/missing.gltf";
  ASSERT_TRUE(writeFileAtomically(
                  path, R"({"asset": {"version": "2.0"}, "buffers": [{"uri": "gone.bin", "byteLength": 8}]})")
                  .ok());
  Result<Character> missing = loadGltf(path);
  ASSERT_FALSE(missing.ok());
  EXPECT_EQ(missing.error().code, ErrorCode::kIo);
  EXPECT_EQ(missing.error().file, path);
  EXPECT_EQ(missing.error().location, "buffers[0].uri");
  Result<std::string> text = readFileText(path);
  ASSERT_TRUE(text.ok());
  EXPECT_EQ(readBroken(*text, "memory.gltf").location, "buffers[0].uri");

  Result<Character> shipped = loadGltf(testing::modelPath("glTF2/MissingBin/BoxTextured.gltf"));
  ASSERT_FALSE(shipped.ok());
  EXPECT_EQ(shipped.error().location, "buffers[0].uri");
  EXPECT_FALSE(loadGltf(dir + "/does-not-exist.glb").ok());
}

TEST(GltfBadInput, AccessorBeyondItsBufferView) {
  Glb glb = Glb::from(validGlb());
  const int position = glb.json["meshes"][0]["primitives"][0]["attributes"]["POSITION"].get<int>();
  glb.json["accessors"][position]["count"] = 100000;
  const Error error = readBroken(glb.bytes());
  EXPECT_EQ(error.location, "accessors[" + std::to_string(position) + "]") << error.toString();
}

TEST(GltfBadInput, BufferViewBeyondItsBuffer) {
  Glb glb = Glb::from(validGlb());
  glb.json["bufferViews"][0]["byteLength"] = 1 << 30;
  const Error error = readBroken(glb.bytes());
  EXPECT_NE(error.location.find("bufferViews[0]"), std::string::npos) << error.toString();
}

TEST(GltfBadInput, IndexBeyondVertexCount) {
  Glb glb = Glb::from(validGlb());
  const int indices = glb.json["meshes"][0]["primitives"][0]["indices"].get<int>();
  const std::uint16_t tooLarge = 5000;
  std::memcpy(&glb.bin[glb.offsetOf(indices)], &tooLarge, 2);
  const Error error = readBroken(glb.bytes());
  EXPECT_EQ(error.location, "meshes[0].primitives[0].indices") << error.toString();
  EXPECT_NE(error.message.find("5000"), std::string::npos);
}

TEST(GltfBadInput, NonFinitePositionsAndKeyframes) {
  for (float bad : {std::numeric_limits<float>::quiet_NaN(), std::numeric_limits<float>::infinity()}) {
    Glb glb = Glb::from(validGlb());
    const int position = glb.json["meshes"][0]["primitives"][0]["attributes"]["POSITION"].get<int>();
    std::memcpy(&glb.bin[glb.offsetOf(position) + 4], &bad, 4);
    EXPECT_EQ(readBroken(glb.bytes()).location, "meshes[0].primitives[0].attributes.POSITION");

    Glb keys = Glb::from(validGlb());
    const int input = keys.json["animations"][0]["samplers"][0]["input"].get<int>();
    std::memcpy(&keys.bin[keys.offsetOf(input) + 4], &bad, 4);
    EXPECT_EQ(readBroken(keys.bytes()).location, "animations[0].samplers[0].input");

    Glb values = Glb::from(validGlb());
    const int output = values.json["animations"][0]["samplers"][0]["output"].get<int>();
    std::memcpy(&values.bin[values.offsetOf(output)], &bad, 4);
    EXPECT_EQ(readBroken(values.bytes()).location, "animations[0].samplers[0].output");
  }
}

TEST(GltfBadInput, DecreasingKeyTimes) {
  Glb glb = Glb::from(validGlb());
  const int input = glb.json["animations"][0]["samplers"][0]["input"].get<int>();
  const float early = -1.0f;
  std::memcpy(&glb.bin[glb.offsetOf(input) + 8], &early, 4);
  EXPECT_EQ(readBroken(glb.bytes()).location, "animations[0].samplers[0].input");
}

TEST(GltfBadInput, WeightsNotSummingToOneAreRenormalizedWithAWarning) {
  Glb glb = Glb::from(validGlb());
  const int weights = glb.json["meshes"][0]["primitives"][0]["attributes"]["WEIGHTS_0"].get<int>();
  const float doubled[4] = {0.8f, 0.6f, 0.4f, 0.2f};
  std::memcpy(&glb.bin[glb.offsetOf(weights)], doubled, sizeof(doubled));
  Result<Character> result = parseGltf(glb.bytes(), "heavy.glb", "");
  ASSERT_TRUE(result.ok()) << result.error().toString();
  const VertexInfluences& influences = result->meshes[0].primitives[0].influences;
  float sum = 0.0f;
  for (int k = 0; k < 4; ++k) sum += influences.weights[static_cast<size_t>(k)];
  EXPECT_NEAR(sum, 1.0f, 1e-6f);
  EXPECT_NEAR(influences.weights[0], 0.4f, 1e-6f);
  ASSERT_EQ(result->source.warnings.size(), 1u);
  EXPECT_NE(result->source.warnings[0].find("renormalized"), std::string::npos);
  EXPECT_NE(result->source.warnings[0].find("meshes[0].primitives[0]"), std::string::npos);
}

TEST(GltfBadInput, ShippedInvalidFilesFailClearly) {
  for (const char* name :
       {"invalid/empty.obj", "invalid/malformed.obj", "invalid/empty.x", "invalid/OutOfMemory.off"}) {
    const std::string path = testing::modelPath(name);
    Result<Character> result = loadGltf(path);
    ASSERT_FALSE(result.ok()) << name;
    EXPECT_EQ(result.error().file, path);
  }
}

}  // namespace
}  // namespace rigforge
