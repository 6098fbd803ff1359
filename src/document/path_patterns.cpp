#include "rigforge/document/path_patterns.hpp"

#include <fnmatch.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>

namespace rigforge {

std::string substitutePlaceholder(std::string text, const std::string& key, const std::string& value) {
  for (size_t at = text.find(key); at != std::string::npos; at = text.find(key, at + value.size()))
    text.replace(at, key.size(), value);
  return text;
}

std::string modelsFolder(const std::string& given) {
  if (!given.empty()) return given;
  if (const char* models = std::getenv("RIGFORGE_MODELS_DIR"); models != nullptr && *models != '\0')
    return models;
  return "/usr/share/assimp/models";
}

std::string resolvePath(const std::string& written, const PathContext& context) {
  std::string expanded = written;
  for (const auto& [key, value] : context.placeholders)
    expanded = substitutePlaceholder(expanded, key, value);
  const std::filesystem::path path(expanded);
  if (path.is_absolute() || context.folder.empty()) return path.lexically_normal().string();
  return (std::filesystem::path(context.folder) / path).lexically_normal().string();
}

Result<std::vector<std::string>> expandFilePattern(const std::string& written, const PathContext& context,
                                                   const std::string& file, const std::string& location) {
  const std::filesystem::path resolved(resolvePath(written, context));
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

}  // namespace rigforge
