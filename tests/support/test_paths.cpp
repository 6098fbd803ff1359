#include "support/test_paths.hpp"

#include <filesystem>

namespace rigforge::testing {

std::string modelPath(const std::string& relative) { return std::string(RIGFORGE_MODELS_DIR) + "/" + relative; }

std::string sourcePath(const std::string& relative) { return std::string(RIGFORGE_SOURCE_DIR) + "/" + relative; }

std::string outputDir(const std::string& testName) {
  const std::filesystem::path dir = std::filesystem::path(RIGFORGE_TEST_OUTPUT_DIR) / testName;
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir.string();
}

}  // namespace rigforge::testing
