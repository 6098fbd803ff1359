#include "weights_table.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>

namespace rigforge {

bool rowUsable(const float* row, int boneCount) {
  float sum = 0.0f;
  for (int b = 0; b < boneCount; ++b) {
    if (!std::isfinite(row[b]) || row[b] < 0.0f) return false;
    sum += row[b];
  }
  return sum > 0.0f && std::isfinite(sum);
}

void smoothWeightTable(WeightTable& table, std::span<const std::uint32_t> indices, int iterations,
                       float strength) {
  if (iterations <= 0 || table.vertexCount == 0) return;
  // Unique undirected edges, as a CSR neighbour list, so shared edges do not count twice.
  std::vector<std::pair<std::uint32_t, std::uint32_t>> edges;
  edges.reserve(indices.size() * 2);
  for (std::size_t t = 0; t + 2 < indices.size(); t += 3) {
    for (int k = 0; k < 3; ++k) {
      const std::uint32_t a = indices[t + k], b = indices[t + (k + 1) % 3];
      if (a == b) continue;
      edges.emplace_back(a, b);
      edges.emplace_back(b, a);
    }
  }
  std::sort(edges.begin(), edges.end());
  edges.erase(std::unique(edges.begin(), edges.end()), edges.end());
  std::vector<int> begin(table.vertexCount + 1, 0);
  for (const auto& edge : edges) ++begin[edge.first + 1];
  std::partial_sum(begin.begin(), begin.end(), begin.begin());
  const int bones = table.boneCount;
  std::vector<float> next(table.values.size());
  std::vector<float> mean(bones);
  for (int pass = 0; pass < iterations; ++pass) {
    for (int v = 0; v < table.vertexCount; ++v) {
      const float* row = table.row(v);
      float* out = next.data() + static_cast<std::size_t>(v) * bones;
      const int count = begin[v + 1] - begin[v];
      if (count == 0) {
        std::copy(row, row + bones, out);
        continue;
      }
      std::fill(mean.begin(), mean.end(), 0.0f);
      for (int e = begin[v]; e < begin[v + 1]; ++e) {
        const float* neighbour = table.row(static_cast<int>(edges[e].second));
        for (int b = 0; b < bones; ++b) mean[b] += neighbour[b];
      }
      for (int b = 0; b < bones; ++b) out[b] = (1.0f - strength) * row[b] + strength * mean[b] / count;
    }
    std::swap(table.values, next);
  }
}

VertexInfluences toInfluences(const WeightTable& table, std::span<const int> boneJoints, int perVertex,
                              float pruneBelow) {
  VertexInfluences influences;
  influences.perVertex = perVertex;
  influences.joints.assign(static_cast<std::size_t>(table.vertexCount) * perVertex, 0);
  influences.weights.assign(static_cast<std::size_t>(table.vertexCount) * perVertex, 0.0f);
  std::vector<int> order(table.boneCount);
  for (int v = 0; v < table.vertexCount; ++v) {
    const float* row = table.row(v);
    std::uint16_t* joints = influences.joints.data() + static_cast<std::size_t>(v) * perVertex;
    float* weights = influences.weights.data() + static_cast<std::size_t>(v) * perVertex;
    if (!rowUsable(row, table.boneCount) || boneJoints.empty()) {
      joints[0] = boneJoints.empty() ? 0 : static_cast<std::uint16_t>(boneJoints[0]);
      weights[0] = 1.0f;
      continue;
    }
    std::iota(order.begin(), order.end(), 0);
    const int kept = std::min(perVertex, table.boneCount);
    std::partial_sort(order.begin(), order.begin() + kept, order.end(),
                      [&](int a, int b) { return row[a] > row[b] || (row[a] == row[b] && a < b); });
    float sum = 0.0f;
    for (int b = 0; b < table.boneCount; ++b) sum += row[b];
    for (int k = 0; k < kept; ++k) {
      const float weight = row[order[k]];
      if (k > 0 && !(weight > pruneBelow * sum)) break;
      joints[k] = static_cast<std::uint16_t>(boneJoints[order[k]]);
      weights[k] = weight;
    }
    normalizeInfluences(joints, weights, perVertex);
  }
  return influences;
}

}  // namespace rigforge
