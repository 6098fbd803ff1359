#include "study_paths.hpp"

#include <fnmatch.h>

#include <algorithm>
#include <filesystem>

#include "rigforge/rig/subprocess.hpp"

namespace rigforge::study {

std::string resolvePath(const std::string& written, const StudyPaths& paths) {
  const std::string expanded =
      substitutePlaceholder(substitutePlaceholder(written, "{models}", paths.models), "{study}", paths.study);
  const std::filesystem::path path(expanded);
  if (path.is_absolute() || paths.study.empty()) return path.lexically_normal().string();
  return (std::filesystem::path(paths.study) / path).lexically_normal().string();
}

Result<std::vector<std::string>> expandFiles(const std::string& written, const StudyPaths& paths,
                                             const std::string& file, const std::string& location) {
  const std::filesystem::path resolved(resolvePath(written, paths));
  const std::string pattern = resolved.filename().string();
  std::error_code ec;
  if (pattern.find_first_of("*?[") == std::string::npos) {
    if (!std::filesystem::is_regular_file(resolved, ec))
      return makeError(ErrorCode::kIo, "expected a file at '" + resolved.string() + "', found none", file,
                       location);
    return std::vector<std::string>{resolved.string()};
  }
  std::vector<std::string> matches;
  for (const auto& entry : std::filesystem::directory_iterator(resolved.parent_path(), ec)) {
    if (entry.is_regular_file(ec) && fnmatch(pattern.c_str(), entry.path().filename().c_str(), 0) == 0)
      matches.push_back(entry.path().string());
  }
  if (matches.empty())
    return makeError(ErrorCode::kIo, "expected files matching '" + resolved.string() + "', found none", file,
                     location);
  std::sort(matches.begin(), matches.end());
  return matches;
}

}  // namespace rigforge::study
