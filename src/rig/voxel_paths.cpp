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
    int step;  // the same as a change of cell index
    float length;
  };
  const int sx = grid.dims.x(), sy = grid.dims.y(), sz = grid.dims.z(), sxy = sx * sy;
  std::vector<Neighbour> neighbours;
  for (int z = -1; z <= 1; ++z) {
    for (int y = -1; y <= 1; ++y) {
      for (int x = -1; x <= 1; ++x) {
        if (x == 0 && y == 0 && z == 0) continue;
        neighbours.push_back(
            {{x, y, z}, x + sx * y + sxy * z, grid.voxelSize * std::sqrt(float(x * x + y * y + z * z))});
      }
    }
  }
  const auto weight = [&](int cell) { return cellWeight.empty() ? 1.0f : cellWeight[cell]; };
  using Entry = std::pair<float, int>;
  std::vector<Entry> storage;
  storage.reserve(static_cast<size_t>(cells) / 4);
  std::priority_queue<Entry, std::vector<Entry>, std::greater<Entry>> queue(std::greater<Entry>{},
                                                                            std::move(storage));
  result.distance[source] = 0.0f;
  queue.push({0.0f, source});
  const auto relax = [&](int cell, float cost, int next, float length) {
    if (!field.inMain(next)) return;
    const float candidate = cost + length * 0.5f * (weight(cell) + weight(next));
    if (candidate < result.distance[next] && candidate <= maxCost) {
      result.distance[next] = candidate;
      result.parent[next] = cell;
      queue.push({candidate, next});
    }
  };
  while (!queue.empty()) {
    const auto [cost, cell] = queue.top();
    queue.pop();
    if (cost > result.distance[cell]) continue;
    const int x = cell % sx, y = (cell / sx) % sy, z = cell / sxy;
    if (x > 0 && y > 0 && z > 0 && x + 1 < sx && y + 1 < sy && z + 1 < sz) {
      // Inside the grid's border every neighbour exists: no bounds to check.
      for (const Neighbour& n : neighbours) relax(cell, cost, cell + n.step, n.length);
      continue;
    }
    for (const Neighbour& n : neighbours) {
      const int nx = x + n.offset[0], ny = y + n.offset[1], nz = z + n.offset[2];
      if (nx >= 0 && ny >= 0 && nz >= 0 && nx < sx && ny < sy && nz < sz)
        relax(cell, cost, cell + n.step, n.length);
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
