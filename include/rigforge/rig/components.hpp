#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include "rigforge/core/math.hpp"

namespace rigforge {

// One connected piece of a triangle mesh (triangles linked through shared vertices).
struct ComponentInfo {
  int triangles = 0;
  int vertices = 0;
  float area = 0.0f;              // surface area, input units squared
  Vec3 boundsMin = Vec3::Zero();  // bounding box, input units
  Vec3 boundsMax = Vec3::Zero();
};

// The connected components of a welded mesh, largest area first, and which of them make up the body: the
// largest and every other one with at least a given fraction of its area (detached head, hands or clothes
// of a game model), as opposed to loose scan debris.
struct MeshComponents {
  std::vector<int> vertexComponent;       // #V component of each vertex, -1 for a vertex used by no triangle
  std::vector<int> triangleComponent;     // #T component of each triangle
  std::vector<ComponentInfo> components;  // sorted by decreasing area (component 0 is the largest)
  std::vector<int> main;                  // indices of the body components, ascending

  int count() const { return static_cast<int>(components.size()); }
  bool isMain(int component) const;
};

// Union-find over the triangles' vertices (path halving, union by size): near-linear time. `indices` must be
// in range (3 per triangle). `mainFraction` is the share of the largest component's area another component
// needs to count as body.
MeshComponents findComponents(std::span<const Vec3> positions, std::span<const std::uint32_t> indices,
                              float mainFraction = 0.05f);

}  // namespace rigforge
