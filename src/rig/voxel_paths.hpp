#pragma once

#include <span>
#include <vector>

#include "solid_field.hpp"

namespace rigforge {

// Shortest paths through the main component of a solid field from one source cell (Dijkstra over the 26
// neighbours). A step costs its length in metres times the mean of the two cells' weights, so unit weights
// give geodesic distances inside the body and weights that fall with depth give paths along the medial axis.
struct VoxelDistances {
  std::vector<float> distance;  // per cell, path cost from the source (infinity where not reached)
  std::vector<int> parent;      // per cell, previous cell on the shortest path, -1 at the source or unreached
};

// Paths from `source` (a cell of the main component). `cellWeight` holds one positive weight per cell, or is
// empty for unit weights; cells whose cost would exceed `maxCost` are not expanded.
VoxelDistances voxelShortestPaths(const SolidField& field, int source, std::span<const float> cellWeight = {},
                                  float maxCost = std::numeric_limits<float>::infinity());

// The cells from `cell` back to the source, `cell` first; empty when it was not reached.
std::vector<int> tracePath(const VoxelDistances& distances, int cell);

}  // namespace rigforge
