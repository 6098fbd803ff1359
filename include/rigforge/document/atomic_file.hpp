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

// Removes the temporary files that writeFileAtomically left beside `path` in processes that were killed
// before they could rename or remove them (their process id, in the temporary's name, no longer runs on this
// machine). Returns how many it removed.
int removeAbandonedTemporaries(const std::string& path);

// Reads a whole file. The error names the path and the reason (missing, unreadable, a folder).
Result<std::vector<std::uint8_t>> readFileBytes(const std::string& path);
Result<std::string> readFileText(const std::string& path);

}  // namespace rigforge
