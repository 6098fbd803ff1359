#include "voxel_grid.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "bone_segments.hpp"

namespace rigforge {

namespace {

// Distance from `p` to triangle abc (Ericson, Real-Time Collision Detection, closest point by regions).
float distanceToTriangle(const Vec3& p, const Vec3& a, const Vec3& b, const Vec3& c) {
  const Vec3 ab = b - a, ac = c - a, ap = p - a;
  const float d1 = ab.dot(ap), d2 = ac.dot(ap);
  if (d1 <= 0.0f && d2 <= 0.0f) return ap.norm();
  const Vec3 bp = p - b;
  const float d3 = ab.dot(bp), d4 = ac.dot(bp);
  if (d3 >= 0.0f && d4 <= d3) return bp.norm();
  const float vc = d1 * d4 - d3 * d2;
  if (vc <= 0.0f && d1 >= 0.0f && d3 <= 0.0f) return distanceToSegment(p, a, b);
  const Vec3 cp = p - c;
  const float d5 = ab.dot(cp), d6 = ac.dot(cp);
  if (d6 >= 0.0f && d5 <= d6) return cp.norm();
  const float vb = d5 * d2 - d1 * d6;
  if (vb <= 0.0f && d2 >= 0.0f && d6 <= 0.0f) return distanceToSegment(p, a, c);
  const float va = d3 * d6 - d5 * d4;
  if (va <= 0.0f && (d4 - d3) >= 0.0f && (d5 - d6) >= 0.0f) return distanceToSegment(p, b, c);
  const float denominator = va + vb + vc;
  if (!(std::abs(denominator) > 0.0f)) return std::min({ap.norm(), bp.norm(), cp.norm()});
  const float v = vb / denominator, w = vc / denominator;
  return (p - (a + ab * v + ac * w)).norm();
}

// Marks every cell within `radius` cells (box neighbourhood) of a marked cell: three separable passes.
std::vector<std::uint8_t> dilate(const std::vector<std::uint8_t>& mask, const Eigen::Vector3i& dims,
                                 int radius) {
  std::vector<std::uint8_t> current = mask;
  std::vector<std::uint8_t> next(mask.size());
  const int strides[3] = {1, dims.x(), dims.x() * dims.y()};
  for (int axis = 0; axis < 3; ++axis) {
    for (int z = 0; z < dims.z(); ++z) {
      for (int y = 0; y < dims.y(); ++y) {
        for (int x = 0; x < dims.x(); ++x) {
          const int coordinate[3] = {x, y, z};
          const int cell = x + dims.x() * (y + dims.y() * z);
          std::uint8_t value = 0;
          const int lo = std::max(0, coordinate[axis] - radius);
          const int hi = std::min(dims[axis] - 1, coordinate[axis] + radius);
          for (int k = lo; k <= hi && value == 0; ++k)
            value = current[cell + (k - coordinate[axis]) * strides[axis]];
          next[cell] = value;
        }
      }
    }
    std::swap(current, next);
  }
  return current;
}

// Flood fill over 6-neighbours of cells where `blocked` is 0, from every border cell; returns the reached
// mask.
std::vector<std::uint8_t> floodOutside(const std::vector<std::uint8_t>& blocked,
                                       const Eigen::Vector3i& dims) {
  std::vector<std::uint8_t> reached(blocked.size(), 0);
  std::vector<int> stack;
  const auto push = [&](int x, int y, int z) {
    const int cell = x + dims.x() * (y + dims.y() * z);
    if (blocked[cell] == 0 && reached[cell] == 0) {
      reached[cell] = 1;
      stack.push_back(cell);
    }
  };
  for (int z = 0; z < dims.z(); ++z) {
    for (int y = 0; y < dims.y(); ++y) {
      for (int x = 0; x < dims.x(); ++x) {
        if (x == 0 || y == 0 || z == 0 || x == dims.x() - 1 || y == dims.y() - 1 || z == dims.z() - 1)
          push(x, y, z);
      }
    }
  }
  while (!stack.empty()) {
    const int cell = stack.back();
    stack.pop_back();
    const int x = cell % dims.x();
    const int y = (cell / dims.x()) % dims.y();
    const int z = cell / (dims.x() * dims.y());
    if (x > 0) push(x - 1, y, z);
    if (x + 1 < dims.x()) push(x + 1, y, z);
    if (y > 0) push(x, y - 1, z);
    if (y + 1 < dims.y()) push(x, y + 1, z);
    if (z > 0) push(x, y, z - 1);
    if (z + 1 < dims.z()) push(x, y, z + 1);
  }
  return reached;
}

}  // namespace

Eigen::Vector3i VoxelGrid::cellOf(const Vec3& point) const {
  Eigen::Vector3i cell;
  for (int axis = 0; axis < 3; ++axis) {
    const float f = std::floor((point[axis] - origin[axis]) / voxelSize);
    cell[axis] = std::clamp(std::isfinite(f) ? static_cast<int>(f) : 0, 0, dims[axis] - 1);
  }
  return cell;
}

Vec3 VoxelGrid::centre(int x, int y, int z) const {
  return origin + voxelSize * Vec3(x + 0.5f, y + 0.5f, z + 0.5f);
}

Result<VoxelGrid> voxelizeSolid(std::span<const Vec3> positions, std::span<const std::uint32_t> indices,
                                int resolution, int closingRadius) {
  if (positions.empty())
    return makeError(ErrorCode::kInvalidData, "expected a mesh to voxelize, found no vertex");
  if (resolution < 8 || resolution > 1024) {
    return makeError(ErrorCode::kUsage,
                     "voxel resolution: expected 8 to 1024, found " + std::to_string(resolution));
  }
  if (closingRadius < 0 || closingRadius > resolution / 4) {
    return makeError(ErrorCode::kUsage, "voxel closing radius: expected 0 to " +
                                            std::to_string(resolution / 4) + ", found " +
                                            std::to_string(closingRadius));
  }
  Vec3 lower = positions[0], upper = positions[0];
  for (const Vec3& p : positions) {
    lower = lower.cwiseMin(p);
    upper = upper.cwiseMax(p);
  }
  const float longest = std::max((upper - lower).maxCoeff(), 1e-6f);
  VoxelGrid grid;
  grid.voxelSize = longest / static_cast<float>(resolution);
  const int border = closingRadius + 2;
  grid.origin = lower - Vec3::Constant(border * grid.voxelSize);
  for (int axis = 0; axis < 3; ++axis) {
    grid.dims[axis] =
        static_cast<int>(std::ceil((upper[axis] - lower[axis]) / grid.voxelSize)) + 2 * border + 1;
  }
  std::vector<std::uint8_t> surface(grid.cellCount(), 0);
  const float reach = 0.5f * std::sqrt(3.0f) * grid.voxelSize;
  for (std::size_t t = 0; t + 2 < indices.size(); t += 3) {
    const Vec3& a = positions[indices[t]];
    const Vec3& b = positions[indices[t + 1]];
    const Vec3& c = positions[indices[t + 2]];
    const Eigen::Vector3i lo = grid.cellOf(a.cwiseMin(b).cwiseMin(c) - Vec3::Constant(reach));
    const Eigen::Vector3i hi = grid.cellOf(a.cwiseMax(b).cwiseMax(c) + Vec3::Constant(reach));
    for (int z = lo.z(); z <= hi.z(); ++z) {
      for (int y = lo.y(); y <= hi.y(); ++y) {
        for (int x = lo.x(); x <= hi.x(); ++x) {
          const int cell = grid.index(x, y, z);
          if (surface[cell] == 0 && distanceToTriangle(grid.centre(x, y, z), a, b, c) <= reach)
            surface[cell] = 1;
        }
      }
    }
  }
  for (const Vec3& p : positions) {
    const Eigen::Vector3i cell = grid.cellOf(p);
    surface[grid.index(cell.x(), cell.y(), cell.z())] = 1;
  }
  const std::vector<std::uint8_t> closed =
      closingRadius > 0 ? dilate(surface, grid.dims, closingRadius) : surface;
  const std::vector<std::uint8_t> outside =
      closingRadius > 0 ? dilate(floodOutside(closed, grid.dims), grid.dims, closingRadius)
                        : floodOutside(closed, grid.dims);
  grid.cells.assign(grid.cellCount(), VoxelGrid::kOutside);
  for (int cell = 0; cell < grid.cellCount(); ++cell) {
    if (surface[cell] != 0) {
      grid.cells[cell] = VoxelGrid::kSurface;
    } else if (outside[cell] == 0) {
      grid.cells[cell] = VoxelGrid::kInside;
    }
  }
  return grid;
}

}  // namespace rigforge
