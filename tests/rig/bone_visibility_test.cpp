#include "rigforge/rig/bone_visibility.hpp"

#include <gtest/gtest.h>

#include <random>

#include "rig/weights_shapes.hpp"

namespace rigforge {
namespace {

TEST(TriangleBvh, SegmentThroughAQuadIsBlocked) {
  const std::vector<Vec3> positions = {{-1, -1, 0}, {1, -1, 0}, {1, 1, 0}, {-1, 1, 0}};
  const std::vector<std::uint32_t> indices = {0, 1, 2, 0, 2, 3};
  const TriangleBvh bvh(positions, indices);
  EXPECT_TRUE(bvh.segmentBlocked({0.2f, 0.3f, -1.0f}, {0.2f, 0.3f, 1.0f}, UINT32_MAX, 1e-4f));
  EXPECT_FALSE(bvh.segmentBlocked({0.2f, 0.3f, 0.5f}, {0.2f, 0.3f, 1.0f}, UINT32_MAX, 1e-4f));
  EXPECT_FALSE(bvh.segmentBlocked({1.5f, 0.3f, -1.0f}, {1.5f, 0.3f, 1.0f}, UINT32_MAX, 1e-4f));
  // A segment starting on the quad at vertex 2 ignores the triangles using it.
  EXPECT_FALSE(bvh.segmentBlocked({1, 1, 0}, {1, 1, 1}, 2, 1e-4f));
}

TEST(TriangleBvh, AgreesWithBruteForceOnACylinder) {
  const testing::ShapeMesh mesh = testing::makeCylinder(0.3f, 0.0f, 2.0f, 30, 24);
  const TriangleBvh bvh(mesh.positions, mesh.indices);
  std::mt19937 random(11);
  std::uniform_real_distribution<float> coordinate(-1.0f, 1.0f);
  std::uniform_real_distribution<float> height(-0.5f, 2.5f);
  int blocked = 0, open = 0;
  // The brute-force reference builds one hierarchy per triangle, so a few dozen random segments suffice.
  for (int trial = 0; trial < 60; ++trial) {
    const Vec3 a(coordinate(random), height(random), coordinate(random));
    const Vec3 b(coordinate(random), height(random), coordinate(random));
    bool brute = false;
    for (std::size_t t = 0; t < mesh.indices.size() && !brute; t += 3) {
      const TriangleBvh one(mesh.positions, std::span<const std::uint32_t>(mesh.indices).subspan(t, 3));
      brute = one.segmentBlocked(a, b, UINT32_MAX, 1e-5f);
    }
    ASSERT_EQ(bvh.segmentBlocked(a, b, UINT32_MAX, 1e-5f), brute) << "trial " << trial;
    (brute ? blocked : open) += 1;
  }
  EXPECT_GT(blocked, 0);
  EXPECT_GT(open, 0);
  // From the axis, every point outside the cylinder's side is hidden; every point inside is visible.
  for (int trial = 0; trial < 500; ++trial) {
    const float angle = coordinate(random) * 3.14159f;
    const float y = 0.1f + 1.8f * (coordinate(random) + 1.0f) / 2.0f;
    const Vec3 axis(0.0f, y, 0.0f);
    EXPECT_TRUE(
        bvh.segmentBlocked(axis, Vec3(0.5f * std::cos(angle), y, 0.5f * std::sin(angle)), UINT32_MAX, 1e-5f));
    EXPECT_FALSE(bvh.segmentBlocked(axis, Vec3(0.2f * std::cos(angle), y + 0.1f, 0.2f * std::sin(angle)),
                                    UINT32_MAX, 1e-5f));
  }
  EXPECT_EQ(bvh.triangleCount(), mesh.triangleCount());
}

}  // namespace
}  // namespace rigforge
