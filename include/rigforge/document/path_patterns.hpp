#pragma once

// How the project's JSON files (studies, batch manifests) write paths: `{key}` placeholders, folders relative
// to the file, and globs in the last component.

#include <string>
#include <utility>
#include <vector>

#include "rigforge/core/result.hpp"

namespace rigforge {

// `text` with every occurrence of the placeholder `key` (written with its braces, "{models}") replaced by
// `value` (also the command templates of the external riggers and the study methods).
std::string substitutePlaceholder(std::string text, const std::string& key, const std::string& value);

// Where a file's {models} placeholder points: `given` when not empty, else $RIGFORGE_MODELS_DIR when set,
// else Debian's assimp-testmodels folder (/usr/share/assimp/models).
std::string modelsFolder(const std::string& given = "");

// What a file's paths are relative to: its placeholders and the folder of the file that wrote them.
struct PathContext {
  std::vector<std::pair<std::string, std::string>> placeholders;  // {"{models}", "/usr/share/assimp/models"}
  std::string folder;  // relative paths start here; empty: the working directory
};

// `written` with its placeholders replaced, under the context's folder when not absolute, normalized.
std::string resolvePath(const std::string& written, const PathContext& context);

// The files `written` names: itself when it has no wildcard (it must exist), else the files of its folder
// whose names match its last component (* ? [...]), in name order (at least one). Errors name `file` and
// `location` (the JSON path).
Result<std::vector<std::string>> expandFilePattern(const std::string& written, const PathContext& context,
                                                   const std::string& file, const std::string& location);

}  // namespace rigforge
