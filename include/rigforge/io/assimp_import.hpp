#pragma once

#include <string>

#include "rigforge/core/character.hpp"
#include "rigforge/io/options.hpp"

namespace rigforge {

// Reads any format Assimp supports (FBX, DAE, OBJ, PLY, STL, X, IQM, MD5, SMD, blend, …) into a Character:
// the node hierarchy as a skeleton, meshes with their vertex data and materials, bones as skins with inverse
// bind matrices, animations as clips. Units and up axis are detected and converted unless `options` says
// otherwise.
Result<Character> loadWithAssimp(const std::string& path, const ImportOptions& options = {});

}  // namespace rigforge
