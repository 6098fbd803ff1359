#include "marching_cubes.hpp"

#include <gtest/gtest.h>

#include <random>

#include "mesh_test_util.hpp"

namespace rigforge {
namespace {

ScalarGrid sphereGrid(float radius, float voxel) {
  ScalarGrid grid;
  grid.voxelSize = voxel;
  const int n = static_cast<int>(2.0f * (radius + 3 * voxel) / voxel) + 1;
  grid.nx = grid.ny = grid.nz = n;
  grid.origin = Vec3::Constant(-(radius + 3 * voxel));
  grid.values.resize(size_t(n) * n * n);
  for (int k = 0; k < n; ++k)
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i) grid.at(i, j, k) = grid.position(i, j, k).norm() - radius;
  return grid;
}

TEST(MarchingCubes, SphereIsWatertightOutwardAndOnTheSurface) {
  const float radius = 0.5f;
  Result<IsoSurface> surface = marchingCubes(sphereGrid(radius, 0.02f));
  ASSERT_TRUE(surface.ok()) << surface.error().toString();
  EXPECT_GT(surface->indices.size(), 3000u);
  EXPECT_EQ(testing::countBadEdges(surface->indices), 0);
  const double volume = testing::signedVolume(surface->positions, surface->indices);
  EXPECT_NEAR(volume, 4.0 / 3.0 * 3.14159265 * radius * radius * radius, 0.01 * volume);
  for (const Vec3& p : surface->positions) EXPECT_NEAR(p.norm(), radius, 0.004f);
}

TEST(MarchingCubes, EveryCornerPatternGivesAClosedManifold) {
  // Random inside/outside samples on small grids with an outside border exercise all 256 cases, the
  // ambiguous faces included; every mesh must be closed and consistently wound.
  std::mt19937 rng(7);
  int casesSeen = 0;
  std::vector<bool> seen(256, false);
  for (int trial = 0; trial < 400; ++trial) {
    ScalarGrid grid;
    grid.nx = grid.ny = grid.nz = 6;
    grid.voxelSize = 1.0f;
    grid.values.assign(216, 1.0f);
    for (int k = 1; k < 5; ++k)
      for (int j = 1; j < 5; ++j)
        for (int i = 1; i < 5; ++i)
          grid.at(i, j, k) = (rng() % 2 ? -1.0f : 1.0f) * (0.2f + float(rng() % 100) / 100.0f);
    for (int k = 0; k < 5; ++k)
      for (int j = 0; j < 5; ++j)
        for (int i = 0; i < 5; ++i) {
          int c = 0;
          for (int corner = 0; corner < 8; ++corner) {
            if (grid.at(i + (corner & 1), j + ((corner >> 1) & 1), k + ((corner >> 2) & 1)) < 0)
              c |= 1 << corner;
          }
          if (!seen[c]) ++casesSeen;
          seen[c] = true;
        }
    Result<IsoSurface> surface = marchingCubes(grid);
    ASSERT_TRUE(surface.ok());
    ASSERT_EQ(testing::countBadEdges(surface->indices), 0) << "trial " << trial;
    EXPECT_GT(testing::signedVolume(surface->positions, surface->indices), 0.0);
  }
  EXPECT_EQ(casesSeen, 256);
}

TEST(MarchingCubes, RejectsMalformedGrids) {
  ScalarGrid tooSmall;
  tooSmall.nx = 1;
  tooSmall.ny = tooSmall.nz = 4;
  tooSmall.values.assign(16, 1.0f);
  EXPECT_FALSE(marchingCubes(tooSmall).ok());
  ScalarGrid wrongCount;
  wrongCount.nx = wrongCount.ny = wrongCount.nz = 3;
  wrongCount.values.assign(26, 1.0f);
  Result<IsoSurface> result = marchingCubes(wrongCount);
  ASSERT_FALSE(result.ok());
  EXPECT_NE(result.error().message.find("expected 27 grid values, found 26"), std::string::npos);
}

}  // namespace
}  // namespace rigforge
