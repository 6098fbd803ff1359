#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include "rigforge/core/math.hpp"
#include "rigforge/core/result.hpp"

namespace rigforge {

// How close two vertices must be to become one.
struct WeldOptions {
  float relativeTolerance = 1e-5f;  // distance limit as a fraction of the bounding-box diagonal
};

// The correspondence between an original vertex list and its welded version: every original vertex maps to
// one welded vertex, and every welded vertex names one original vertex it came from (the first one). Results
// computed on the welded mesh go back to every original vertex (UV seams, split normals) through
// `originalToWelded`.
struct WeldMap {
  std::vector<std::uint32_t> originalToWelded;  // #original entries, indices into the welded vertices
  std::vector<std::uint32_t> weldedToOriginal;  // #welded entries, a representative original vertex

  int originalCount() const { return static_cast<int>(originalToWelded.size()); }
  int weldedCount() const { return static_cast<int>(weldedToOriginal.size()); }
};

// Welded vertex positions and the map back to the originals.
struct WeldResult {
  std::vector<Vec3> positions;  // #welded, the representative's position, same space as the input
  WeldMap map;
  float tolerance = 0.0f;  // the absolute distance limit used, input units
};

// Merges vertices closer than the tolerance by spatial hashing (cells of the tolerance's size, the 27 cells
// around each vertex searched): expected linear time. A vertex joins the first earlier representative within
// reach, so the result does not depend on hash order. Errors: a non-finite position (named by index).
Result<WeldResult> weldVertices(std::span<const Vec3> positions, const WeldOptions& options = {});

// Copies per-welded-vertex values to every original vertex.
template <typename T>
std::vector<T> transferToOriginal(const WeldMap& map, std::span<const T> welded) {
  std::vector<T> original;
  original.reserve(map.originalToWelded.size());
  for (std::uint32_t w : map.originalToWelded) original.push_back(welded[w]);
  return original;
}

}  // namespace rigforge
