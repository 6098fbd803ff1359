#include "rigforge/core/mesh.hpp"

#include <gtest/gtest.h>

#include <numeric>

namespace rigforge {
namespace {

TEST(Mesh, NormalizeInfluencesSortsAndSumsToOne) {
  std::uint16_t joints[4] = {3, 7, 1, 9};
  float weights[4] = {0.1f, 0.6f, 0.0f, 0.3f};
  const float sum = normalizeInfluences(joints, weights, 4);
  EXPECT_FLOAT_EQ(sum, 1.0f);
  EXPECT_EQ(joints[0], 7);
  EXPECT_EQ(joints[1], 9);
  EXPECT_EQ(joints[2], 3);
  EXPECT_EQ(joints[3], 0);  // unused slot: joint 0, weight 0
  EXPECT_FLOAT_EQ(weights[0], 0.6f);
  EXPECT_FLOAT_EQ(weights[3], 0.0f);
}

TEST(Mesh, NormalizeInfluencesRescales) {
  std::uint16_t joints[8] = {0, 1, 2, 3, 4, 5, 6, 7};
  float weights[8] = {1, 2, 3, 4, 5, 6, 7, 8};
  const float sum = normalizeInfluences(joints, weights, 8);
  EXPECT_FLOAT_EQ(sum, 36.0f);
  EXPECT_NEAR(std::accumulate(weights, weights + 8, 0.0f), 1.0f, 1e-6f);
  for (int i = 0; i + 1 < 8; ++i) EXPECT_GE(weights[i], weights[i + 1]);
  EXPECT_EQ(joints[0], 7);
  EXPECT_FLOAT_EQ(weights[0], 8.0f / 36.0f);
}

TEST(Mesh, NormalizeInfluencesClampsNegativeWeights) {
  std::uint16_t joints[4] = {1, 2, 3, 4};
  float weights[4] = {-0.5f, 0.5f, 0.5f, 0.0f};
  normalizeInfluences(joints, weights, 4);
  EXPECT_FLOAT_EQ(weights[0] + weights[1], 1.0f);
  EXPECT_FLOAT_EQ(weights[2], 0.0f);
  EXPECT_FLOAT_EQ(weights[3], 0.0f);
}

TEST(Mesh, NormalizeInfluencesAllZeroBindsToTheFirstJoint) {
  std::uint16_t joints[4] = {5, 6, 7, 8};
  float weights[4] = {0, 0, 0, 0};
  const float sum = normalizeInfluences(joints, weights, 4);
  EXPECT_EQ(sum, 0.0f);
  EXPECT_EQ(joints[0], 5);
  EXPECT_EQ(weights[0], 1.0f);
  for (int i = 1; i < 4; ++i) {
    EXPECT_EQ(weights[i], 0.0f);
    EXPECT_EQ(joints[i], 0);
  }
}

TEST(Mesh, NormalizeInfluencesIsIdempotent) {
  std::uint16_t joints[4] = {2, 4, 6, 8};
  float weights[4] = {0.25f, 0.25f, 0.4f, 0.1f};
  normalizeInfluences(joints, weights, 4);
  std::uint16_t joints2[4];
  float weights2[4];
  std::copy(joints, joints + 4, joints2);
  std::copy(weights, weights + 4, weights2);
  normalizeInfluences(joints2, weights2, 4);
  for (int i = 0; i < 4; ++i) {
    EXPECT_EQ(joints2[i], joints[i]);
    EXPECT_FLOAT_EQ(weights2[i], weights[i]);
  }
  // Equal weights keep their original order (stable sort).
  EXPECT_EQ(joints[1], 2);
  EXPECT_EQ(joints[2], 4);
}

TEST(Mesh, CountsVerticesAndTriangles) {
  Mesh mesh;
  Primitive& a = mesh.primitives.emplace_back();
  a.positions.resize(4);
  a.indices = {0, 1, 2, 0, 2, 3};
  Primitive& b = mesh.primitives.emplace_back();
  b.positions.resize(3);
  b.indices = {0, 1, 2};
  EXPECT_EQ(mesh.vertexCount(), 7);
  EXPECT_EQ(mesh.triangleCount(), 3);
  VertexInfluences influences;
  EXPECT_TRUE(influences.empty());
  influences.perVertex = 4;
  influences.weights.resize(12);
  EXPECT_EQ(influences.vertexCount(), 3);
}

}  // namespace
}  // namespace rigforge
