#include "rigforge/rig/components.hpp"

#include <algorithm>
#include <numeric>

namespace rigforge {

namespace {

int findRoot(std::vector<int>& parent, int v) {
  while (parent[v] != v) {
    parent[v] = parent[parent[v]];
    v = parent[v];
  }
  return v;
}

}  // namespace

bool MeshComponents::isMain(int component) const {
  return std::binary_search(main.begin(), main.end(), component);
}

MeshComponents findComponents(std::span<const Vec3> positions, std::span<const std::uint32_t> indices,
                              float mainFraction) {
  const int vertexCount = static_cast<int>(positions.size());
  std::vector<int> parent(vertexCount), size(vertexCount, 1);
  std::iota(parent.begin(), parent.end(), 0);
  const auto unite = [&](int a, int b) {
    a = findRoot(parent, a);
    b = findRoot(parent, b);
    if (a == b) return;
    if (size[a] < size[b]) std::swap(a, b);
    parent[b] = a;
    size[a] += size[b];
  };
  const size_t triangleCount = indices.size() / 3;
  for (size_t t = 0; t < triangleCount; ++t) {
    unite(int(indices[3 * t]), int(indices[3 * t + 1]));
    unite(int(indices[3 * t]), int(indices[3 * t + 2]));
  }
  // Label roots of used vertices, then sort labels by area.
  std::vector<int> rootLabel(vertexCount, -1);
  std::vector<ComponentInfo> info;
  MeshComponents result;
  result.triangleComponent.resize(triangleCount);
  for (size_t t = 0; t < triangleCount; ++t) {
    const int root = findRoot(parent, int(indices[3 * t]));
    if (rootLabel[root] < 0) {
      rootLabel[root] = int(info.size());
      ComponentInfo fresh;
      fresh.boundsMin = positions[indices[3 * t]];
      fresh.boundsMax = fresh.boundsMin;
      info.push_back(fresh);
    }
    const int label = rootLabel[root];
    result.triangleComponent[t] = label;
    ComponentInfo& c = info[label];
    const Vec3& a = positions[indices[3 * t]];
    const Vec3& b = positions[indices[3 * t + 1]];
    const Vec3& d = positions[indices[3 * t + 2]];
    c.triangles += 1;
    c.area += 0.5f * (b - a).cross(d - a).norm();
    c.boundsMin = c.boundsMin.cwiseMin(a).cwiseMin(b).cwiseMin(d);
    c.boundsMax = c.boundsMax.cwiseMax(a).cwiseMax(b).cwiseMax(d);
  }
  std::vector<int> order(info.size());
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(), [&info](int a, int b) {
    return info[a].area > info[b].area ||
           (info[a].area == info[b].area && info[a].triangles > info[b].triangles);
  });
  std::vector<int> rank(info.size());
  for (size_t r = 0; r < order.size(); ++r) {
    rank[order[r]] = int(r);
    result.components.push_back(info[order[r]]);
  }
  for (int& c : result.triangleComponent) c = rank[c];
  result.vertexComponent.assign(vertexCount, -1);
  for (int v = 0; v < vertexCount; ++v) {
    const int label = rootLabel[findRoot(parent, v)];
    if (label >= 0) {
      result.vertexComponent[v] = rank[label];
      ++result.components[rank[label]].vertices;
    }
  }
  for (int c = 0; c < result.count(); ++c) {
    if (c == 0 || result.components[c].area >= mainFraction * result.components[0].area)
      result.main.push_back(c);
  }
  return result;
}

}  // namespace rigforge
