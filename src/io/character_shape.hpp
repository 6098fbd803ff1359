#pragma once

#include <string>

#include "rigforge/core/character.hpp"
#include "rigforge/core/result.hpp"

namespace rigforge::io_detail {

// Refuses a file that loads but holds no shape to work on: meshes whose triangles all have no area (a mesh of
// one point, corners on one line), or, in a file without meshes, skeletons of several joints that all stay at
// their root in the rest pose and every clip key (every bone of zero length). Errors name `path` and the mesh
// or skeleton.
Status checkCharacterHasShape(const Character& character, const std::string& path);

}  // namespace rigforge::io_detail
