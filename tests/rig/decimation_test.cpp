#include "rigforge/rig/decimation.hpp"

#include <gtest/gtest.h>

#include "rigforge/rig/synthetic_damage.hpp"
#include "rigforge/rig/synthetic_humanoid.hpp"

namespace rigforge {
namespace {

TEST(Decimation, ReachesTheTargetAndMapsEveryVertexToANearbyKeptOne) {
  SyntheticHumanoidParams params = tPose();
  params.voxelSize = 0.008f;
  Result<SyntheticHumanoid> humanoid = generateHumanoid(params);
  ASSERT_TRUE(humanoid.ok());
  const Primitive& mesh = humanoid->mesh;
  DecimationOptions options;
  options.targetTriangles = mesh.triangleCount() / 10;
  Result<DecimatedMesh> decimated = decimateMesh(mesh.positions, mesh.indices, options);
  ASSERT_TRUE(decimated.ok()) << decimated.error().toString();
  EXPECT_LE(decimated->indices.size() / 3, size_t(options.targetTriangles) * 11 / 10);
  EXPECT_GT(decimated->indices.size() / 3, size_t(options.targetTriangles) / 2);
  EXPECT_LT(decimated->error, 0.01f);
  ASSERT_EQ(decimated->sourceToDecimated.size(), mesh.positions.size());
  for (size_t d = 0; d < decimated->decimatedToSource.size(); ++d) {
    EXPECT_EQ(decimated->sourceToDecimated[decimated->decimatedToSource[d]], d)
        << "a kept vertex maps to itself";
  }
  float worst = 0.0f;
  for (size_t v = 0; v < mesh.positions.size(); ++v) {
    worst =
        std::max(worst, (decimated->positions[decimated->sourceToDecimated[v]] - mesh.positions[v]).norm());
  }
  EXPECT_LT(worst, 0.15f) << "transfer stays local";
  // Left-hand vertices take values from left-hand vertices.
  std::vector<float> side;
  for (const Vec3& p : decimated->positions) side.push_back(p.x() > 0 ? 1.0f : -1.0f);
  const std::vector<float> back = transferToSource<float>(*decimated, side);
  int crossed = 0;
  for (size_t v = 0; v < mesh.positions.size(); ++v)
    crossed += std::abs(mesh.positions[v].x()) > 0.1f && back[v] * mesh.positions[v].x() < 0;
  EXPECT_EQ(crossed, 0);
}

TEST(Decimation, LoosePiecesStillGetAMapping) {
  SyntheticHumanoidParams params = aPose();
  params.voxelSize = 0.02f;
  Result<SyntheticHumanoid> humanoid = generateHumanoid(params);
  ASSERT_TRUE(humanoid.ok());
  ScanDamage damage;
  damage.loosePieces = 5;
  damage.looseRadius = 0.005f;
  const Primitive mesh = applyScanDamage(humanoid->mesh, damage);
  DecimationOptions options;
  options.targetTriangles = 200;
  options.maxError = 0.2f;
  Result<DecimatedMesh> decimated = decimateMesh(mesh.positions, mesh.indices, options);
  ASSERT_TRUE(decimated.ok());
  for (std::uint32_t d : decimated->sourceToDecimated) ASSERT_LT(d, decimated->positions.size());
}

TEST(Decimation, RejectsBadIndices) {
  const std::vector<Vec3> positions{Vec3::Zero(), Vec3::UnitX(), Vec3::UnitY()};
  EXPECT_FALSE(decimateMesh(positions, std::vector<std::uint32_t>{0, 1}).ok());
  Result<DecimatedMesh> outOfRange = decimateMesh(positions, std::vector<std::uint32_t>{0, 1, 7});
  ASSERT_FALSE(outOfRange.ok());
  EXPECT_EQ(outOfRange.error().location, "indices[2]");
}

}  // namespace
}  // namespace rigforge
