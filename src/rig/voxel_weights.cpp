#include "voxel_weights.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <queue>

namespace rigforge {

namespace {

// Seeds of one bone: the solid cells its segments pass through, each with its centre's distance to the bone;
// when the bone touches no solid cell, the solid cell nearest to it. `outside` reports the second case.
std::vector<std::pair<int, float>> boneSeeds(const VoxelGrid& grid, const BoneSet& bones, int bone,
                                             bool& outside) {
  std::vector<std::pair<int, float>> seeds;
  const auto bestDistance = [&](const Vec3& point) {
    float best = std::numeric_limits<float>::infinity();
    for (int s = bones.segmentBegin[bone]; s < bones.segmentBegin[bone + 1]; ++s) {
      best = std::min(best, distanceToSegment(point, bones.segments[s].start, bones.segments[s].end));
    }
    return best;
  };
  for (int s = bones.segmentBegin[bone]; s < bones.segmentBegin[bone + 1]; ++s) {
    const BoneSegment& segment = bones.segments[s];
    const float length = (segment.end - segment.start).norm();
    const int steps = std::max(1, static_cast<int>(std::ceil(2.0f * length / grid.voxelSize)));
    for (int k = 0; k <= steps; ++k) {
      const Vec3 point = segment.start + (segment.end - segment.start) * (static_cast<float>(k) / steps);
      const Eigen::Vector3i c = grid.cellOf(point);
      const int cell = grid.index(c.x(), c.y(), c.z());
      if (grid.solid(cell)) seeds.emplace_back(cell, bestDistance(grid.centre(c.x(), c.y(), c.z())));
    }
  }
  outside = seeds.empty();
  if (!outside) return seeds;
  int nearest = -1;
  float nearestDistance = std::numeric_limits<float>::infinity();
  for (int z = 0; z < grid.dims.z(); ++z) {
    for (int y = 0; y < grid.dims.y(); ++y) {
      for (int x = 0; x < grid.dims.x(); ++x) {
        const int cell = grid.index(x, y, z);
        if (!grid.solid(cell)) continue;
        const float d = bestDistance(grid.centre(x, y, z));
        if (d < nearestDistance) {
          nearestDistance = d;
          nearest = cell;
        }
      }
    }
  }
  if (nearest >= 0) seeds.emplace_back(nearest, nearestDistance);
  return seeds;
}

}  // namespace

void voxelGeodesicDistances(const VoxelGrid& grid, std::span<const std::pair<int, float>> seeds,
                            std::vector<float>& distance) {
  distance.assign(grid.cellCount(), std::numeric_limits<float>::infinity());
  struct Step {
    int dx, dy, dz;
    float length;
  };
  std::vector<Step> steps;
  for (int dz = -1; dz <= 1; ++dz) {
    for (int dy = -1; dy <= 1; ++dy) {
      for (int dx = -1; dx <= 1; ++dx) {
        if (dx == 0 && dy == 0 && dz == 0) continue;
        steps.push_back(
            {dx, dy, dz, grid.voxelSize * std::sqrt(static_cast<float>(dx * dx + dy * dy + dz * dz))});
      }
    }
  }
  using Entry = std::pair<float, int>;
  std::priority_queue<Entry, std::vector<Entry>, std::greater<Entry>> queue;
  for (const auto& [cell, start] : seeds) {
    if (cell < 0 || cell >= grid.cellCount() || !grid.solid(cell)) continue;
    if (start < distance[cell]) {
      distance[cell] = start;
      queue.emplace(start, cell);
    }
  }
  const int nx = grid.dims.x(), ny = grid.dims.y(), nz = grid.dims.z();
  while (!queue.empty()) {
    const auto [d, cell] = queue.top();
    queue.pop();
    if (d > distance[cell]) continue;
    const int x = cell % nx;
    const int y = (cell / nx) % ny;
    const int z = cell / (nx * ny);
    for (const Step& step : steps) {
      const int ax = x + step.dx, ay = y + step.dy, az = z + step.dz;
      if (ax < 0 || ay < 0 || az < 0 || ax >= nx || ay >= ny || az >= nz) continue;
      const int next = grid.index(ax, ay, az);
      if (!grid.solid(next)) continue;
      const float candidate = d + step.length;
      if (candidate < distance[next]) {
        distance[next] = candidate;
        queue.emplace(candidate, next);
      }
    }
  }
}

Result<VoxelWeightsResult> computeVoxelWeights(std::span<const Vec3> positions,
                                               std::span<const std::uint32_t> indices, const BoneSet& bones,
                                               const VoxelOptions& options, WeightTable& table,
                                               const ProgressCallback& progress) {
  if (!(options.alpha >= 0.0f && options.alpha <= 1.0f) || !(options.exponent > 0.0f)) {
    return makeError(ErrorCode::kUsage,
                     "voxel falloff: expected alpha in [0, 1] and exponent > 0, found alpha " +
                         std::to_string(options.alpha) + ", exponent " + std::to_string(options.exponent));
  }
  Result<VoxelGrid> voxelized = voxelizeSolid(positions, indices, options.resolution, options.closingRadius);
  if (!voxelized) return voxelized.error();
  const VoxelGrid& grid = *voxelized;
  VoxelWeightsResult result;
  result.solidVoxels = static_cast<int>(std::count_if(
      grid.cells.begin(), grid.cells.end(), [](std::uint8_t c) { return c != VoxelGrid::kOutside; }));
  std::vector<int> vertexCell(positions.size());
  for (std::size_t v = 0; v < positions.size(); ++v) {
    const Eigen::Vector3i c = grid.cellOf(positions[v]);
    vertexCell[v] = grid.index(c.x(), c.y(), c.z());
  }
  std::vector<float> distance;
  for (int bone = 0; bone < bones.boneCount(); ++bone) {
    const float done = 0.1f + 0.9f * static_cast<float>(bone) / static_cast<float>(bones.boneCount());
    if (!reportProgress(progress, done, "voxel weights")) return cancelledError("voxel weights");
    bool outside = false;
    const std::vector<std::pair<int, float>> seeds = boneSeeds(grid, bones, bone, outside);
    if (outside) result.bonesOutside.push_back(bone);
    voxelGeodesicDistances(grid, seeds, distance);
    for (std::size_t v = 0; v < positions.size(); ++v) {
      const float d = distance[vertexCell[v]];
      float weight = 0.0f;
      if (std::isfinite(d)) {
        const float inVoxels = std::max(d / grid.voxelSize, 0.5f);
        const float falloff = (1.0f - options.alpha) * inVoxels + options.alpha * inVoxels * inVoxels;
        weight = std::pow(1.0f / falloff, options.exponent);
      }
      table.row(static_cast<int>(v))[bone] = weight;
    }
  }
  for (std::size_t v = 0; v < positions.size(); ++v) {
    if (!rowUsable(table.row(static_cast<int>(v)), table.boneCount)) ++result.unreachedVertices;
  }
  if (!reportProgress(progress, 1.0f, "voxel weights")) return cancelledError("voxel weights");
  return result;
}

}  // namespace rigforge
