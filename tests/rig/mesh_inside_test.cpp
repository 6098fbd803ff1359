// The ray-parity inside test and the search for the nearest inside point, on a closed unit cube and on the
// same cube with one face missing.
#include "mesh_inside.hpp"

#include <gtest/gtest.h>

#include <vector>

namespace rigforge {
namespace {

// A cube from (0, 0, 0) to (1, 1, 1), two triangles per face; `skipFace` (0–5) leaves that face out.
void insideTestCube(std::vector<Vec3>& positions, std::vector<std::uint32_t>& indices, int skipFace = -1) {
  positions.clear();
  indices.clear();
  for (int corner = 0; corner < 8; ++corner)
    positions.emplace_back(float(corner & 1), float((corner >> 1) & 1), float((corner >> 2) & 1));
  const std::uint32_t faces[6][4] = {{0, 2, 3, 1}, {4, 5, 7, 6}, {0, 1, 5, 4},
                                     {2, 6, 7, 3}, {0, 4, 6, 2}, {1, 3, 7, 5}};
  for (int f = 0; f < 6; ++f) {
    if (f == skipFace) continue;
    indices.insert(indices.end(),
                   {faces[f][0], faces[f][1], faces[f][2], faces[f][0], faces[f][2], faces[f][3]});
  }
}

TEST(MeshInside, RayParitySaysInsideOnlyInsideTheCube) {
  std::vector<Vec3> positions;
  std::vector<std::uint32_t> indices;
  insideTestCube(positions, indices);
  EXPECT_TRUE(insideMeshByRays(Vec3(0.5f, 0.5f, 0.5f), positions, indices));
  EXPECT_TRUE(insideMeshByRays(Vec3(0.02f, 0.97f, 0.5f), positions, indices));
  EXPECT_FALSE(insideMeshByRays(Vec3(1.05f, 0.5f, 0.5f), positions, indices));
  EXPECT_FALSE(insideMeshByRays(Vec3(-2.0f, 3.0f, 0.5f), positions, indices));
}

TEST(MeshInside, AMissingFaceFoolsFewRays) {
  std::vector<Vec3> positions;
  std::vector<std::uint32_t> indices;
  insideTestCube(positions, indices, 0);
  EXPECT_TRUE(insideMeshByRays(Vec3(0.5f, 0.5f, 0.5f), positions, indices));
  EXPECT_FALSE(insideMeshByRays(Vec3(0.5f, 0.5f, 1.5f), positions, indices));
}

TEST(MeshInside, APointJustOutsideMovesToTheNearestInsidePoint) {
  std::vector<Vec3> positions;
  std::vector<std::uint32_t> indices;
  insideTestCube(positions, indices);
  bool moved = false;
  const Vec3 outside(1.03f, 0.5f, 0.5f);
  const Vec3 found = nearestInsideMesh(outside, positions, indices, 0.05f, 0.1f, moved);
  EXPECT_TRUE(moved);
  EXPECT_TRUE(insideMeshByRays(found, positions, indices));
  EXPECT_NEAR(found.x(), 0.98f, 1e-4f);
  EXPECT_NEAR(found.y(), 0.5f, 1e-4f);
  const Vec3 far(1.5f, 0.5f, 0.5f);
  EXPECT_EQ(nearestInsideMesh(far, positions, indices, 0.05f, 0.1f, moved), far);
  EXPECT_FALSE(moved);
  const Vec3 centre(0.5f, 0.5f, 0.5f);
  EXPECT_EQ(nearestInsideMesh(centre, positions, indices, 0.05f, 0.1f, moved), centre);
  EXPECT_FALSE(moved);
}

}  // namespace
}  // namespace rigforge
