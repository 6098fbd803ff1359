#include "rigforge/rig/components.hpp"

#include <gtest/gtest.h>

namespace rigforge {
namespace {

// Appends a tetrahedron of edge `size` at `origin`.
void addTetrahedron(std::vector<Vec3>& positions, std::vector<std::uint32_t>& indices, const Vec3& origin,
                    float size) {
  const std::uint32_t b = std::uint32_t(positions.size());
  positions.insert(positions.end(), {origin, origin + size * Vec3::UnitX(), origin + size * Vec3::UnitY(),
                                     origin + size * Vec3::UnitZ()});
  indices.insert(indices.end(), {b, b + 2, b + 1, b, b + 1, b + 3, b, b + 3, b + 2, b + 1, b + 2, b + 3});
}

TEST(Components, SortsByAreaAndPicksTheBody) {
  std::vector<Vec3> positions;
  std::vector<std::uint32_t> indices;
  addTetrahedron(positions, indices, Vec3(5, 0, 0), 0.1f);  // debris
  addTetrahedron(positions, indices, Vec3(0, 0, 0), 1.0f);  // body
  addTetrahedron(positions, indices, Vec3(2, 0, 0), 0.5f);  // a detached part, 25% of the body's area
  positions.push_back(Vec3(9, 9, 9));                       // unused vertex
  const MeshComponents c = findComponents(positions, indices);
  ASSERT_EQ(c.count(), 3);
  EXPECT_EQ(c.components[0].triangles, 4);
  EXPECT_NEAR(c.components[1].area, 0.25f * c.components[0].area, 1e-5f);
  EXPECT_EQ(c.main, (std::vector<int>{0, 1}));
  EXPECT_FALSE(c.isMain(2));
  EXPECT_EQ(c.vertexComponent[0], 2);
  EXPECT_EQ(c.vertexComponent[4], 0);
  EXPECT_EQ(c.vertexComponent[12], -1);
  EXPECT_EQ(c.triangleComponent[0], 2);
  EXPECT_EQ(c.triangleComponent[11], 1);
  EXPECT_EQ(c.components[2].vertices, 4);
  EXPECT_TRUE(c.components[1].boundsMin.isApprox(Vec3(2, 0, 0)));
}

TEST(Components, TrianglesSharingOneVertexAreOneComponent) {
  const std::vector<Vec3> positions{Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(0, 1, 0), Vec3(-1, 0, 0),
                                    Vec3(0, -1, 0)};
  const std::vector<std::uint32_t> indices{0, 1, 2, 0, 3, 4};
  EXPECT_EQ(findComponents(positions, indices).count(), 1);
}

}  // namespace
}  // namespace rigforge
