#pragma once

#include <cstdint>
#include <vector>

#include "rigforge/core/character.hpp"

namespace rigforge {

// Where a vertex of a gathered mesh came from in its Character.
struct VertexSource {
  int mesh = 0;       // index into Character::meshes
  int primitive = 0;  // index into Mesh::primitives
  int vertex = 0;     // index into Primitive::positions
};

// Every triangle of a character's placed meshes as one list in model space, the input of mesh preparation
// and rigging; `sources` leads every vertex back to its primitive so results can be written there.
struct GatheredMesh {
  std::vector<Vec3> positions;         // #V model space (rest pose), metres
  std::vector<std::uint32_t> indices;  // 3 × #triangles into `positions`
  std::vector<VertexSource> sources;   // #V origin of each vertex
};

// Gathers the primitives of every MeshInstance: skinned ones in bind space (model space at bind time), rigid
// ones moved by their node's rest model matrix. A mesh placed by no instance is taken as it is.
GatheredMesh gatherCharacterMesh(const Character& character);

}  // namespace rigforge
