#include "mesh_point_grid.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace rigforge {

PointGrid::PointGrid(std::span<const Vec3> points) : points_(points.begin(), points.end()) {
  if (points_.empty()) return;
  Vec3 lo = points_[0], hi = points_[0];
  for (const Vec3& p : points_) {
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
  const Vec3 extent = (hi - lo).cwiseMax(Vec3::Constant(1e-6f));
  // About two points per cell for a surface-like set: cells ∝ count^(2/3) per face area.
  const float volume = extent.x() * extent.y() * extent.z();
  cellSize_ = std::max(std::cbrt(volume / std::max<float>(1.0f, float(points_.size()) * 0.5f)),
                       extent.maxCoeff() / 512.0f);
  origin_ = lo;
  nx_ = std::max(1, int(extent.x() / cellSize_) + 1);
  ny_ = std::max(1, int(extent.y() / cellSize_) + 1);
  nz_ = std::max(1, int(extent.z() / cellSize_) + 1);
  const size_t cells = size_t(nx_) * ny_ * nz_;
  std::vector<std::uint32_t> cellOf(points_.size());
  cellStart_.assign(cells + 1, 0);
  for (size_t i = 0; i < points_.size(); ++i) {
    const Vec3 c = (points_[i] - origin_) / cellSize_;
    const int x = std::clamp(int(c.x()), 0, nx_ - 1), y = std::clamp(int(c.y()), 0, ny_ - 1);
    const int z = std::clamp(int(c.z()), 0, nz_ - 1);
    cellOf[i] = std::uint32_t(x + size_t(nx_) * (y + size_t(ny_) * z));
    ++cellStart_[cellOf[i] + 1];
  }
  for (size_t c = 0; c < cells; ++c) cellStart_[c + 1] += cellStart_[c];
  order_.resize(points_.size());
  std::vector<std::uint32_t> fill(cellStart_.begin(), cellStart_.end() - 1);
  for (size_t i = 0; i < points_.size(); ++i) order_[fill[cellOf[i]]++] = std::uint32_t(i);
}

int PointGrid::nearest(const Vec3& query, float* distance) const {
  if (points_.empty()) return -1;
  const Vec3 c = (query - origin_) / cellSize_;
  const int cx = std::clamp(int(std::floor(c.x())), 0, nx_ - 1);
  const int cy = std::clamp(int(std::floor(c.y())), 0, ny_ - 1);
  const int cz = std::clamp(int(std::floor(c.z())), 0, nz_ - 1);
  // Distance from the query to the clamped cell, so rings are counted from where the query meets the grid.
  const Vec3 cellLo = origin_ + cellSize_ * Vec3(float(cx), float(cy), float(cz));
  const float outside = (query - query.cwiseMax(cellLo).cwiseMin(cellLo + Vec3::Constant(cellSize_))).norm();
  float best = std::numeric_limits<float>::infinity();
  int bestIndex = -1;
  const int maxRing = std::max({nx_, ny_, nz_});
  for (int ring = 0; ring <= maxRing; ++ring) {
    if (bestIndex >= 0 && outside + (ring - 1) * cellSize_ > best) break;
    for (int z = cz - ring; z <= cz + ring; ++z) {
      if (z < 0 || z >= nz_) continue;
      for (int y = cy - ring; y <= cy + ring; ++y) {
        if (y < 0 || y >= ny_) continue;
        const bool shell = z == cz - ring || z == cz + ring || y == cy - ring || y == cy + ring;
        for (int x = cx - ring; x <= cx + ring; x += (shell ? 1 : 2 * ring)) {
          if (x >= 0 && x < nx_) {
            const size_t cell = x + size_t(nx_) * (y + size_t(ny_) * z);
            for (std::uint32_t k = cellStart_[cell]; k < cellStart_[cell + 1]; ++k) {
              const std::uint32_t i = order_[k];
              const float d = (points_[i] - query).squaredNorm();
              if (d < best * best || (d == best * best && int(i) < bestIndex) || bestIndex < 0) {
                best = std::sqrt(d);
                bestIndex = int(i);
              }
            }
          }
          if (ring == 0) break;
        }
      }
    }
  }
  if (distance) *distance = best;
  return bestIndex;
}

}  // namespace rigforge
