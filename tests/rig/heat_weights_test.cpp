#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>

#include "rig/weights_checks.hpp"
#include "rig/weights_shapes.hpp"
#include "rigforge/rig/weights.hpp"

namespace rigforge {
namespace {

using testing::expectValidInfluences;
using testing::makeChain;
using testing::makeCylinder;
using testing::ShapeMesh;
using testing::weightOf;

Result<SkinWeights> weigh(const ShapeMesh& mesh, const Skeleton& skeleton, WeightsOptions options) {
  return computeSkinWeights({mesh.positions, mesh.indices}, skeleton, options);
}

// Mean weight of joint 1 on each ring of the two-bone cylinder, bottom to top.
std::vector<float> ringMeans(const VertexInfluences& influences, int rings, int segments) {
  std::vector<float> means;
  for (int r = 0; r <= rings; ++r) {
    float sum = 0.0f;
    for (int k = 0; k < segments; ++k) sum += weightOf(influences, r * segments + k, 1);
    means.push_back(sum / segments);
  }
  return means;
}

class TwoBoneCylinder : public ::testing::TestWithParam<WeightsMethod> {};

TEST_P(TwoBoneCylinder, WeightsRiseAlongTheAxisAndHalveAtTheJoint) {
  constexpr int kRings = 40, kSegments = 16;
  const ShapeMesh mesh = makeCylinder(0.1f, 0.0f, 2.0f, kRings, kSegments);
  WeightsOptions options;
  options.method = GetParam();
  options.joints = {0, 1};
  Result<SkinWeights> result = weigh(mesh, makeChain(2, 1.0f), options);
  ASSERT_TRUE(result.ok()) << result.error().toString();
  expectValidInfluences(result->influences, static_cast<int>(mesh.positions.size()));
  EXPECT_EQ(result->report.fallbackCount(), 0);
  const std::vector<float> means = ringMeans(result->influences, kRings, kSegments);
  for (int r = 1; r <= kRings; ++r) EXPECT_GE(means[r], means[r - 1] - 1e-4f) << "ring " << r;
  EXPECT_NEAR(means[kRings / 2], 0.5f, 0.05f);
  EXPECT_LT(means[4], 0.05f);
  EXPECT_GT(means[kRings - 4], 0.95f);
}

INSTANTIATE_TEST_SUITE_P(Methods, TwoBoneCylinder,
                         ::testing::Values(WeightsMethod::kHeat, WeightsMethod::kVoxel,
                                           WeightsMethod::kNearest),
                         [](const auto& parameter) { return std::string(toString(parameter.param)); });

// Index of the vertex at `target` (exact match up to 1e-5 m), or -1.
int findVertex(const ShapeMesh& mesh, const Vec3& target) {
  for (std::size_t v = 0; v < mesh.positions.size(); ++v) {
    if ((mesh.positions[v] - target).norm() < 1e-5f) return static_cast<int>(v);
  }
  return -1;
}

TEST(HeatWeights, MethodNamesRoundTrip) {
  for (WeightsMethod method : {WeightsMethod::kHeat, WeightsMethod::kVoxel, WeightsMethod::kNearest})
    EXPECT_EQ(parseWeightsMethod(toString(method)), method);
  EXPECT_FALSE(parseWeightsMethod("bone-heat"));
}

TEST(HeatWeights, MirroredMeshAndBonesGiveMirroredWeights) {
  // The cylinder is symmetric about y = 1 and the two bones swap under that mirror: w0(v) = w1(mirror v).
  const ShapeMesh mesh = makeCylinder(0.1f, 0.0f, 2.0f, 20, 12);
  WeightsOptions options;
  options.joints = {0, 1};
  Result<SkinWeights> result = weigh(mesh, makeChain(2, 1.0f), options);
  ASSERT_TRUE(result.ok()) << result.error().toString();
  int checked = 0;
  for (std::size_t v = 0; v < mesh.positions.size(); ++v) {
    const Vec3 p = mesh.positions[v];
    const int mirror = findVertex(mesh, Vec3(p.x(), 2.0f - p.y(), p.z()));
    ASSERT_GE(mirror, 0);
    EXPECT_NEAR(weightOf(result->influences, static_cast<int>(v), 0), weightOf(result->influences, mirror, 1),
                2e-3f);
    const int side = findVertex(mesh, Vec3(-p.x(), p.y(), p.z()));
    if (side >= 0) {
      EXPECT_NEAR(weightOf(result->influences, static_cast<int>(v), 1), weightOf(result->influences, side, 1),
                  2e-3f);
      ++checked;
    }
  }
  EXPECT_GT(checked, 100);
}

TEST(HeatWeights, LoosePieceOutsideTheBodyFallsBackAndIsReported) {
  ShapeMesh mesh = makeCylinder(0.1f, 0.0f, 2.0f, 20, 12);
  // A blob beside the cylinder: every segment from it to a bone crosses the cylinder's surface.
  mesh.append(testing::makeSphere(Vec3(0.3f, 1.5f, 0.0f), 0.05f, 6, 8));
  WeightsOptions options;
  options.joints = {0, 1};
  Result<SkinWeights> result = weigh(mesh, makeChain(2, 1.0f), options);
  ASSERT_TRUE(result.ok()) << result.error().toString();
  expectValidInfluences(result->influences, static_cast<int>(mesh.positions.size()));
  ASSERT_EQ(result->report.components.size(), 2u);
  EXPECT_FALSE(result->report.components[0].fellBack);
  EXPECT_TRUE(result->report.components[1].fellBack);
  EXPECT_EQ(result->report.components[1].method, WeightsMethod::kNearest);
  EXPECT_FALSE(result->report.sentences().empty());
  // The blob sits beside the upper bone, so the nearest-bone fallback gives it to joint 1.
  const int blobVertex = static_cast<int>(mesh.positions.size()) - 1;
  EXPECT_GT(weightOf(result->influences, blobVertex, 1), 0.9f);
}

TEST(HeatWeights, VoxelFallbackIsHonoured) {
  ShapeMesh mesh = makeCylinder(0.1f, 0.0f, 2.0f, 20, 12);
  mesh.append(testing::makeSphere(Vec3(0.3f, 0.5f, 0.0f), 0.05f, 6, 8));
  WeightsOptions options;
  options.joints = {0, 1};
  options.heatFallback = WeightsMethod::kVoxel;
  Result<SkinWeights> result = weigh(mesh, makeChain(2, 1.0f), options);
  ASSERT_TRUE(result.ok()) << result.error().toString();
  expectValidInfluences(result->influences, static_cast<int>(mesh.positions.size()));
  ASSERT_EQ(result->report.components.size(), 2u);
  EXPECT_EQ(result->report.components[1].method, WeightsMethod::kVoxel);
  const int blobVertex = static_cast<int>(mesh.positions.size()) - 1;
  EXPECT_GT(weightOf(result->influences, blobVertex, 0), 0.5f);
}

TEST(HeatWeights, HoleDoesNotBreakHeat) {
  const ShapeMesh mesh =
      testing::punchHole(makeCylinder(0.1f, 0.0f, 2.0f, 40, 16), Vec3(0.1f, 0.7f, 0.0f), 0.12f);
  WeightsOptions options;
  options.joints = {0, 1};
  Result<SkinWeights> result = weigh(mesh, makeChain(2, 1.0f), options);
  ASSERT_TRUE(result.ok()) << result.error().toString();
  expectValidInfluences(result->influences, static_cast<int>(mesh.positions.size()));
  EXPECT_EQ(result->report.fallbackCount(), 0);
  const std::vector<float> means = ringMeans(result->influences, 40, 16);
  EXPECT_NEAR(means[20], 0.5f, 0.08f);
  EXPECT_LT(means[4], 0.05f);
}

TEST(HeatWeights, NonManifoldFinAndDegenerateTrianglesDoNotBreakHeat) {
  const ShapeMesh mesh = testing::addFin(makeCylinder(0.1f, 0.0f, 2.0f, 20, 12), Vec3(0.2f, 0.0f, 0.0f));
  WeightsOptions options;
  options.joints = {0, 1};
  Result<SkinWeights> result = weigh(mesh, makeChain(2, 1.0f), options);
  ASSERT_TRUE(result.ok()) << result.error().toString();
  expectValidInfluences(result->influences, static_cast<int>(mesh.positions.size()));
  EXPECT_EQ(result->report.fallbackCount(), 0);
  EXPECT_NE(result->report.components[0].note.find("degenerate"), std::string::npos);
}

TEST(HeatWeights, EightInfluencesOnALongChain) {
  const ShapeMesh mesh = makeCylinder(0.3f, 0.0f, 2.0f, 80, 16);
  WeightsOptions options;
  options.joints = {0, 1, 2, 3, 4, 5, 6, 7, 8, 9};
  options.influences = 8;
  options.pruneBelow = 0.0f;
  options.smoothIterations = 20;
  Result<SkinWeights> result = weigh(mesh, makeChain(10, 0.2f), options);
  ASSERT_TRUE(result.ok()) << result.error().toString();
  EXPECT_EQ(result->influences.perVertex, 8);
  expectValidInfluences(result->influences, static_cast<int>(mesh.positions.size()));
  int widest = 0;
  for (int v = 0; v < result->influences.vertexCount(); ++v) {
    int used = 0;
    for (int k = 0; k < 8; ++k) used += result->influences.weights[v * 8 + k] > 0.0f ? 1 : 0;
    widest = std::max(widest, used);
  }
  EXPECT_GT(widest, 4);
  options.influences = 4;
  Result<SkinWeights> four = weigh(mesh, makeChain(10, 0.2f), options);
  ASSERT_TRUE(four.ok());
  EXPECT_EQ(four->influences.perVertex, 4);
  expectValidInfluences(four->influences, static_cast<int>(mesh.positions.size()));
}

TEST(HeatWeights, Deterministic) {
  ShapeMesh mesh = makeCylinder(0.1f, 0.0f, 2.0f, 30, 12);
  mesh.append(testing::makeSphere(Vec3(0.3f, 1.5f, 0.0f), 0.05f, 6, 8));
  WeightsOptions options;
  options.joints = {0, 1};
  options.smoothIterations = 2;
  Result<SkinWeights> first = weigh(mesh, makeChain(2, 1.0f), options);
  Result<SkinWeights> second = weigh(mesh, makeChain(2, 1.0f), options);
  ASSERT_TRUE(first.ok() && second.ok());
  EXPECT_EQ(first->influences.joints, second->influences.joints);
  EXPECT_EQ(first->influences.weights, second->influences.weights);
}

TEST(HeatWeights, ComponentIdsFromTheCallerAreUsed) {
  ShapeMesh mesh = makeCylinder(0.1f, 0.0f, 2.0f, 20, 12);
  mesh.append(testing::makeSphere(Vec3(0.0f, 1.0f, 0.0f), 0.05f, 6, 8));
  std::vector<int> ids(mesh.positions.size(), 7);
  for (std::size_t v = 20 * 12; v < mesh.positions.size(); ++v) ids[v] = 3;  // cap centres and the sphere
  WeightsOptions options;
  options.joints = {0, 1};
  Result<SkinWeights> result =
      computeSkinWeights({mesh.positions, mesh.indices, ids}, makeChain(2, 1.0f), options);
  ASSERT_TRUE(result.ok()) << result.error().toString();
  EXPECT_EQ(result->report.components.size(), 2u);
  expectValidInfluences(result->influences, static_cast<int>(mesh.positions.size()));
}

}  // namespace
}  // namespace rigforge
