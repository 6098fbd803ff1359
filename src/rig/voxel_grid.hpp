#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include "rigforge/core/math.hpp"
#include "rigforge/core/result.hpp"

namespace rigforge {

// A solid voxelization of a triangle mesh: a regular grid whose cells are outside, on the surface or inside.
// The interior is found by flood-filling the outside after a closing (the surface is dilated first, so holes
// narrower than about twice the closing radius do not let the outside in), then shrinking the outside back.
// Geodesic voxel binding walks through the solid (surface or inside) cells.
struct VoxelGrid {
  enum Cell : std::uint8_t { kOutside = 0, kSurface = 1, kInside = 2 };

  Vec3 origin = Vec3::Zero();                      // model-space corner of cell (0, 0, 0), metres
  float voxelSize = 0.0f;                          // edge length of a cell, metres
  Eigen::Vector3i dims = Eigen::Vector3i::Zero();  // cells along x, y, z
  std::vector<std::uint8_t> cells;                 // dims.x × dims.y × dims.z, x fastest

  int cellCount() const { return dims.x() * dims.y() * dims.z(); }
  int index(int x, int y, int z) const { return x + dims.x() * (y + dims.y() * z); }
  // The cell containing `point`, clamped to the grid.
  Eigen::Vector3i cellOf(const Vec3& point) const;
  Vec3 centre(int x, int y, int z) const;
  bool solid(int cell) const { return cells[cell] != kOutside; }
};

// Voxelizes `indices` (3 × #T into `positions`, metres) with `resolution` cells along the bounding box's
// longest side (plus a border), marking every cell a triangle or a vertex touches as surface. Fails on an
// empty mesh or a resolution outside [8, 1024].
Result<VoxelGrid> voxelizeSolid(std::span<const Vec3> positions, std::span<const std::uint32_t> indices,
                                int resolution, int closingRadius);

}  // namespace rigforge
