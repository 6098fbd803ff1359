#include "voxel_paths.hpp"

#include <cmath>
#include <limits>
#include <queue>

namespace rigforge {

VoxelDistances voxelShortestPaths(const SolidField& field, int source, std::span<const float> cellWeight,
                                  float maxCost) {
  const VoxelGrid& grid = field.grid;
  const int cells = grid.cellCount();
  VoxelDistances result;
  result.distance.assign(cells, std::numeric_limits<float>::infinity());
  result.parent.assign(cells, -1);
  if (source < 0 || source >= cells || !field.inMain(source)) return result;

  struct Neighbour {
    int offset[3];
    float length;
  };
  std::vector<Neighbour> neighbours;
  for (int z = -1; z <= 1; ++z) {
    for (int y = -1; y <= 1; ++y) {
      for (int x = -1; x <= 1; ++x) {
        if (x == 0 && y == 0 && z == 0) continue;
        neighbours.push_back({{x, y, z}, grid.voxelSize * std::sqrt(float(x * x + y * y + z * z))});
      }
    }
  }
  const auto weight = [&](int cell) { return cellWeight.empty() ? 1.0f : cellWeight[cell]; };
  using Entry = std::pair<float, int>;
  std::priority_queue<Entry, std::vector<Entry>, std::greater<Entry>> queue;
  result.distance[source] = 0.0f;
  queue.push({0.0f, source});
  const int sx = grid.dims.x(), sxy = grid.dims.x() * grid.dims.y();
  while (!queue.empty()) {
    const auto [cost, cell] = queue.top();
    queue.pop();
    if (cost > result.distance[cell]) continue;
    const int x = cell % sx, y = (cell / sx) % grid.dims.y(), z = cell / sxy;
    for (const Neighbour& n : neighbours) {
      const int nx = x + n.offset[0], ny = y + n.offset[1], nz = z + n.offset[2];
      if (nx < 0 || ny < 0 || nz < 0 || nx >= grid.dims.x() || ny >= grid.dims.y() || nz >= grid.dims.z())
        continue;
      const int next = nx + sx * ny + sxy * nz;
      if (!field.inMain(next)) continue;
      const float candidate = cost + n.length * 0.5f * (weight(cell) + weight(next));
      if (candidate < result.distance[next] && candidate <= maxCost) {
        result.distance[next] = candidate;
        result.parent[next] = cell;
        queue.push({candidate, next});
      }
    }
  }
  return result;
}

std::vector<int> tracePath(const VoxelDistances& distances, int cell) {
  std::vector<int> path;
  if (cell < 0 || cell >= static_cast<int>(distances.distance.size()) ||
      !std::isfinite(distances.distance[cell])) {
    return path;
  }
  for (int at = cell; at >= 0; at = distances.parent[at]) path.push_back(at);
  return path;
}

}  // namespace rigforge
