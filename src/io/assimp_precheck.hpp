#pragma once

#include <string>

#include "rigforge/core/result.hpp"

namespace rigforge::assimp_detail {

// Rejects, before Assimp sees them, inputs on which Assimp 5.2 is known to hang rather than fail: a PLY file
// (starting with "ply") whose header never reaches "end_header" (Assimp's PLY header parser loops forever).
// Reads at most the first 64 KiB of the file.
Status precheckForAssimp(const std::string& path);

}  // namespace rigforge::assimp_detail
