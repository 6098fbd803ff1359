#pragma once

#include <cstdint>
#include <span>
#include <vector>

namespace rigforge {

// Connected components of a triangle mesh by shared vertex indices (union-find), the weights' plain form:
// per vertex a component id in 0 .. count − 1, numbered in order of each component's lowest vertex. A vertex
// in no triangle is a component of its own. Used when the caller does not give components (mesh
// preparation's MeshComponents, sorted by area with the body marked, is the richer form).
struct VertexComponents {
  std::vector<int> ofVertex;  // #V component ids
  int count = 0;
};

VertexComponents findVertexComponents(int vertexCount, std::span<const std::uint32_t> indices);

// Renumbers arbitrary per-vertex component ids to 0 .. count − 1 in order of first appearance.
VertexComponents compactComponents(std::span<const int> componentIds);

}  // namespace rigforge
