#pragma once

#include <string>
#include <string_view>

#include "rigforge/core/result.hpp"

namespace rigforge::assimp_detail {

// Rejects, before Assimp sees them, inputs on which Assimp 5.2 is known to hang, to allocate what the file
// cannot hold, or to read bad values silently, naming the line (or byte) at fault: a PLY file whose header
// never reaches "end_header" (Assimp's header parser loops forever) or whose element counts need more bytes
// than the file has; an OFF header or a binary STL facet count declaring more than the file holds; an OBJ
// file that fails precheckObj. Reads the first 64 KiB of the file, and all of an OBJ file.
Status precheckForAssimp(const std::string& path);

// What Assimp's OBJ reader lets through silently or rejects without a line number: vertex, texture and
// normal lines whose values are not finite numbers within ±kMaxCoordinate (it reads "zero" as 0 and keeps
// NaN), faces of fewer than three corners (dropped as lines and points) and face indices that are 0 or
// beyond the elements of their kind. Errors name the line.
Status precheckObj(std::string_view text, const std::string& path);

}  // namespace rigforge::assimp_detail
