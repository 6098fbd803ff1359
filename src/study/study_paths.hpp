#pragma once

// How a study file's paths are written: placeholders, folders relative to the study, globs.

#include <string>
#include <vector>

#include "rigforge/core/result.hpp"
#include "rigforge/study/study_definition.hpp"

namespace rigforge::study {

// `written` with {models} and {study} replaced, relative to the study's folder when not absolute.
std::string resolvePath(const std::string& written, const StudyPaths& paths);

// The files `written` names: itself when it has no wildcard (it must exist), else the files of its folder
// whose names match its last component (* ? [...]), in name order (at least one). Errors name `file` and
// `location` (the JSON path).
Result<std::vector<std::string>> expandFiles(const std::string& written, const StudyPaths& paths,
                                             const std::string& file, const std::string& location);

}  // namespace rigforge::study
