#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include "rigforge/core/math.hpp"
#include "rigforge/core/result.hpp"

namespace rigforge {

struct DecimationOptions {
  int targetTriangles = 100000;  // triangle count to aim for
  float maxError = 0.01f;        // largest allowed deviation, as a fraction of the mesh's extent
};

// A simplified copy of a mesh for analysis, and the maps that carry results between the two: the decimated
// mesh keeps a subset of the source vertices, and every source vertex is assigned the decimated vertex
// nearest along the source mesh's edges (geodesically, so a result never jumps between touching parts), or
// the nearest in space when its whole piece was simplified away.
struct DecimatedMesh {
  std::vector<Vec3> positions;                   // #D kept vertices, same space as the source
  std::vector<std::uint32_t> indices;            // 3 × #triangles into `positions`
  std::vector<std::uint32_t> decimatedToSource;  // #D source index of each kept vertex
  std::vector<std::uint32_t> sourceToDecimated;  // #source nearest decimated vertex of every source vertex
  float error = 0.0f;                            // deviation reported by the simplifier, source units
};

// Simplifies with meshoptimizer's edge-collapse simplifier (meshopt_simplify) and builds the transfer map by
// a multi-source Dijkstra over the source edges. Errors: indices out of range or not a multiple of 3.
Result<DecimatedMesh> decimateMesh(std::span<const Vec3> positions, std::span<const std::uint32_t> indices,
                                   const DecimationOptions& options = {});

// Copies per-decimated-vertex values to every source vertex.
template <typename T>
std::vector<T> transferToSource(const DecimatedMesh& mesh, std::span<const T> decimated) {
  std::vector<T> source;
  source.reserve(mesh.sourceToDecimated.size());
  for (std::uint32_t d : mesh.sourceToDecimated) source.push_back(decimated[d]);
  return source;
}

}  // namespace rigforge
