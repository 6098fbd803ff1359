#pragma once

#include <cstdint>
#include <vector>

#include "rigforge/core/math.hpp"
#include "rigforge/core/result.hpp"

namespace rigforge {

// A regular grid of samples of a scalar field, used to mesh implicit surfaces. Sample (i, j, k) sits at
// origin + voxelSize · (i, j, k) and is stored at values[i + nx · (j + ny · k)]. The solid is where the
// value is below the iso level (a signed-distance convention: negative inside, positive outside).
struct ScalarGrid {
  int nx = 0, ny = 0, nz = 0;  // samples per axis
  Vec3 origin = Vec3::Zero();  // position of sample (0, 0, 0), metres
  float voxelSize = 0.0f;      // spacing between samples, metres
  std::vector<float> values;   // nx · ny · nz samples

  float& at(int i, int j, int k) {
    return values[static_cast<size_t>(i) + static_cast<size_t>(nx) * (j + static_cast<size_t>(ny) * k)];
  }
  float at(int i, int j, int k) const {
    return values[static_cast<size_t>(i) + static_cast<size_t>(nx) * (j + static_cast<size_t>(ny) * k)];
  }
  Vec3 position(int i, int j, int k) const { return origin + voxelSize * Vec3(float(i), float(j), float(k)); }
};

// A triangle mesh extracted from a ScalarGrid: one shared vertex per crossed grid edge, so the mesh is
// watertight and manifold when the field is outside (above the iso level) on the grid's border.
struct IsoSurface {
  std::vector<Vec3> positions;         // #V vertices on grid edges, metres, same space as the grid
  std::vector<std::uint32_t> indices;  // 3 × #triangles, counter-clockwise seen from outside
};

// Marching cubes (Lorensen & Cline 1987) with a case table generated in code: on each cube face the
// crossing points are joined so that inside corners stay apart (a rule that depends on the face alone, so
// neighbouring cubes agree and no crack opens), the face segments are chained into loops and each loop is
// fanned into triangles (around an added centre point where a corner fan would put a diagonal on a cube
// face) whose normals point from the inside corners to the outside ones. Errors: a grid
// with fewer than 2 samples on an axis or a value count that does not match its size.
Result<IsoSurface> marchingCubes(const ScalarGrid& grid, float isoLevel = 0.0f);

}  // namespace rigforge
