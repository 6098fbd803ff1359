#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include "rigforge/core/result.hpp"
#include "voxel_grid.hpp"

namespace rigforge {

// A solid voxelization of a mesh with, per solid cell, its depth (distance to the nearest outside cell) and
// its connected component: the volume a skeleton is fitted inside. The depth is largest along the medial
// axis of every limb, which is what paths through the body follow; small loose pieces are separate
// components that the fitter ignores.
struct SolidField {
  VoxelGrid grid;
  std::vector<float> depth;    // per cell, metres from the cell centre to the nearest outside cell, 0 outside
  std::vector<int> component;  // per cell, 26-connected solid component id, -1 outside
  std::vector<int> componentCells;  // cells per component id
  int mainComponent = -1;           // the component with the most cells

  bool inMain(int cell) const { return component[cell] == mainComponent; }
  // Depth at a model-space point (of its cell), 0 outside the grid or outside the solid.
  float depthAt(const Vec3& point) const;
};

// Voxelizes `indices` (3 × #T into `positions`, metres) with `resolution` cells along the longest side
// (holes up to about 2 × closingRadius cells closed), then computes exact Euclidean depths (separable
// squared-distance transform) and components.
Result<SolidField> buildSolidField(std::span<const Vec3> positions, std::span<const std::uint32_t> indices,
                                   int resolution, int closingRadius);

// The depths and components of an already voxelized solid (one whose cells were edited, e.g. cut apart).
SolidField solidFieldOf(VoxelGrid grid);

}  // namespace rigforge
