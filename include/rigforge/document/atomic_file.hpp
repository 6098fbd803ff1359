#pragma once

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "rigforge/core/result.hpp"

namespace rigforge {

// Writes `bytes` to `path` atomically: into a temporary file in the same folder, flushed, then renamed over
// `path`. On any failure the temporary file is removed and an existing `path` is left untouched.
Status writeFileAtomically(const std::string& path, std::string_view bytes);

// Reads a whole file. The error names the path and the reason (missing, unreadable, a folder).
Result<std::vector<std::uint8_t>> readFileBytes(const std::string& path);
Result<std::string> readFileText(const std::string& path);

}  // namespace rigforge
