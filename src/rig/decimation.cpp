#include "rigforge/rig/decimation.hpp"

#include <meshoptimizer.h>

#include <algorithm>
#include <limits>
#include <queue>
#include <string>

#include "mesh_point_grid.hpp"

namespace rigforge {

Result<DecimatedMesh> decimateMesh(std::span<const Vec3> positions, std::span<const std::uint32_t> indices,
                                   const DecimationOptions& options) {
  if (indices.size() % 3 != 0) {
    return makeError(ErrorCode::kInvalidData,
                     "expected a multiple of 3 indices, found " + std::to_string(indices.size()), {},
                     "indices");
  }
  for (size_t i = 0; i < indices.size(); ++i) {
    if (indices[i] >= positions.size()) {
      return makeError(ErrorCode::kInvalidData,
                       "expected a vertex index below " + std::to_string(positions.size()) + ", found " +
                           std::to_string(indices[i]),
                       {}, "indices[" + std::to_string(i) + "]");
    }
  }
  DecimatedMesh result;
  if (indices.empty()) {
    return makeError(ErrorCode::kInvalidData, "expected at least one triangle, found none", {}, "indices");
  }
  std::vector<std::uint32_t> simplified(indices.size());
  const size_t target = std::min(indices.size(), size_t(std::max(1, options.targetTriangles)) * 3);
  float relativeError = 0.0f;
  simplified.resize(meshopt_simplify(simplified.data(), indices.data(), indices.size(), positions[0].data(),
                                     positions.size(), sizeof(Vec3), target, options.maxError, 0,
                                     &relativeError));
  result.error = relativeError * meshopt_simplifyScale(positions[0].data(), positions.size(), sizeof(Vec3));
  // Compact the kept vertices.
  constexpr std::uint32_t kUnset = std::numeric_limits<std::uint32_t>::max();
  std::vector<std::uint32_t> sourceToKept(positions.size(), kUnset);
  for (std::uint32_t& v : simplified) {
    if (sourceToKept[v] == kUnset) {
      sourceToKept[v] = std::uint32_t(result.positions.size());
      result.positions.push_back(positions[v]);
      result.decimatedToSource.push_back(v);
    }
    v = sourceToKept[v];
  }
  result.indices = std::move(simplified);
  if (result.positions.empty()) {
    return makeError(ErrorCode::kInvalidData, "expected a mesh the simplifier can keep, found nothing left",
                     {}, "indices");
  }
  // Multi-source Dijkstra from the kept vertices along the source edges (CSR adjacency).
  std::vector<std::uint32_t> start(positions.size() + 1, 0);
  for (std::uint32_t v : indices) start[v + 1] += 2;
  for (size_t v = 0; v < positions.size(); ++v) start[v + 1] += start[v];
  std::vector<std::uint32_t> neighbours(start.back());
  std::vector<std::uint32_t> fill(start.begin(), start.end() - 1);
  for (size_t t = 0; t + 2 < indices.size(); t += 3) {
    for (int c = 0; c < 3; ++c) {
      const std::uint32_t a = indices[t + c], b = indices[t + (c + 1) % 3], o = indices[t + (c + 2) % 3];
      neighbours[fill[a]++] = b;
      neighbours[fill[a]++] = o;
    }
  }
  std::vector<float> distance(positions.size(), std::numeric_limits<float>::infinity());
  result.sourceToDecimated.assign(positions.size(), kUnset);
  using Item = std::pair<float, std::uint32_t>;
  std::priority_queue<Item, std::vector<Item>, std::greater<>> queue;
  for (std::uint32_t d = 0; d < result.decimatedToSource.size(); ++d) {
    const std::uint32_t s = result.decimatedToSource[d];
    distance[s] = 0.0f;
    result.sourceToDecimated[s] = d;
    queue.push({0.0f, s});
  }
  while (!queue.empty()) {
    const auto [dist, v] = queue.top();
    queue.pop();
    if (dist > distance[v]) continue;
    for (std::uint32_t k = start[v]; k < start[v + 1]; ++k) {
      const std::uint32_t n = neighbours[k];
      const float candidate = dist + (positions[n] - positions[v]).norm();
      if (candidate < distance[n]) {
        distance[n] = candidate;
        result.sourceToDecimated[n] = result.sourceToDecimated[v];
        queue.push({candidate, n});
      }
    }
  }
  if (std::find(result.sourceToDecimated.begin(), result.sourceToDecimated.end(), kUnset) !=
      result.sourceToDecimated.end()) {
    const PointGrid grid(result.positions);
    for (size_t v = 0; v < positions.size(); ++v) {
      if (result.sourceToDecimated[v] == kUnset) {
        result.sourceToDecimated[v] = std::uint32_t(std::max(0, grid.nearest(positions[v])));
      }
    }
  }
  return result;
}

}  // namespace rigforge
