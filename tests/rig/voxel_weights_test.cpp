#include "voxel_weights.hpp"

#include <gtest/gtest.h>

#include "rig/weights_checks.hpp"
#include "rig/weights_shapes.hpp"
#include "rigforge/rig/weights.hpp"
#include "voxel_grid.hpp"

namespace rigforge {
namespace {

int countCells(const VoxelGrid& grid, std::uint8_t state) {
  return static_cast<int>(std::count(grid.cells.begin(), grid.cells.end(), state));
}

TEST(VoxelGrid, ClosedCylinderIsFilled) {
  const testing::ShapeMesh mesh = testing::makeCylinder(0.2f, 0.0f, 1.0f, 20, 24);
  Result<VoxelGrid> grid = voxelizeSolid(mesh.positions, mesh.indices, 64, 2);
  ASSERT_TRUE(grid.ok()) << grid.error().toString();
  const Eigen::Vector3i centre = grid->cellOf(Vec3(0.0f, 0.5f, 0.0f));
  EXPECT_EQ(grid->cells[grid->index(centre.x(), centre.y(), centre.z())], VoxelGrid::kInside);
  const Eigen::Vector3i outside = grid->cellOf(Vec3(0.35f, 0.5f, 0.0f));
  EXPECT_EQ(grid->cells[grid->index(outside.x(), outside.y(), outside.z())], VoxelGrid::kOutside);
  // Solid volume within 25% of π r² h (the surface shell is a voxel thick).
  const float voxelVolume = grid->voxelSize * grid->voxelSize * grid->voxelSize;
  const float volume =
      (countCells(*grid, VoxelGrid::kInside) + countCells(*grid, VoxelGrid::kSurface)) * voxelVolume;
  EXPECT_NEAR(volume, 3.14159f * 0.04f, 0.25f * 3.14159f * 0.04f);
}

TEST(VoxelGrid, HoleIsClosedByTheDilation) {
  const testing::ShapeMesh mesh =
      testing::punchHole(testing::makeCylinder(0.2f, 0.0f, 1.0f, 20, 24), Vec3(0.2f, 0.5f, 0.0f), 0.04f);
  Result<VoxelGrid> open = voxelizeSolid(mesh.positions, mesh.indices, 64, 0);
  Result<VoxelGrid> closed = voxelizeSolid(mesh.positions, mesh.indices, 64, 2);
  ASSERT_TRUE(open.ok() && closed.ok());
  const Eigen::Vector3i centre = closed->cellOf(Vec3(0.0f, 0.5f, 0.0f));
  EXPECT_EQ(closed->cells[closed->index(centre.x(), centre.y(), centre.z())], VoxelGrid::kInside);
  EXPECT_EQ(open->cells[open->index(centre.x(), centre.y(), centre.z())], VoxelGrid::kOutside);
}

TEST(VoxelGrid, BadOptionsAreErrors) {
  const testing::ShapeMesh mesh = testing::makeCylinder(0.2f, 0.0f, 1.0f, 4, 6);
  EXPECT_FALSE(voxelizeSolid(mesh.positions, mesh.indices, 4, 1).ok());
  EXPECT_FALSE(voxelizeSolid(mesh.positions, mesh.indices, 64, 40).ok());
  EXPECT_FALSE(voxelizeSolid({}, {}, 64, 2).ok());
}

TEST(VoxelGeodesic, DistanceFollowsTheSolidAroundABend) {
  // An L of two cylinders: the geodesic from the far end of one arm to the other goes round the corner.
  testing::ShapeMesh mesh = testing::makeCylinder(0.1f, 0.0f, 1.0f, 20, 16);
  testing::ShapeMesh arm = testing::makeCylinder(0.1f, 0.0f, 1.0f, 20, 16);
  for (Vec3& p : arm.positions) p = Vec3(p.y(), 0.95f + p.x(), p.z());
  mesh.append(arm);
  Result<VoxelGrid> grid = voxelizeSolid(mesh.positions, mesh.indices, 64, 1);
  ASSERT_TRUE(grid.ok());
  const Eigen::Vector3i start = grid->cellOf(Vec3(0.0f, 0.05f, 0.0f));
  const std::vector<std::pair<int, float>> seeds = {{grid->index(start.x(), start.y(), start.z()), 0.0f}};
  std::vector<float> distance;
  voxelGeodesicDistances(*grid, seeds, distance);
  const Eigen::Vector3i end = grid->cellOf(Vec3(0.95f, 0.95f, 0.0f));
  const float geodesic = distance[grid->index(end.x(), end.y(), end.z())];
  EXPECT_GT(geodesic, 1.6f);  // straight line: 1.31 m; around the corner: about 1.8 m
  EXPECT_LT(geodesic, 2.1f);
}

TEST(VoxelWeights, LoosePieceNearTheBodyStillGetsWeights) {
  testing::ShapeMesh mesh = testing::makeCylinder(0.1f, 0.0f, 2.0f, 20, 12);
  mesh.append(testing::makeSphere(Vec3(0.5f, 1.7f, 0.0f), 0.05f, 6, 8));
  WeightsOptions options;
  options.method = WeightsMethod::kVoxel;
  options.joints = {0, 1};
  Result<SkinWeights> result =
      computeSkinWeights({mesh.positions, mesh.indices}, testing::makeChain(2, 1.0f), options);
  ASSERT_TRUE(result.ok()) << result.error().toString();
  testing::expectValidInfluences(result->influences, static_cast<int>(mesh.positions.size()));
  // The sphere is not connected through the voxels: its vertices are reported and use the nearest bone.
  EXPECT_FALSE(result->report.warnings.empty());
  EXPECT_GT(testing::weightOf(result->influences, static_cast<int>(mesh.positions.size()) - 1, 1), 0.9f);
}

}  // namespace
}  // namespace rigforge
