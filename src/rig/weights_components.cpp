#include "weights_components.hpp"

#include <map>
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

VertexComponents findVertexComponents(int vertexCount, std::span<const std::uint32_t> indices) {
  std::vector<int> parent(vertexCount);
  std::iota(parent.begin(), parent.end(), 0);
  for (std::size_t t = 0; t + 2 < indices.size(); t += 3) {
    for (int k = 1; k < 3; ++k) {
      const int a = findRoot(parent, static_cast<int>(indices[t]));
      const int b = findRoot(parent, static_cast<int>(indices[t + k]));
      // The smaller index becomes the root, so a component is named by its lowest vertex.
      if (a < b) {
        parent[b] = a;
      } else if (b < a) {
        parent[a] = b;
      }
    }
  }
  VertexComponents components;
  components.ofVertex.assign(vertexCount, -1);
  std::vector<int> idOfRoot(vertexCount, -1);
  for (int v = 0; v < vertexCount; ++v) {
    const int root = findRoot(parent, v);
    if (idOfRoot[root] < 0) idOfRoot[root] = components.count++;
    components.ofVertex[v] = idOfRoot[root];
  }
  return components;
}

VertexComponents compactComponents(std::span<const int> componentIds) {
  VertexComponents components;
  components.ofVertex.resize(componentIds.size());
  std::map<int, int> remap;
  for (std::size_t v = 0; v < componentIds.size(); ++v) {
    const auto [it, inserted] = remap.emplace(componentIds[v], components.count);
    if (inserted) ++components.count;
    components.ofVertex[v] = it->second;
  }
  return components;
}

}  // namespace rigforge
