#pragma once

#include <cstdint>
#include <span>
#include <vector>

namespace rigforge {

// Connected components of a triangle mesh by shared vertex indices (union-find): per vertex a component id
// in 0 .. count − 1, numbered in order of each component's lowest vertex. A vertex in no triangle is a
// component of its own. Used when the caller (mesh preparation) does not give components.
struct MeshComponents {
  std::vector<int> ofVertex;  // #V component ids
  int count = 0;
};

MeshComponents findMeshComponents(int vertexCount, std::span<const std::uint32_t> indices);

// Renumbers arbitrary per-vertex component ids to 0 .. count − 1 in order of first appearance.
MeshComponents compactComponents(std::span<const int> componentIds);

}  // namespace rigforge
