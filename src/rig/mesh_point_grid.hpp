#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include "rigforge/core/math.hpp"

namespace rigforge {

// A uniform grid over a point set for nearest-point queries (mirror tests, transfer of per-vertex results
// between meshes). Cells are sized so that each holds a few points on average; a query searches rings of
// cells outwards until no closer point can exist. The grid keeps a copy of the points.
class PointGrid {
 public:
  // Builds the grid over `points` (any space; the same space is used by queries).
  explicit PointGrid(std::span<const Vec3> points);

  // Index of the point nearest to `query` (ties: the lower index), or -1 for an empty grid. `distance`, if
  // given, receives the distance in the points' units.
  int nearest(const Vec3& query, float* distance = nullptr) const;

 private:
  std::vector<Vec3> points_;
  Vec3 origin_ = Vec3::Zero();
  float cellSize_ = 1.0f;
  int nx_ = 1, ny_ = 1, nz_ = 1;
  std::vector<std::uint32_t> cellStart_;  // nx·ny·nz + 1 offsets into order_
  std::vector<std::uint32_t> order_;      // point indices sorted by cell
};

}  // namespace rigforge
