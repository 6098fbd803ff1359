#include "rigforge/editor/triangle_bvh.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

namespace rigforge::editor {
namespace {

// A triangle soup: `triangles` triangles up to `size` metres across, centred in the cube [-1, 1]³.
struct BvhSoup {
  std::vector<Vec3> positions;
  std::vector<std::uint32_t> indices;
};

Vec3 bvhRandomPoint(std::mt19937& random, float half) {
  std::uniform_real_distribution<float> coordinate(-half, half);
  return Vec3(coordinate(random), coordinate(random), coordinate(random));
}

BvhSoup bvhRandomSoup(std::mt19937& random, int triangles, float size) {
  BvhSoup soup;
  for (int t = 0; t < triangles; ++t) {
    const Vec3 centre = bvhRandomPoint(random, 1.0f);
    for (int corner = 0; corner < 3; ++corner) {
      soup.indices.push_back(static_cast<std::uint32_t>(soup.positions.size()));
      soup.positions.push_back(centre + bvhRandomPoint(random, 0.5f * size));
    }
  }
  return soup;
}

// A ray from somewhere around the soup towards a point inside it.
Ray bvhRandomRay(std::mt19937& random) {
  Ray ray;
  ray.origin = bvhRandomPoint(random, 3.0f);
  ray.direction = (bvhRandomPoint(random, 1.0f) - ray.origin).normalized();
  return ray;
}

// Expects the hierarchy and the plain loop to agree on every one of `rays` random rays; returns the hits.
// `sameTriangle` false accepts another triangle at the same distance (for soups with coincident triangles).
int bvhExpectSameAsBruteForce(const TriangleBvh& bvh, const BvhSoup& soup, std::mt19937& random, int rays,
                              bool sameTriangle = true) {
  int hits = 0;
  for (int r = 0; r < rays; ++r) {
    const Ray ray = bvhRandomRay(random);
    const TrianglePick fast = bvh.pick(ray);
    const TrianglePick slow = pickTriangles(ray, soup.positions, soup.indices);
    EXPECT_EQ(fast.hit(), slow.hit()) << "ray " << r;
    if (sameTriangle) {
      EXPECT_EQ(fast.triangle, slow.triangle) << "ray " << r;
    }
    if (slow.hit()) {
      ++hits;
      EXPECT_NEAR(fast.distance, slow.distance, 1e-5f) << "ray " << r;
      if (fast.triangle == slow.triangle) {
        EXPECT_NEAR(fast.u, slow.u, 1e-5f) << "ray " << r;
        EXPECT_NEAR(fast.v, slow.v, 1e-5f) << "ray " << r;
      }
    }
  }
  return hits;
}

// The closed box [-1, 1]³, two triangles per face.
BvhSoup bvhClosedBox() {
  BvhSoup box;
  for (int corner = 0; corner < 8; ++corner) {
    box.positions.emplace_back((corner & 1) ? 1.0f : -1.0f, (corner & 2) ? 1.0f : -1.0f,
                               (corner & 4) ? 1.0f : -1.0f);
  }
  box.indices = {0, 1, 3, 0, 3, 2, 4, 7, 5, 4, 6, 7, 0, 4, 5, 0, 5, 1,
                 2, 3, 7, 2, 7, 6, 0, 2, 6, 0, 6, 4, 1, 5, 7, 1, 7, 3};
  return box;
}

TEST(TriangleBvh, PicksWhatTheBruteForceLoopPicks) {
  for (const unsigned seed : {1u, 2u, 3u}) {
    std::mt19937 random(seed);
    const BvhSoup soup = bvhRandomSoup(random, 1500, 0.2f);
    const Result<TriangleBvh> bvh = TriangleBvh::build(soup.positions, soup.indices);
    ASSERT_TRUE(bvh.ok()) << bvh.error().toString();
    EXPECT_EQ(bvh->triangleCount(), 1500);
    EXPECT_LT(bvh->nodeCount(), 2 * 1500);
    const int hits = bvhExpectSameAsBruteForce(*bvh, soup, random, 1500);
    EXPECT_GT(hits, 600) << "seed " << seed;
  }
}

TEST(TriangleBvh, RefitAfterTheVerticesMovedPicksWhatTheBruteForceLoopPicks) {
  std::mt19937 random(7);
  BvhSoup soup = bvhRandomSoup(random, 1500, 0.2f);
  Result<TriangleBvh> bvh = TriangleBvh::build(soup.positions, soup.indices);
  ASSERT_TRUE(bvh.ok());
  // Like a skinned mesh in another pose: turned, stretched and jittered, the same triangles.
  const Quat turn(Eigen::AngleAxisf(1.1f, Vec3(0.3f, 1.0f, -0.2f).normalized()));
  for (Vec3& position : soup.positions) {
    position =
        turn * Vec3(1.5f * position.x(), position.y(), 0.7f * position.z()) + bvhRandomPoint(random, 0.05f);
  }
  ASSERT_TRUE(bvh->refit(soup.positions).ok());
  EXPECT_GT(bvhExpectSameAsBruteForce(*bvh, soup, random, 3000), 600);

  const std::vector<Vec3> fewer(soup.positions.begin(), soup.positions.end() - 1);
  const Status wrong = bvh->refit(fewer);
  ASSERT_FALSE(wrong.ok());
  EXPECT_NE(wrong.error().message.find("4500"), std::string::npos) << wrong.error().message;
}

TEST(TriangleBvh, ARayFromInsideAClosedBoxMeetsItsWall) {
  const BvhSoup box = bvhClosedBox();
  const Result<TriangleBvh> bvh = TriangleBvh::build(box.positions, box.indices);
  ASSERT_TRUE(bvh.ok());
  std::mt19937 random(11);
  for (int r = 0; r < 500; ++r) {
    Ray ray;
    ray.origin = bvhRandomPoint(random, 0.5f);
    ray.direction = bvhRandomPoint(random, 1.0f).normalized();
    const TrianglePick pick = bvh->pick(ray);
    ASSERT_TRUE(pick.hit()) << "ray " << r;
    // The wall is where the first coordinate reaches ±1.
    float expected = std::numeric_limits<float>::infinity();
    for (int axis = 0; axis < 3; ++axis) {
      const float d = ray.direction[axis];
      if (d != 0.0f) expected = std::min(expected, ((d > 0.0f ? 1.0f : -1.0f) - ray.origin[axis]) / d);
    }
    EXPECT_NEAR(pick.distance, expected, 1e-5f) << "ray " << r;
    EXPECT_NEAR((ray.origin + pick.distance * ray.direction).cwiseAbs().maxCoeff(), 1.0f, 1e-5f);
  }
}

TEST(TriangleBvh, RaysThatPassByOrPointAwayMiss) {
  std::mt19937 random(5);
  const BvhSoup soup = bvhRandomSoup(random, 500, 0.1f);
  const Result<TriangleBvh> bvh = TriangleBvh::build(soup.positions, soup.indices);
  ASSERT_TRUE(bvh.ok());
  EXPECT_FALSE(bvh->pick(Ray{Vec3(0.0f, 0.0f, 5.0f), Vec3::UnitZ()}).hit());   // pointing away
  EXPECT_FALSE(bvh->pick(Ray{Vec3(0.0f, 3.0f, 5.0f), -Vec3::UnitZ()}).hit());  // passing above
  EXPECT_FALSE(bvh->pick(Ray{Vec3(0.0f, 0.0f, 5.0f), Vec3::Zero()}).hit());    // no direction
  const float nan = std::numeric_limits<float>::quiet_NaN();
  EXPECT_FALSE(bvh->pick(Ray{Vec3(0.0f, 0.0f, 5.0f), Vec3(nan, 0.0f, -1.0f)}).hit());
  EXPECT_FALSE(bvh->pick(Ray{Vec3(nan, 0.0f, 5.0f), -Vec3::UnitZ()}).hit());

  const Result<TriangleBvh> empty = TriangleBvh::build({}, {});
  ASSERT_TRUE(empty.ok());
  EXPECT_FALSE(empty->pick(Ray{Vec3(0.0f, 0.0f, 5.0f), -Vec3::UnitZ()}).hit());
  EXPECT_FALSE(TriangleBvh().pick(Ray{Vec3(0.0f, 0.0f, 5.0f), -Vec3::UnitZ()}).hit());
}

TEST(TriangleBvh, RaysParallelToATriangleMissIt) {
  const std::vector<Vec3> positions = {Vec3(-1.0f, -1.0f, 0.0f), Vec3(1.0f, -1.0f, 0.0f),
                                       Vec3(0.0f, 1.0f, 0.0f)};
  const std::vector<std::uint32_t> indices = {0, 1, 2};
  Result<TriangleBvh> bvh = TriangleBvh::build(positions, indices);
  ASSERT_TRUE(bvh.ok());
  EXPECT_FALSE(bvh->pick(Ray{Vec3(-5.0f, 0.0f, 0.0f), Vec3::UnitX()}).hit());  // in its plane
  EXPECT_FALSE(bvh->pick(Ray{Vec3(-5.0f, 0.0f, 0.1f), Vec3::UnitX()}).hit());  // above it
  const Quat tilt(Eigen::AngleAxisf(0.4f, Vec3(1.0f, 2.0f, 0.5f).normalized()));
  std::vector<Vec3> tilted;
  for (const Vec3& p : positions) tilted.push_back(tilt * p);
  ASSERT_TRUE(bvh->refit(tilted).ok());
  EXPECT_FALSE(bvh->pick(Ray{tilt * Vec3(-5.0f, 0.0f, 0.0f), tilt * Vec3::UnitX()}).hit());
  // Both sides are hit.
  const TrianglePick front = bvh->pick(Ray{tilt * Vec3(0.0f, 0.0f, 2.0f), tilt * -Vec3::UnitZ()});
  const TrianglePick back = bvh->pick(Ray{tilt * Vec3(0.0f, 0.0f, -2.0f), tilt * Vec3::UnitZ()});
  ASSERT_TRUE(front.hit() && back.hit());
  EXPECT_NEAR(front.distance, 2.0f, 1e-5f);
  EXPECT_NEAR(back.distance, 2.0f, 1e-5f);
}

TEST(TriangleBvh, DegenerateTrianglesAreNeverHit) {
  const std::vector<Vec3> positions = {Vec3(-1.0f, -1.0f, 0.0f), Vec3(1.0f, -1.0f, 0.0f),
                                       Vec3(0.0f, 1.0f, 0.0f),   Vec3(-1.0f, 0.0f, 1.0f),
                                       Vec3(1.0f, 0.0f, 1.0f),   Vec3(0.0f, 0.0f, 1.0f)};
  // A point, a needle and a collinear triangle in front of a proper one.
  const std::vector<std::uint32_t> indices = {5, 5, 5, 3, 4, 4, 3, 4, 5, 0, 1, 2};
  const Result<TriangleBvh> bvh = TriangleBvh::build(positions, indices);
  ASSERT_TRUE(bvh.ok());
  const Ray ray{Vec3(0.0f, 0.0f, 3.0f), -Vec3::UnitZ()};
  const TrianglePick pick = bvh->pick(ray);
  EXPECT_EQ(pick.triangle, 3);
  EXPECT_NEAR(pick.distance, 3.0f, 1e-6f);
  EXPECT_EQ(pickTriangles(ray, positions, indices).triangle, 3);
  EXPECT_FALSE(bvh->pick(Ray{Vec3(0.0f, 0.0f, 3.0f), Vec3::UnitX()}).hit());

  // A thousand copies of one triangle: the centroids coincide, so the build halves instead.
  std::vector<std::uint32_t> copies;
  for (int c = 0; c < 1000; ++c) copies.insert(copies.end(), {0, 1, 2});
  const Result<TriangleBvh> stacked = TriangleBvh::build(positions, copies);
  ASSERT_TRUE(stacked.ok());
  EXPECT_NEAR(stacked->pick(ray).distance, 3.0f, 1e-6f);
}

TEST(TriangleBvh, TrianglesCrowdedTowardsOnePointStillMatchTheBruteForceLoop) {
  // Centroids crowded towards x = 0 (three at each 2^-k): every split peels off a few, a deep lopsided tree.
  // The triangles near x = 0 coincide within float precision, so only the distances are compared.
  BvhSoup soup;
  for (int k = 0; k < 300; ++k) {
    const float x = std::ldexp(1.0f, -k / 3);
    const float y = 0.01f * static_cast<float>(k % 7);
    for (const Vec3& corner : {Vec3(x, y, -0.5f), Vec3(x, y + 0.5f, 0.5f), Vec3(x + 0.1f, y - 0.5f, 0.2f)}) {
      soup.indices.push_back(static_cast<std::uint32_t>(soup.positions.size()));
      soup.positions.push_back(corner);
    }
  }
  const Result<TriangleBvh> bvh = TriangleBvh::build(soup.positions, soup.indices);
  ASSERT_TRUE(bvh.ok());
  std::mt19937 random(13);
  EXPECT_GT(bvhExpectSameAsBruteForce(*bvh, soup, random, 2000, false), 100);
}

TEST(TriangleBvh, BuildNamesTheTriangleWithAnIndexOutOfRange) {
  const std::vector<Vec3> positions = {Vec3::Zero(), Vec3::UnitX(), Vec3::UnitY()};
  const std::vector<std::uint32_t> indices = {0, 1, 2, 0, 7, 2};
  const Result<TriangleBvh> bvh = TriangleBvh::build(positions, indices);
  ASSERT_FALSE(bvh.ok());
  EXPECT_EQ(bvh.error().code, ErrorCode::kInvalidData);
  EXPECT_NE(bvh.error().message.find("triangle 1"), std::string::npos) << bvh.error().message;
  EXPECT_NE(bvh.error().message.find("found 7"), std::string::npos) << bvh.error().message;
  // The plain loop skips such a triangle.
  EXPECT_EQ(pickTriangles(Ray{Vec3(0.2f, 0.2f, 1.0f), -Vec3::UnitZ()}, positions, indices).triangle, 0);

  const std::vector<Vec3> broken = {Vec3::Zero(), Vec3(std::numeric_limits<float>::quiet_NaN(), 0.0f, 0.0f)};
  const Result<TriangleBvh> notFinite = TriangleBvh::build(broken, {});
  ASSERT_FALSE(notFinite.ok());
  EXPECT_NE(notFinite.error().message.find("vertex 1"), std::string::npos) << notFinite.error().message;
}

TEST(TriangleBvh, TheNearestCornerOfThePickedTriangleIsItsVertex) {
  const std::vector<Vec3> positions = {Vec3(9.0f, 9.0f, 9.0f), Vec3(0.0f, 0.0f, 0.0f), Vec3(1.0f, 0.0f, 0.0f),
                                       Vec3(0.0f, 1.0f, 0.0f)};
  const std::vector<std::uint32_t> indices = {1, 2, 3};
  const Result<TriangleBvh> bvh = TriangleBvh::build(positions, indices);
  ASSERT_TRUE(bvh.ok());
  const TrianglePick nearX = bvh->pick(Ray{Vec3(0.7f, 0.1f, 1.0f), -Vec3::UnitZ()});
  ASSERT_TRUE(nearX.hit());
  EXPECT_NEAR(nearX.u, 0.7f, 1e-6f);
  EXPECT_NEAR(nearX.v, 0.1f, 1e-6f);
  EXPECT_EQ(nearestVertexOfTriangle(positions, indices, nearX), 2);
  EXPECT_EQ(
      nearestVertexOfTriangle(positions, indices, bvh->pick(Ray{Vec3(0.1f, 0.8f, 1.0f), -Vec3::UnitZ()})), 3);
  EXPECT_EQ(
      nearestVertexOfTriangle(positions, indices, bvh->pick(Ray{Vec3(0.1f, 0.1f, -1.0f), Vec3::UnitZ()})), 1);
  EXPECT_EQ(nearestVertexOfTriangle(positions, indices, TrianglePick{}), -1);
  EXPECT_EQ(nearestVertexOfTriangle(positions, indices, TrianglePick{4, 1.0f, 0.0f, 0.0f}), -1);
}

}  // namespace
}  // namespace rigforge::editor
