#include "limb_section.hpp"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <unordered_set>

namespace rigforge {

namespace {

// The solid's connected cells in a slab one voxel thick across `axis` through `point`, within `radius`.
std::vector<Eigen::Vector3i> sectionCells(const SolidField& field, const Vec3& point, const Vec3& axis,
                                          float radius) {
  const VoxelGrid& grid = field.grid;
  const Eigen::Vector3i start = grid.cellOf(point);
  if (!field.inMain(grid.index(start.x(), start.y(), start.z()))) return {};
  const int reach = static_cast<int>(std::ceil(radius / grid.voxelSize)) + 1;
  const int side = 2 * reach + 1;
  std::vector<char> seen(static_cast<size_t>(side) * side * side, 0);
  const auto local = [&](const Eigen::Vector3i& c) {
    const Eigen::Vector3i o = c - start + Eigen::Vector3i::Constant(reach);
    return (o.z() * side + o.y()) * side + o.x();
  };
  std::vector<Eigen::Vector3i> cells{start};
  seen[local(start)] = 1;
  const float halfSlab = 0.87f * grid.voxelSize;
  for (size_t next = 0; next < cells.size(); ++next) {
    const Eigen::Vector3i c = cells[next];
    for (int dz = -1; dz <= 1; ++dz) {
      for (int dy = -1; dy <= 1; ++dy) {
        for (int dx = -1; dx <= 1; ++dx) {
          const Eigen::Vector3i n = c + Eigen::Vector3i(dx, dy, dz);
          if ((n - start).cwiseAbs().maxCoeff() > reach) continue;
          if ((n.array() < 0).any() || (n.array() >= grid.dims.array()).any()) continue;
          if (seen[local(n)] || !field.inMain(grid.index(n.x(), n.y(), n.z()))) continue;
          const Vec3 o = grid.centre(n.x(), n.y(), n.z()) - point;
          if (std::abs(o.dot(axis)) > halfSlab || o.norm() > radius) continue;
          seen[local(n)] = 1;
          cells.push_back(n);
        }
      }
    }
  }
  return cells;
}

// sqrt(largest / middle eigenvalue) of a covariance across the axis: width over thickness.
float aspectOf(const Mat3& spread) {
  Eigen::SelfAdjointEigenSolver<Mat3> solver(spread);
  const Vec3 values = solver.eigenvalues();  // ascending; the smallest is along the axis
  return std::sqrt(values[2] / std::max(values[1], 1e-12f));
}

float cellAspect(const SolidField& field, const std::vector<Eigen::Vector3i>& cells, const Vec3& point,
                 const Vec3& axis) {
  const VoxelGrid& grid = field.grid;
  Mat3 covariance = Mat3::Zero();
  Vec3 sum = Vec3::Zero();
  for (const Eigen::Vector3i& c : cells) {
    const Vec3 offset = grid.centre(c.x(), c.y(), c.z()) - point;
    const Vec3 inPlane = offset - offset.dot(axis) * axis;
    sum += inPlane;
    covariance += inPlane * inPlane.transpose();
  }
  const float count = static_cast<float>(cells.size());
  const Vec3 mean = sum / count;
  return aspectOf(covariance / count - mean * mean.transpose() +
                  Mat3::Identity() * (grid.voxelSize * grid.voxelSize / 12.0f));
}

// The aspect of the loop the mesh cuts through the section, from the area moments of the polygon its
// segments bound (each segment oriented by its triangle's winding, Green's theorem); 0 when the segments
// kept do not close into a loop of positive area (an open cut, inconsistent winding).
float surfaceAspect(const SolidField& field, const LimbSurface& surface,
                    const std::vector<Eigen::Vector3i>& cells, const Vec3& point, const Vec3& axis,
                    float radius) {
  const VoxelGrid& grid = field.grid;
  std::unordered_set<int> inSection;
  for (const Eigen::Vector3i& c : cells) inSection.insert(grid.index(c.x(), c.y(), c.z()));
  const auto nearSection = [&](const Vec3& p) {
    const Eigen::Vector3i c = grid.cellOf(p);
    for (int dz = -1; dz <= 1; ++dz)
      for (int dy = -1; dy <= 1; ++dy)
        for (int dx = -1; dx <= 1; ++dx) {
          const Eigen::Vector3i n = c + Eigen::Vector3i(dx, dy, dz);
          if ((n.array() < 0).any() || (n.array() >= grid.dims.array()).any()) continue;
          if (inSection.count(grid.index(n.x(), n.y(), n.z())) > 0) return true;
        }
    return false;
  };
  const Vec3 u = axis.unitOrthogonal();
  const Vec3 v = axis.cross(u);
  double area = 0.0, cu = 0.0, cv = 0.0, iuu = 0.0, ivv = 0.0, iuv = 0.0, perimeter = 0.0;
  Eigen::Vector2d closure = Eigen::Vector2d::Zero();
  for (std::uint32_t t : surface.triangles) {
    const Vec3 corner[3] = {surface.positions[surface.indices[3 * t]],
                            surface.positions[surface.indices[3 * t + 1]],
                            surface.positions[surface.indices[3 * t + 2]]};
    float side[3];
    for (int k = 0; k < 3; ++k) side[k] = (corner[k] - point).dot(axis);
    Vec3 ends[2];
    int found = 0;
    for (int k = 0; k < 3 && found < 2; ++k) {
      const float a = side[k], b = side[(k + 1) % 3];
      if ((a < 0.0f) == (b < 0.0f)) continue;
      ends[found++] = corner[k] + (a / (a - b)) * (corner[(k + 1) % 3] - corner[k]);
    }
    if (found < 2) continue;
    const Vec3 middle = 0.5f * (ends[0] + ends[1]);
    if ((middle - point).norm() > radius || !nearSection(middle)) continue;
    const Vec3 outward = (corner[1] - corner[0]).cross(corner[2] - corner[0]);
    if ((ends[1] - ends[0]).dot(axis.cross(outward)) < 0.0f) std::swap(ends[0], ends[1]);
    const Eigen::Vector2d p((ends[0] - point).dot(u), (ends[0] - point).dot(v));
    const Eigen::Vector2d q((ends[1] - point).dot(u), (ends[1] - point).dot(v));
    const double cross = p.x() * q.y() - q.x() * p.y();
    area += cross / 2.0;
    cu += (p.x() + q.x()) * cross / 6.0;
    cv += (p.y() + q.y()) * cross / 6.0;
    iuu += (p.x() * p.x() + p.x() * q.x() + q.x() * q.x()) * cross / 12.0;
    ivv += (p.y() * p.y() + p.y() * q.y() + q.y() * q.y()) * cross / 12.0;
    iuv += (p.x() * q.y() + 2.0 * p.x() * p.y() + 2.0 * q.x() * q.y() + q.x() * p.y()) * cross / 24.0;
    perimeter += (q - p).norm();
    closure += q - p;
  }
  if (!(area > 0.0) || closure.norm() > 0.05 * perimeter) return 0.0f;
  const double mu = cu / area, mv = cv / area;
  Eigen::Matrix2d spread;
  spread << iuu / area - mu * mu, iuv / area - mu * mv, iuv / area - mu * mv, ivv / area - mv * mv;
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> solver(spread);
  const Eigen::Vector2d values = solver.eigenvalues();
  if (!(values[0] > 0.0)) return 0.0f;
  return static_cast<float>(std::sqrt(values[1] / values[0]));
}

}  // namespace

LimbSurface limbSurfaceNear(std::span<const Vec3> positions, std::span<const std::uint32_t> indices,
                            const Vec3& centre, float reach) {
  LimbSurface surface{positions, indices, {}};
  for (size_t t = 0; t + 2 < indices.size(); t += 3) {
    if (indices[t] >= positions.size() || indices[t + 1] >= positions.size() ||
        indices[t + 2] >= positions.size())
      continue;
    for (int k = 0; k < 3; ++k) {
      if ((positions[indices[t + k]] - centre).norm() <= reach) {
        surface.triangles.push_back(static_cast<std::uint32_t>(t / 3));
        break;
      }
    }
  }
  return surface;
}

float limbSectionAspect(const SolidField& field, const LimbSurface* surface, const Vec3& point,
                        const Vec3& axis, float radius) {
  const std::vector<Eigen::Vector3i> cells = sectionCells(field, point, axis, radius);
  if (cells.empty()) return 1.0f;
  if (surface != nullptr) {
    if (const float aspect = surfaceAspect(field, *surface, cells, point, axis, radius); aspect > 0.0f)
      return aspect;
  }
  return cellAspect(field, cells, point, axis);
}

}  // namespace rigforge
