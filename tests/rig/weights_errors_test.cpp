#include <gtest/gtest.h>

#include <cmath>

#include "rig/weights_checks.hpp"
#include "rig/weights_shapes.hpp"
#include "rigforge/rig/weights.hpp"

namespace rigforge {
namespace {

const testing::ShapeMesh& cylinder() {
  static const testing::ShapeMesh mesh = testing::makeCylinder(0.1f, 0.0f, 2.0f, 10, 8);
  return mesh;
}

Error failure(const WeightsMesh& mesh, const Skeleton& skeleton, const WeightsOptions& options) {
  Result<SkinWeights> result = computeSkinWeights(mesh, skeleton, options);
  EXPECT_FALSE(result.ok());
  return result.ok() ? Error{} : result.error();
}

TEST(WeightsErrors, BadMeshesAreNamed) {
  const Skeleton chain = testing::makeChain(2, 1.0f);
  EXPECT_NE(failure({}, chain, {}).message.find("expected a mesh"), std::string::npos);
  std::vector<std::uint32_t> indices = cylinder().indices;
  indices[7] = 100000;
  EXPECT_NE(failure({cylinder().positions, indices}, chain, {}).message.find("indices[7]"),
            std::string::npos);
  indices.pop_back();
  EXPECT_NE(failure({cylinder().positions, indices}, chain, {}).message.find("multiple of 3"),
            std::string::npos);
  std::vector<Vec3> positions = cylinder().positions;
  positions[3].y() = std::nanf("");
  EXPECT_NE(failure({positions, cylinder().indices}, chain, {}).message.find("positions[3]"),
            std::string::npos);
  const std::vector<int> ids = {0, 1};
  EXPECT_NE(failure({cylinder().positions, cylinder().indices, ids}, chain, {}).message.find("component ids"),
            std::string::npos);
}

TEST(WeightsErrors, BadOptionsAndSkeletonsAreUsageErrors) {
  const Skeleton chain = testing::makeChain(2, 1.0f);
  const WeightsMesh mesh{cylinder().positions, cylinder().indices};
  WeightsOptions options;
  options.influences = 5;
  EXPECT_EQ(failure(mesh, chain, options).code, ErrorCode::kUsage);
  options = {};
  options.joints = {0, 9};
  EXPECT_NE(failure(mesh, chain, options).message.find("joints[1]"), std::string::npos);
  options.joints = {1, 1};
  EXPECT_NE(failure(mesh, chain, options).message.find("once"), std::string::npos);
  options = {};
  options.heatFallback = WeightsMethod::kHeat;
  EXPECT_EQ(failure(mesh, chain, options).code, ErrorCode::kUsage);
  EXPECT_EQ(failure(mesh, Skeleton{}, {}).code, ErrorCode::kInvalidData);
}

TEST(WeightsDegenerate, PointsWithoutTrianglesAndCoincidentVerticesGetWeights) {
  // Duplicated vertices (un-welded seams), a lone point and a zero-length skeleton: defined weights, no NaN.
  testing::ShapeMesh mesh = cylinder();
  const std::size_t n = mesh.positions.size();
  for (std::size_t v = 0; v < n; ++v) mesh.positions.push_back(mesh.positions[v]);
  const std::size_t t = mesh.indices.size();
  for (std::size_t i = 0; i < t; ++i) mesh.indices.push_back(mesh.indices[i] + static_cast<std::uint32_t>(n));
  mesh.positions.emplace_back(5.0f, 5.0f, 5.0f);
  const Skeleton point = [] {
    Skeleton twoJointsAtOnePlace;
    twoJointsAtOnePlace.addJoint("a", kNoParent);
    twoJointsAtOnePlace.addJoint("b", 0);
    return twoJointsAtOnePlace;
  }();
  const Skeleton chain = testing::makeChain(2, 1.0f);
  for (WeightsMethod method : {WeightsMethod::kHeat, WeightsMethod::kVoxel, WeightsMethod::kNearest}) {
    for (const Skeleton* skeleton : {&point, &chain}) {
      WeightsOptions options;
      options.method = method;
      options.smoothIterations = 1;
      options.voxel.resolution = 48;
      Result<SkinWeights> result = computeSkinWeights({mesh.positions, mesh.indices}, *skeleton, options);
      ASSERT_TRUE(result.ok()) << toString(method) << ": " << result.error().toString();
      testing::expectValidInfluences(result->influences, static_cast<int>(mesh.positions.size()));
    }
  }
}

}  // namespace
}  // namespace rigforge
