#include "support/blender_inspect.hpp"

#include <array>
#include <cstdio>
#include <filesystem>
#include <memory>

namespace rigforge::testing {

bool blenderAvailable() { return std::filesystem::exists("/usr/bin/blender"); }

nlohmann::json inspectWithBlender(const std::string& path) {
  const std::string script = std::string(RIGFORGE_SOURCE_DIR) + "/scripts/blender-inspect.py";
  const std::string command =
      "/usr/bin/blender -b --factory-startup --python '" + script + "' -- '" + path + "' 2>&1";
  std::unique_ptr<FILE, int (*)(FILE*)> pipe(popen(command.c_str(), "r"), pclose);
  if (!pipe) return {{"error", "could not run " + command}};
  std::string output;
  std::array<char, 4096> buffer{};
  while (size_t n = fread(buffer.data(), 1, buffer.size(), pipe.get())) output.append(buffer.data(), n);
  pclose(pipe.release());
  const std::string marker = "RIGFORGE_REPORT ";
  const size_t start = output.find(marker);
  if (start == std::string::npos) return {{"error", output}};
  const size_t end = output.find('\n', start);
  return nlohmann::json::parse(output.substr(start + marker.size(), end - start - marker.size()), nullptr, false);
}

}  // namespace rigforge::testing
