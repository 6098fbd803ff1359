#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include "rigforge/core/math.hpp"

namespace rigforge {

// A bounding-volume hierarchy over a triangle mesh that answers one question fast: does a straight segment
// cross the surface? Bone heat and nearest-bone weights use it to decide whether a bone is visible from a
// vertex (the segment from the vertex to the nearest point of the bone stays inside the body). Built once per
// mesh (median split on triangle centroids, leaves of up to 4 triangles); queries are read-only and can run
// from several threads.
class TriangleBvh {
 public:
  // `positions` (#V, metres) and `indices` (3 × #triangles) are copied into the hierarchy.
  TriangleBvh(std::span<const Vec3> positions, std::span<const std::uint32_t> indices);

  // True when the segment from + t·(to − from), t in [tMin, 1 − tMin], crosses a triangle that does not use
  // the vertex `ignoreVertex` (pass UINT32_MAX to test every triangle). Degenerate triangles never block.
  bool segmentBlocked(const Vec3& from, const Vec3& to, std::uint32_t ignoreVertex, float tMin) const;

  int triangleCount() const { return static_cast<int>(triangles_.size()); }

 private:
  struct Node {
    Vec3 lower;
    Vec3 upper;
    int first = 0;  // leaf: first entry of triangles_; inner: index of the left child (right = first + 1)
    int count = 0;  // leaf: number of triangles; 0 for an inner node
  };
  struct Triangle {
    Vec3 a, edge1, edge2;
    std::uint32_t vertex[3];
  };

  void build(int node, int begin, int end, std::vector<int>& order, const std::vector<Vec3>& centroids,
             int depth);

  std::vector<Node> nodes_;
  std::vector<Triangle> triangles_;
};

}  // namespace rigforge
