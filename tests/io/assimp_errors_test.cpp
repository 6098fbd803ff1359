#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <random>

#include "rigforge/io/assimp_import.hpp"
#include "support/test_paths.hpp"

namespace rigforge {
namespace {

namespace fs = std::filesystem;

std::string writeBytes(const std::string& dir, const std::string& name, const std::string& bytes) {
  const std::string path = dir + "/" + name;
  std::ofstream(path, std::ios::binary) << bytes;
  return path;
}

std::string readBytes(const std::string& path) {
  std::ifstream stream(path, std::ios::binary);
  return std::string((std::istreambuf_iterator<char>(stream)), std::istreambuf_iterator<char>());
}

void expectCleanError(const std::string& path) {
  Result<Character> result = loadWithAssimp(path);
  ASSERT_FALSE(result.ok()) << path << " loaded";
  EXPECT_EQ(result.error().file, path);
  EXPECT_NE(result.error().message.find("expected"), std::string::npos) << result.error().toString();
  EXPECT_NE(result.error().toString().find(path), std::string::npos);
}

TEST(AssimpErrors, MissingFileIsAnIoError) {
  const std::string path = testing::outputDir("assimp_missing") + "/nothing.fbx";
  Result<Character> result = loadWithAssimp(path);
  ASSERT_FALSE(result.ok());
  EXPECT_EQ(result.error().code, ErrorCode::kIo);
  EXPECT_EQ(result.error().file, path);
}

TEST(AssimpErrors, EmptyFileIsAParseError) {
  const std::string path = writeBytes(testing::outputDir("assimp_empty"), "scan.obj", "");
  Result<Character> result = loadWithAssimp(path);
  ASSERT_FALSE(result.ok());
  EXPECT_EQ(result.error().code, ErrorCode::kParse);
  expectCleanError(path);
}

TEST(AssimpErrors, FolderIsAnIoError) {
  const std::string dir = testing::outputDir("assimp_folder");
  Result<Character> result = loadWithAssimp(dir);
  ASSERT_FALSE(result.ok());
  EXPECT_EQ(result.error().code, ErrorCode::kIo);
}

TEST(AssimpErrors, TruncatedFilesGiveErrorsWithAssimpsMessage) {
  const std::string dir = testing::outputDir("assimp_truncated");
  for (const char* model : {"X/BCN_Epileptic.X", "FBX/huesitos.fbx", "PLY/cube_binary.ply", "IQM/mrfixit.iqm",
                            "X/test_cube_binary.x"}) {
    const std::string bytes = readBytes(testing::modelPath(model));
    ASSERT_FALSE(bytes.empty()) << model;
    const std::string path =
        writeBytes(dir, fs::path(model).filename().string(), bytes.substr(0, bytes.size() / 3));
    Result<Character> result = loadWithAssimp(path);
    if (result.ok()) {
      // Some text formats read a prefix as a smaller valid file; it must still be a valid Character.
      EXPECT_TRUE(result->validate().ok()) << model;
      continue;
    }
    EXPECT_EQ(result.error().file, path) << model;
    // A PLY cut inside its header is caught before Assimp, whose PLY reader would loop forever on it, and one
    // cut in its body by the element counts its header declares, which Assimp would read past the end.
    const bool ply = fs::path(model).extension() == ".ply";
    const std::string& message = result.error().message;
    EXPECT_TRUE(ply ? message.find("end_header") != std::string::npos ||
                          message.find("element counts") != std::string::npos
                    : message.find("Assimp") != std::string::npos)
        << result.error().toString();
  }
  // The binary FBX cut short is rejected, not half-read.
  expectCleanError(dir + "/huesitos.fbx");
}

TEST(AssimpErrors, GarbageWithAKnownExtensionIsRejected) {
  const std::string dir = testing::outputDir("assimp_garbage");
  std::mt19937 random(1234);
  std::string garbage(4096, '\0');
  for (char& c : garbage) c = static_cast<char>(random() & 0xFF);
  for (const char* name :
       {"a.fbx", "a.x", "a.ply", "a.blend", "a.dae", "a.3ds", "a.iqm", "a.md5mesh", "a.stl"}) {
    expectCleanError(writeBytes(dir, name, garbage));
  }
  // Text that no reader understands, under a name no reader claims.
  expectCleanError(writeBytes(dir, "notes.xyz123", "hello, this is not a model\n"));
}

// Assimp would allocate the 353 535 235 358 vertices this OFF header declares (minutes, gigabytes): the
// precheck refuses counts that the file's 309 bytes cannot hold, naming the header line.
TEST(AssimpErrors, AnOffHeaderDeclaringMoreThanTheFileHoldsIsRefused) {
  const std::string path = testing::modelPath("invalid/OutOfMemory.off");
  Result<Character> result = loadWithAssimp(path);
  ASSERT_FALSE(result.ok());
  EXPECT_EQ(result.error().code, ErrorCode::kParse);
  EXPECT_EQ(result.error().file, path);
  EXPECT_EQ(result.error().location, "2");
  EXPECT_NE(result.error().message.find("found 353535235358 vertices"), std::string::npos)
      << result.error().message;
  for (const char* valid : {"OFF/Cube.off", "OFF/Wuson.off"}) {
    Result<Character> cube = loadWithAssimp(testing::modelPath(valid));
    ASSERT_TRUE(cube.ok()) << valid << ": " << cube.error().toString();
  }
}

TEST(AssimpErrors, InvalidTestModelsNeverCrash) {
  int errors = 0;
  for (const fs::directory_entry& entry : fs::directory_iterator(testing::modelPath("invalid"))) {
    const std::string path = entry.path().string();
    if (entry.path().extension() == ".txt") continue;
    Result<Character> result = loadWithAssimp(path);
    if (!result.ok()) {
      EXPECT_EQ(result.error().file, path);
      EXPECT_FALSE(result.error().message.empty());
      ++errors;
      continue;
    }
    EXPECT_TRUE(result->validate().ok()) << path;
  }
  EXPECT_GE(errors, 10);
  for (const char* empty : {"empty.3ds", "empty.ase", "empty.lwo", "empty.md5mesh", "empty.obj", "empty.off",
                            "empty.ply", "empty.raw", "empty.smd", "empty.x"}) {
    expectCleanError(testing::modelPath(std::string("invalid/") + empty));
  }
}

}  // namespace
}  // namespace rigforge
