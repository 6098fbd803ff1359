#include "solid_field.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace rigforge {
namespace {

constexpr float kFar = 1e20f;

// One-dimensional squared distance transform of `f` (Felzenszwalb & Huttenlocher 2012), in place, with
// caller-owned scratch of size n (v) and n + 1 (z).
void distanceTransform1d(float* f, int n, int stride, std::vector<float>& values, std::vector<int>& v,
                         std::vector<float>& z) {
  constexpr float kInfinity = std::numeric_limits<float>::infinity();
  for (int i = 0; i < n; ++i) values[i] = f[i * stride];
  const auto intersection = [&](int q, int p) {
    return ((values[q] + float(q) * q) - (values[p] + float(p) * p)) / (2.0f * float(q - p));
  };
  int k = 0;
  v[0] = 0;
  z[0] = -kInfinity;
  z[1] = kInfinity;
  for (int q = 1; q < n; ++q) {
    float s = intersection(q, v[k]);
    while (s <= z[k]) {
      --k;
      s = intersection(q, v[k]);
    }
    ++k;
    v[k] = q;
    z[k] = s;
    z[k + 1] = kInfinity;
  }
  k = 0;
  for (int q = 0; q < n; ++q) {
    while (z[k + 1] < float(q)) ++k;
    const int p = v[k];
    f[q * stride] = float(q - p) * float(q - p) + values[p];
  }
}

void labelComponents(SolidField& field) {
  const VoxelGrid& grid = field.grid;
  field.component.assign(grid.cellCount(), -1);
  std::vector<int> stack;
  const int dx = 1, dy = grid.dims.x(), dz = grid.dims.x() * grid.dims.y();
  for (int start = 0; start < grid.cellCount(); ++start) {
    if (!grid.solid(start) || field.component[start] >= 0) continue;
    const int id = static_cast<int>(field.componentCells.size());
    field.componentCells.push_back(0);
    field.component[start] = id;
    stack.push_back(start);
    while (!stack.empty()) {
      const int cell = stack.back();
      stack.pop_back();
      ++field.componentCells[id];
      const int x = cell % dy, y = (cell / dy) % grid.dims.y(), z = cell / dz;
      for (int oz = -1; oz <= 1; ++oz) {
        for (int oy = -1; oy <= 1; ++oy) {
          for (int ox = -1; ox <= 1; ++ox) {
            const int nx = x + ox, ny = y + oy, nz = z + oz;
            if (nx < 0 || ny < 0 || nz < 0 || nx >= grid.dims.x() || ny >= grid.dims.y() ||
                nz >= grid.dims.z()) {
              continue;
            }
            const int next = cell + ox * dx + oy * dy + oz * dz;
            if (grid.solid(next) && field.component[next] < 0) {
              field.component[next] = id;
              stack.push_back(next);
            }
          }
        }
      }
    }
  }
  field.mainComponent =
      static_cast<int>(std::max_element(field.componentCells.begin(), field.componentCells.end()) -
                       field.componentCells.begin());
}

}  // namespace

float SolidField::depthAt(const Vec3& point) const {
  const Vec3 local = (point - grid.origin) / grid.voxelSize;
  for (int axis = 0; axis < 3; ++axis) {
    if (!(local[axis] >= 0.0f) || local[axis] >= float(grid.dims[axis])) return 0.0f;
  }
  const Eigen::Vector3i cell = grid.cellOf(point);
  return depth[grid.index(cell.x(), cell.y(), cell.z())];
}

Result<SolidField> buildSolidField(std::span<const Vec3> positions, std::span<const std::uint32_t> indices,
                                   int resolution, int closingRadius) {
  Result<VoxelGrid> grid = voxelizeSolid(positions, indices, resolution, closingRadius);
  if (!grid) return grid.error();
  return solidFieldOf(std::move(*grid));
}

SolidField solidFieldOf(VoxelGrid grid) {
  SolidField field;
  field.grid = std::move(grid);
  const Eigen::Vector3i dims = field.grid.dims;
  field.depth.assign(field.grid.cellCount(), 0.0f);
  for (int cell = 0; cell < field.grid.cellCount(); ++cell)
    field.depth[cell] = field.grid.solid(cell) ? kFar : 0.0f;
  const int longest = dims.maxCoeff();
  std::vector<float> values(longest);
  std::vector<int> v(longest);
  std::vector<float> z(longest + 1);
  const int strides[3] = {1, dims.x(), dims.x() * dims.y()};
  for (int axis = 0; axis < 3; ++axis) {
    const int a1 = (axis + 1) % 3, a2 = (axis + 2) % 3;
    for (int j = 0; j < dims[a2]; ++j) {
      for (int i = 0; i < dims[a1]; ++i) {
        float* line = field.depth.data() + i * strides[a1] + j * strides[a2];
        distanceTransform1d(line, dims[axis], strides[axis], values, v, z);
      }
    }
  }
  for (float& d : field.depth) d = std::sqrt(d) * field.grid.voxelSize;
  labelComponents(field);
  return field;
}

}  // namespace rigforge
