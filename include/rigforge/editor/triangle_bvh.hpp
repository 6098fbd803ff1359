#pragma once

#include <cstdint>
#include <limits>
#include <span>
#include <vector>

#include "rigforge/core/math.hpp"
#include "rigforge/core/result.hpp"
#include "rigforge/editor/orbit_camera.hpp"

namespace rigforge::editor {

// The triangle a pick ray met first and where on it. The hit point is (1 − u − v)·a + u·b + v·c for the
// triangle's corners a, b, c in index order.
struct TrianglePick {
  int triangle = -1;  // index of the triangle (indices / 3), -1 for none
  float distance = std::numeric_limits<float>::infinity();  // along the ray from its origin, metres
  float u = 0.0f;                                           // barycentric weight of the second corner
  float v = 0.0f;                                           // barycentric weight of the third corner
  bool hit() const { return triangle >= 0; }
};

// A bounding volume hierarchy over a triangle mesh, so that the viewport picks the triangle under the mouse
// on meshes of a million triangles at interactive rates. Built once per topology with a binned surface area
// heuristic into a flat node array (leaves of at most a few triangles); a skinned mesh whose vertices moved
// is `refit` each frame, which only recomputes the boxes. It keeps its own copy of the vertex positions.
class TriangleBvh {
 public:
  // An empty hierarchy: every pick misses.
  TriangleBvh() = default;

  // Builds over `positions` (model space, metres) and `indices` (three per triangle; a trailing partial
  // triangle is ignored). Fails naming the first triangle with an index past the positions, or the first
  // vertex that is not finite. Degenerate triangles are kept and never hit.
  static Result<TriangleBvh> build(std::span<const Vec3> positions, std::span<const std::uint32_t> indices);

  // Takes new positions of the same vertices (a skinned or deformed mesh: the same topology) and updates
  // the boxes; the tree's shape stays. Fails, changing nothing, when the vertex count differs from the build.
  Status refit(std::span<const Vec3> positions);

  // The nearest triangle the ray meets in front of its origin (either side of the triangle), or no hit.
  TrianglePick pick(const Ray& ray) const;

  int triangleCount() const { return static_cast<int>(order_.size()); }
  int nodeCount() const { return static_cast<int>(nodes_.size()); }

 private:
  // One box of the tree, 32 bytes. Inner nodes have their two children next to each other.
  struct Node {
    Vec3 lower = Vec3::Zero();  // model space, metres
    std::uint32_t first =
        0;  // leaf: first slot in `order_`; inner: index of the left child (right = first + 1)
    Vec3 upper = Vec3::Zero();  // model space, metres
    std::uint32_t count = 0;    // triangles in the leaf, 0 for an inner node
  };

  void refitBoxes();

  std::vector<Node> nodes_;             // the root first; children always after their parent
  std::vector<std::uint32_t> order_;    // triangle index of each leaf slot
  std::vector<std::uint32_t> corners_;  // three vertex indices per leaf slot
  std::vector<Vec3> positions_;         // model space, metres
};

// The plain loop over every triangle: the same answer as `TriangleBvh::pick` without a hierarchy, for a
// handful of triangles and as the reference the hierarchy is checked and measured against. Indices past
// the positions are skipped.
TrianglePick pickTriangles(const Ray& ray, std::span<const Vec3> positions,
                           std::span<const std::uint32_t> indices);

// The vertex (an index into `positions`) of the picked triangle's corner nearest to the hit point, for
// picking a vertex or inspecting its weights; -1 when nothing was hit or the triangle is not in `indices`.
int nearestVertexOfTriangle(std::span<const Vec3> positions, std::span<const std::uint32_t> indices,
                            const TrianglePick& pick);

}  // namespace rigforge::editor
