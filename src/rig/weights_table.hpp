#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include "rigforge/core/mesh.hpp"

namespace rigforge {

// Dense per-vertex, per-bone weights: what every weights method writes before the influences are limited to
// 4 or 8 per vertex. Row-major #V by #bones; a row is one vertex's weights, in [0, 1], not yet normalized.
struct WeightTable {
  int vertexCount = 0;
  int boneCount = 0;
  std::vector<float> values;  // vertexCount × boneCount

  WeightTable() = default;
  WeightTable(int vertices, int bones)
      : vertexCount(vertices), boneCount(bones), values(static_cast<std::size_t>(vertices) * bones, 0.0f) {}

  float* row(int vertex) { return values.data() + static_cast<std::size_t>(vertex) * boneCount; }
  const float* row(int vertex) const { return values.data() + static_cast<std::size_t>(vertex) * boneCount; }
};

// True when the row has a finite, positive sum (the vertex has at least one usable weight).
bool rowUsable(const float* row, int boneCount);

// Neighbour averaging over the mesh edges of `indices` (3 × #triangles): each pass sets every row to
// (1 − strength) · row + strength · mean of its neighbours' rows. Rows of vertices in no triangle are kept.
void smoothWeightTable(WeightTable& table, std::span<const std::uint32_t> indices, int iterations,
                       float strength);

// Keeps at most `perVertex` (4 or 8) largest weights per vertex, drops weights below `pruneBelow` × the
// row's sum (never the largest), then sorts and normalizes each vertex (normalizeInfluences). Joint indices
// are `boneJoints[bone]` (skeleton joints). A row that is not usable binds its vertex fully to boneJoints[0];
// callers fill such rows first.
VertexInfluences toInfluences(const WeightTable& table, std::span<const int> boneJoints, int perVertex,
                              float pruneBelow);

}  // namespace rigforge
