#include "rigforge/rig/weld.hpp"

#include <gtest/gtest.h>

#include <limits>
#include <random>

namespace rigforge {
namespace {

TEST(Weld, MergesExactAndNearDuplicatesAndKeepsTheMap) {
  // Four corners of a square, each repeated (exactly or within tolerance) as in a mesh split at UV seams.
  const std::vector<Vec3> positions{Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(1, 1, 0),     Vec3(0, 1, 0),
                                    Vec3(1, 0, 0), Vec3(0, 0, 0), Vec3(1, 1, 1e-7f), Vec3(0.5f, 0.5f, 0)};
  Result<WeldResult> welded = weldVertices(positions);
  ASSERT_TRUE(welded.ok());
  EXPECT_EQ(welded->positions.size(), 5u);
  const std::vector<std::uint32_t> expected{0, 1, 2, 3, 1, 0, 2, 4};
  EXPECT_EQ(welded->map.originalToWelded, expected);
  EXPECT_EQ(welded->map.weldedToOriginal, (std::vector<std::uint32_t>{0, 1, 2, 3, 7}));
  const std::vector<int> perWelded{10, 11, 12, 13, 14};
  EXPECT_EQ(transferToOriginal<int>(welded->map, perWelded),
            (std::vector<int>{10, 11, 12, 13, 11, 10, 12, 14}));
}

TEST(Weld, ToleranceIsRelativeToTheBoundingBox) {
  // The same shape in metres and in millimetres welds the same way.
  for (float scale : {1.0f, 1000.0f}) {
    const std::vector<Vec3> positions{Vec3(0, 0, 0) * scale, Vec3(2, 0, 0) * scale, Vec3(1e-6f, 0, 0) * scale,
                                      Vec3(1e-3f, 0, 0) * scale};
    Result<WeldResult> welded = weldVertices(positions);
    ASSERT_TRUE(welded.ok());
    EXPECT_EQ(welded->positions.size(), 3u) << "scale " << scale;
    EXPECT_EQ(welded->map.originalToWelded[2], 0u);
    EXPECT_NEAR(welded->tolerance, 2e-5f * scale, 1e-6f * scale);
  }
}

TEST(Weld, RandomSplitCloudWeldsBackToTheOriginalCount) {
  std::mt19937 rng(3);
  std::uniform_real_distribution<float> u(-1.0f, 1.0f);
  std::vector<Vec3> unique;
  for (int i = 0; i < 20000; ++i) unique.push_back(Vec3(u(rng), u(rng), u(rng)));
  std::vector<Vec3> split;
  std::vector<std::uint32_t> truth;
  for (int copy = 0; copy < 3; ++copy) {
    for (std::uint32_t i = 0; i < unique.size(); ++i) {
      split.push_back(unique[i]);
      truth.push_back(i);
    }
  }
  Result<WeldResult> welded = weldVertices(split);
  ASSERT_TRUE(welded.ok());
  ASSERT_EQ(welded->positions.size(), unique.size());
  for (size_t i = 0; i < split.size(); ++i) ASSERT_EQ(welded->map.originalToWelded[i], truth[i]);
}

TEST(Weld, RejectsNonFinitePositions) {
  const std::vector<Vec3> positions{Vec3::Zero(), Vec3(0, std::numeric_limits<float>::infinity(), 0)};
  Result<WeldResult> welded = weldVertices(positions);
  ASSERT_FALSE(welded.ok());
  EXPECT_EQ(welded.error().location, "positions[1]");
  EXPECT_TRUE(weldVertices(std::vector<Vec3>{}).ok());
}

}  // namespace
}  // namespace rigforge
