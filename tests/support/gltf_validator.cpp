#include "support/gltf_validator.hpp"

#include <array>
#include <cstdio>
#include <filesystem>
#include <memory>

namespace rigforge::testing {

::testing::AssertionResult passesGltfValidator(const std::string& path) {
  return passesGltfValidator(std::vector<std::string>{path});
}

::testing::AssertionResult passesGltfValidator(const std::vector<std::string>& paths) {
  const std::string script = std::string(RIGFORGE_SOURCE_DIR) + "/scripts/validate-gltf.mjs";
  if (!std::filesystem::exists(std::string(RIGFORGE_VALIDATOR_DIR) + "/package.json")) {
    return ::testing::AssertionFailure()
           << "gltf-validator is not installed in " << RIGFORGE_VALIDATOR_DIR << " (run scripts/setup.sh)";
  }
  std::string command = "node '" + script + "' '" + std::string(RIGFORGE_VALIDATOR_DIR) + "'";
  for (const std::string& path : paths) command += " '" + path + "'";
  command += " 2>&1";
  std::unique_ptr<FILE, int (*)(FILE*)> pipe(popen(command.c_str(), "r"), pclose);
  if (!pipe) return ::testing::AssertionFailure() << "could not run " << command;
  std::string output;
  std::array<char, 4096> buffer{};
  while (size_t n = fread(buffer.data(), 1, buffer.size(), pipe.get())) output.append(buffer.data(), n);
  const int status = pclose(pipe.release());
  if (status != 0)
    return ::testing::AssertionFailure() << "glTF-Validator rejected one of " << paths.size() << " files:\n"
                                         << output;
  return ::testing::AssertionSuccess();
}

}  // namespace rigforge::testing
