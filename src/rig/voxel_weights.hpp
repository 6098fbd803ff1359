#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include "bone_segments.hpp"
#include "rigforge/core/progress.hpp"
#include "rigforge/core/result.hpp"
#include "rigforge/rig/weights_options.hpp"
#include "voxel_grid.hpp"
#include "weights_table.hpp"

namespace rigforge {

// What geodesic voxel binding met on the way, for the report.
struct VoxelWeightsResult {
  int solidVoxels = 0;
  int unreachedVertices = 0;      // vertices no bone reaches through the voxels (their rows are left zero)
  std::vector<int> bonesOutside;  // bones that touch no solid voxel (seeded from the nearest solid voxel)
};

// Geodesic voxel binding (Dionne & de Lasa 2013): voxelizes the mesh, runs Dijkstra from every bone through
// the solid voxels (26-neighbourhood, Euclidean steps), and writes weight = (1 / ((1 − α) d + α d²))^exponent
// (d in voxels, at the vertex's cell) to `table` (#positions by #bones). `progress` hears "voxel weights"
// once the grid is built (0.1) and after each bone's shortest paths. Fails when the mesh cannot be voxelized
// (empty, or bad options) and with kCancelled when `progress` returns false (rows partly written).
Result<VoxelWeightsResult> computeVoxelWeights(std::span<const Vec3> positions,
                                               std::span<const std::uint32_t> indices, const BoneSet& bones,
                                               const VoxelOptions& options, WeightTable& table,
                                               const ProgressCallback& progress);

// Geodesic distances (metres) from the cells in `seeds` (with their start distances) through solid cells;
// unreachable cells get +infinity. `distance` is resized to the grid's cell count.
void voxelGeodesicDistances(const VoxelGrid& grid, std::span<const std::pair<int, float>> seeds,
                            std::vector<float>& distance);

}  // namespace rigforge
