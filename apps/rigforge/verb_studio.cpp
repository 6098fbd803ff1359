#include <unistd.h>

#include <filesystem>
#include <string>
#include <system_error>
#include <vector>

#include "verbs.hpp"

namespace rigforge::cli {
namespace {

// rigforge-studio beside this program (installed together) or in the build tree's apps/studio.
std::string studioExecutable() {
  std::error_code error;
  const std::filesystem::path self = std::filesystem::read_symlink("/proc/self/exe", error);
  if (error) return "";
  const std::filesystem::path folder = self.parent_path();
  for (const std::filesystem::path& candidate :
       {folder / "rigforge-studio", folder.parent_path() / "studio" / "rigforge-studio"}) {
    if (std::filesystem::is_regular_file(candidate, error)) return candidate.string();
  }
  return "";
}

}  // namespace

Status launchStudio(const std::vector<std::string>& arguments) {
  const std::string executable = studioExecutable();
  if (executable.empty()) {
    return makeError(
        ErrorCode::kUnsupported,
        "expected the editor, rigforge-studio, beside this program or in the build tree's apps/studio "
        "(build with -DRIGFORGE_BUILD_STUDIO=ON), found none");
  }
  std::vector<std::string> all = arguments;
  all.insert(all.begin(), executable);
  std::vector<char*> argv;
  for (std::string& argument : all) argv.push_back(argument.data());
  argv.push_back(nullptr);
  execv(executable.c_str(), argv.data());
  return makeError(
      ErrorCode::kIo,
      "expected to start the editor, failed: " + std::error_code(errno, std::generic_category()).message(),
      executable);
}

VerbAction addStudioVerb(CLI::App& app) {
  // Only for `rigforge --help`: run() hands `rigforge studio …` to launchStudio before parsing, so every
  // argument reaches the editor as typed.
  app.allow_extras();
  return []() -> Status { return launchStudio({}); };
}

}  // namespace rigforge::cli
