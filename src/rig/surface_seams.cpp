#include "surface_seams.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <map>
#include <queue>
#include <vector>

namespace rigforge {
namespace {

constexpr int kSeamMaxSubdivisions = 64;  // samples along a triangle's edge at most
constexpr int kSeamInwardLayers = 3;      // voxels: sampled ranges spread this far into the solid

// Vertex ids with exactly coincident positions merged (an unwelded mesh's seams must not split the surface).
std::vector<int> seamMergedVertexIds(std::span<const Vec3> positions) {
  std::map<std::array<float, 3>, int> first;
  std::vector<int> id(positions.size());
  for (size_t v = 0; v < positions.size(); ++v) {
    const std::array<float, 3> key{positions[v].x(), positions[v].y(), positions[v].z()};
    id[v] = first.emplace(key, static_cast<int>(v)).first->second;
  }
  return id;
}

// Geodesic distance along the mesh's edges from vertex `source`, per vertex (infinity where not reached).
std::vector<float> seamSurfaceDistances(std::span<const Vec3> positions,
                                        std::span<const std::uint32_t> indices,
                                        const std::vector<int>& merged, int source) {
  const int count = static_cast<int>(positions.size());
  std::vector<std::vector<std::pair<int, float>>> edges(count);
  for (size_t t = 0; t + 2 < indices.size(); t += 3) {
    for (int k = 0; k < 3; ++k) {
      const int a = merged[indices[t + k]], b = merged[indices[t + (k + 1) % 3]];
      if (a == b) continue;
      const float length = (positions[a] - positions[b]).norm();
      edges[a].push_back({b, length});
      edges[b].push_back({a, length});
    }
  }
  std::vector<float> distance(count, std::numeric_limits<float>::infinity());
  using Item = std::pair<float, int>;
  std::priority_queue<Item, std::vector<Item>, std::greater<Item>> queue;
  distance[merged[source]] = 0.0f;
  queue.push({0.0f, merged[source]});
  while (!queue.empty()) {
    const auto [d, v] = queue.top();
    queue.pop();
    if (d > distance[v]) continue;
    for (const auto& [next, length] : edges[v]) {
      if (d + length < distance[next]) {
        distance[next] = d + length;
        queue.push({distance[next], next});
      }
    }
  }
  for (int v = 0; v < count; ++v) distance[v] = distance[merged[v]];
  return distance;
}

}  // namespace

SeamCut cutSurfaceSeams(const SolidField& field, std::span<const Vec3> positions,
                        std::span<const std::uint32_t> indices, float jump) {
  const VoxelGrid& grid = field.grid;
  const auto cellIndex = [&](const Vec3& p) {
    const Eigen::Vector3i c = grid.cellOf(p);
    return grid.index(c.x(), c.y(), c.z());
  };
  int source = -1;
  for (size_t v = 0; v < positions.size(); ++v) {
    const Eigen::Vector3i c = grid.cellOf(positions[v]);
    bool nearMain = false;
    for (int oz = -1; oz <= 1 && !nearMain; ++oz)
      for (int oy = -1; oy <= 1 && !nearMain; ++oy)
        for (int ox = -1; ox <= 1 && !nearMain; ++ox) {
          const Eigen::Vector3i n = c + Eigen::Vector3i(ox, oy, oz);
          if ((n.array() < 0).any() || (n.array() >= grid.dims.array()).any()) continue;
          nearMain = field.inMain(grid.index(n.x(), n.y(), n.z()));
        }
    if (nearMain && (source < 0 || positions[v].y() < positions[source].y())) source = static_cast<int>(v);
  }
  SeamCut cut{field, 0};
  if (source < 0) return cut;
  const std::vector<float> geodesic =
      seamSurfaceDistances(positions, indices, seamMergedVertexIds(positions), source);

  // The range of surface distances sampled in each cell.
  const int cells = grid.cellCount();
  std::vector<float> low(cells, std::numeric_limits<float>::infinity());
  std::vector<float> high(cells, -std::numeric_limits<float>::infinity());
  const float spacing = 0.5f * grid.voxelSize;
  for (size_t t = 0; t + 2 < indices.size(); t += 3) {
    const Vec3 &a = positions[indices[t]], &b = positions[indices[t + 1]], &c = positions[indices[t + 2]];
    const float ga = geodesic[indices[t]], gb = geodesic[indices[t + 1]], gc = geodesic[indices[t + 2]];
    if (!std::isfinite(ga) || !std::isfinite(gb) || !std::isfinite(gc)) continue;
    const float longest = std::max({(a - b).norm(), (b - c).norm(), (c - a).norm()});
    const int n = std::clamp(static_cast<int>(std::ceil(longest / spacing)), 1, kSeamMaxSubdivisions);
    for (int i = 0; i <= n; ++i) {
      for (int j = 0; i + j <= n; ++j) {
        const float u = float(i) / float(n), w = float(j) / float(n), r = 1.0f - u - w;
        const int cell = cellIndex(r * a + u * b + w * c);
        const float g = r * ga + u * gb + w * gc;
        low[cell] = std::min(low[cell], g);
        high[cell] = std::max(high[cell], g);
      }
    }
  }
  // Cells without samples (inside two surfaces that pass through each other) take the union of their
  // neighbours' ranges, layer by layer inwards.
  const Eigen::Vector3i& dims = grid.dims;
  std::vector<int> layer(cells, -1);
  std::queue<int> frontier;
  for (int cell = 0; cell < cells; ++cell) {
    if (grid.solid(cell) && low[cell] <= high[cell]) {
      layer[cell] = 0;
      frontier.push(cell);
    }
  }
  while (!frontier.empty()) {
    const int cell = frontier.front();
    frontier.pop();
    if (layer[cell] >= kSeamInwardLayers) continue;
    const int x = cell % dims.x(), y = (cell / dims.x()) % dims.y(), z = cell / (dims.x() * dims.y());
    for (int oz = std::max(0, z - 1); oz <= std::min(dims.z() - 1, z + 1); ++oz)
      for (int oy = std::max(0, y - 1); oy <= std::min(dims.y() - 1, y + 1); ++oy)
        for (int ox = std::max(0, x - 1); ox <= std::min(dims.x() - 1, x + 1); ++ox) {
          const int next = grid.index(ox, oy, oz);
          if (!grid.solid(next)) continue;
          if (layer[next] < 0) {
            layer[next] = layer[cell] + 1;
            frontier.push(next);
          }
          if (layer[next] == layer[cell] + 1) {
            low[next] = std::min(low[next], low[cell]);
            high[next] = std::max(high[next], high[cell]);
          }
        }
  }
  for (int z = 0; z < dims.z(); ++z) {
    for (int y = 0; y < dims.y(); ++y) {
      for (int x = 0; x < dims.x(); ++x) {
        const int cell = grid.index(x, y, z);
        if (!grid.solid(cell)) continue;
        float lo = std::numeric_limits<float>::infinity(), hi = -lo;
        for (int oz = std::max(0, z - 1); oz <= std::min(dims.z() - 1, z + 1); ++oz)
          for (int oy = std::max(0, y - 1); oy <= std::min(dims.y() - 1, y + 1); ++oy)
            for (int ox = std::max(0, x - 1); ox <= std::min(dims.x() - 1, x + 1); ++ox) {
              const int other = grid.index(ox, oy, oz);
              lo = std::min(lo, low[other]);
              hi = std::max(hi, high[other]);
            }
        if (hi - lo > jump) {
          cut.field.grid.cells[cell] = VoxelGrid::kOutside;
          ++cut.cutCells;
        }
      }
    }
  }
  if (cut.cutCells > 0) cut.field = solidFieldOf(std::move(cut.field.grid));
  return cut;
}

}  // namespace rigforge
