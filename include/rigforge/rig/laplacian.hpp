#pragma once

#include <Eigen/SparseCore>
#include <cstdint>
#include <span>

#include "rigforge/core/math.hpp"

namespace rigforge {

// Options of the robust cotangent Laplacian. Cotangents are clamped to [0, maxCotangent] so the matrix is an
// M-matrix (heat weights then stay in [0, 1] and fall off monotonically) and slivers cannot blow up; every
// mesh edge also gets `edgeRegularization` so a vertex whose triangles are all degenerate stays connected.
struct LaplacianOptions {
  double maxCotangent = 1.0e3;       // upper clamp of each angle's cotangent
  double edgeRegularization = 1e-4;  // weight added to every edge (cotangent weights are dimensionless)
  double minAreaFraction = 1e-3;     // floor of a vertex area, as a fraction of the mean vertex area
};

// The discrete −Δ of a triangle mesh (libigl's cotmatrix, negated) and the lumped vertex areas: `stiffness`
// is #V by #V, symmetric positive semi-definite, L_ij = −(cot α_ij + cot β_ij)/2 summed over every triangle
// sharing edge ij (any number: non-manifold edges just add up), L_ii = −Σ_j L_ij. `areas` are one third of
// the incident triangle areas (m², floored).
struct CotangentLaplacian {
  Eigen::SparseMatrix<double> stiffness;  // #V by #V, dimensionless
  Eigen::VectorXd areas;                  // #V lumped vertex areas, m²
  int degenerateTriangles = 0;            // triangles with a repeated index or (near) zero area
  int clampedCotangents = 0;              // angles whose cotangent was clamped (obtuse or sliver)
};

// Builds the Laplacian of `indices` (3 × #triangles, into `positions`, #V metres).
CotangentLaplacian buildCotangentLaplacian(std::span<const Vec3> positions,
                                           std::span<const std::uint32_t> indices,
                                           const LaplacianOptions& options = {});

}  // namespace rigforge
