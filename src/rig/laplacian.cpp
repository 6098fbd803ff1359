#include "rigforge/rig/laplacian.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

namespace rigforge {

CotangentLaplacian buildCotangentLaplacian(std::span<const Vec3> positions,
                                           std::span<const std::uint32_t> indices,
                                           const LaplacianOptions& options) {
  const int vertexCount = static_cast<int>(positions.size());
  CotangentLaplacian result;
  result.areas = Eigen::VectorXd::Zero(vertexCount);
  // Off-diagonal entries as triplets; the diagonal (minus the row sums) accumulates apart and joins once per
  // vertex, which halves what setFromTriplets sorts.
  std::vector<Eigen::Triplet<double>> triplets;
  triplets.reserve(indices.size() * 2 + static_cast<std::size_t>(vertexCount));
  std::vector<double> diagonal(static_cast<std::size_t>(vertexCount), 0.0);
  const auto addEdge = [&](int i, int j, double weight) {
    triplets.emplace_back(i, j, -weight);
    triplets.emplace_back(j, i, -weight);
    diagonal[i] += weight;
    diagonal[j] += weight;
  };
  for (std::size_t t = 0; t + 2 < indices.size(); t += 3) {
    const int v[3] = {static_cast<int>(indices[t]), static_cast<int>(indices[t + 1]),
                      static_cast<int>(indices[t + 2])};
    if (v[0] == v[1] || v[1] == v[2] || v[0] == v[2]) {
      ++result.degenerateTriangles;
      continue;
    }
    const Eigen::Vector3d p[3] = {positions[v[0]].cast<double>(), positions[v[1]].cast<double>(),
                                  positions[v[2]].cast<double>()};
    const double doubleArea = (p[1] - p[0]).cross(p[2] - p[0]).norm();
    const double scale =
        (p[1] - p[0]).squaredNorm() + (p[2] - p[1]).squaredNorm() + (p[0] - p[2]).squaredNorm();
    const bool degenerate = !(doubleArea > 1e-12 * scale);
    if (degenerate) ++result.degenerateTriangles;
    for (int corner = 0; corner < 3; ++corner) {
      const int i = v[(corner + 1) % 3];
      const int j = v[(corner + 2) % 3];
      double cotangent = 0.0;
      if (!degenerate) {
        const Eigen::Vector3d a = p[(corner + 1) % 3] - p[corner];
        const Eigen::Vector3d b = p[(corner + 2) % 3] - p[corner];
        cotangent = a.dot(b) / a.cross(b).norm();
        if (!std::isfinite(cotangent) || cotangent < 0.0 || cotangent > options.maxCotangent) {
          ++result.clampedCotangents;
          cotangent = std::isfinite(cotangent) ? std::clamp(cotangent, 0.0, options.maxCotangent) : 0.0;
        }
      }
      addEdge(i, j, 0.5 * cotangent + options.edgeRegularization);
    }
    const double third = doubleArea / 6.0;
    if (std::isfinite(third)) {
      for (int corner = 0; corner < 3; ++corner) result.areas[v[corner]] += third;
    }
  }
  for (int i = 0; i < vertexCount; ++i) triplets.emplace_back(i, i, diagonal[i]);
  result.stiffness.resize(vertexCount, vertexCount);
  result.stiffness.setFromTriplets(triplets.begin(), triplets.end());
  const double meanArea = vertexCount > 0 ? result.areas.sum() / vertexCount : 0.0;
  const double floorArea = meanArea > 0.0 ? meanArea * options.minAreaFraction : 1e-12;
  for (int i = 0; i < vertexCount; ++i) result.areas[i] = std::max(result.areas[i], floorArea);
  return result;
}

}  // namespace rigforge
