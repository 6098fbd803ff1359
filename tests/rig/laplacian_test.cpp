#include "rigforge/rig/laplacian.hpp"

#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <random>

#include "rig/weights_shapes.hpp"

namespace rigforge {
namespace {

TEST(CotangentLaplacian, RightIsoscelesTriangleHasKnownWeights) {
  // Right angle at vertex 0: cot 90° = 0 for edge 12, cot 45° = 1 for edges 01 and 02.
  const std::vector<Vec3> positions = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
  const std::vector<std::uint32_t> indices = {0, 1, 2};
  LaplacianOptions options;
  options.edgeRegularization = 0.0;
  const CotangentLaplacian laplacian = buildCotangentLaplacian(positions, indices, options);
  const Eigen::MatrixXd dense(laplacian.stiffness);
  EXPECT_NEAR(dense(0, 1), -0.5, 1e-9);
  EXPECT_NEAR(dense(0, 2), -0.5, 1e-9);
  EXPECT_NEAR(dense(1, 2), 0.0, 1e-9);
  EXPECT_NEAR(dense(0, 0), 1.0, 1e-9);
  EXPECT_NEAR(laplacian.areas.sum(), 0.5, 1e-9);
  EXPECT_NEAR(laplacian.areas[0], 0.5 / 3.0, 1e-9);
}

TEST(CotangentLaplacian, SymmetricRowsSumToZeroAndPositiveSemiDefinite) {
  testing::ShapeMesh mesh = testing::makeCylinder(0.2f, 0.0f, 1.0f, 6, 8);
  std::mt19937 random(7);
  std::normal_distribution<float> noise(0.0f, 0.02f);
  for (Vec3& p : mesh.positions) p += Vec3(noise(random), noise(random), noise(random));
  const CotangentLaplacian laplacian = buildCotangentLaplacian(mesh.positions, mesh.indices);
  const Eigen::MatrixXd dense(laplacian.stiffness);
  EXPECT_LT((dense - dense.transpose()).cwiseAbs().maxCoeff(), 1e-12);
  EXPECT_LT(dense.rowwise().sum().cwiseAbs().maxCoeff(), 1e-9);
  for (int i = 0; i < dense.rows(); ++i) {
    for (int j = 0; j < dense.cols(); ++j) {
      if (i != j) {
        EXPECT_LE(dense(i, j), 0.0) << i << "," << j;  // clamped cotangents: an M-matrix
      }
    }
  }
  const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eigen(dense);
  EXPECT_GT(eigen.eigenvalues().minCoeff(), -1e-9);
  // One connected mesh: exactly one zero eigenvalue (the constants).
  EXPECT_GT(eigen.eigenvalues()[1], 1e-6);
}

TEST(CotangentLaplacian, DegenerateAndNonManifoldTrianglesStayFinite) {
  const testing::ShapeMesh mesh =
      testing::addFin(testing::makeCylinder(0.2f, 0.0f, 1.0f, 4, 6), Vec3(0.3f, 0.0f, 0.0f));
  const CotangentLaplacian laplacian = buildCotangentLaplacian(mesh.positions, mesh.indices);
  EXPECT_EQ(laplacian.degenerateTriangles, 2);
  const Eigen::MatrixXd dense(laplacian.stiffness);
  EXPECT_TRUE(dense.allFinite());
  EXPECT_TRUE(laplacian.areas.allFinite());
  EXPECT_GT(laplacian.areas.minCoeff(), 0.0);
  // The zero-area triangle's extra vertex is still connected through the regularized edges.
  const int flat = static_cast<int>(mesh.positions.size()) - 1;
  EXPECT_GT(dense(flat, flat), 0.0);
}

TEST(CotangentLaplacian, SliverCotangentsAreClamped) {
  const std::vector<Vec3> positions = {{0, 0, 0}, {1, 0, 0}, {0.5f, 1e-7f, 0}};
  const std::vector<std::uint32_t> indices = {0, 1, 2};
  const CotangentLaplacian laplacian = buildCotangentLaplacian(positions, indices);
  EXPECT_GT(laplacian.clampedCotangents, 0);
  const Eigen::MatrixXd dense(laplacian.stiffness);
  EXPECT_TRUE(dense.allFinite());
  EXPECT_LE(dense.diagonal().maxCoeff(), 1e3 + 1.0);
}

}  // namespace
}  // namespace rigforge
