#include "rigforge/rig/synthetic_damage.hpp"

#include <gtest/gtest.h>

#include <map>

#include "mesh_test_util.hpp"
#include "rigforge/rig/synthetic_humanoid.hpp"

namespace rigforge {
namespace {

Primitive cleanHumanoid() {
  SyntheticHumanoidParams params = aPose();
  params.voxelSize = 0.02f;
  Result<SyntheticHumanoid> humanoid = generateHumanoid(params);
  EXPECT_TRUE(humanoid.ok());
  return humanoid->mesh;
}

int maxEdgeUse(const std::vector<std::uint32_t>& indices) {
  std::map<std::pair<std::uint32_t, std::uint32_t>, int> uses;
  for (size_t t = 0; t < indices.size(); t += 3) {
    for (int c = 0; c < 3; ++c) {
      const std::uint32_t a = indices[t + c], b = indices[t + (c + 1) % 3];
      ++uses[{std::min(a, b), std::max(a, b)}];
    }
  }
  int most = 0;
  for (const auto& [edge, n] : uses) most = std::max(most, n);
  return most;
}

TEST(ScanDamage, EachDefectDoesWhatItSays) {
  const Primitive clean = cleanHumanoid();
  ScanDamage subdivision;
  subdivision.subdivisions = 1;
  const Primitive fine = applyScanDamage(clean, subdivision);
  EXPECT_EQ(fine.triangleCount(), 4 * clean.triangleCount());
  EXPECT_EQ(testing::countBadEdges(fine.indices), 0) << "subdivision stays watertight";

  ScanDamage holes;
  holes.holes = 5;
  const Primitive holed = applyScanDamage(clean, holes);
  EXPECT_LT(holed.triangleCount(), clean.triangleCount());
  EXPECT_GT(testing::countBadEdges(holed.indices), 0);

  ScanDamage fins;
  fins.fins = 10;
  const Primitive finned = applyScanDamage(clean, fins);
  EXPECT_EQ(finned.triangleCount(), clean.triangleCount() + 10);
  EXPECT_EQ(maxEdgeUse(finned.indices), 3);

  ScanDamage loose;
  loose.loosePieces = 4;
  const Primitive blobs = applyScanDamage(clean, loose);
  EXPECT_EQ(blobs.triangleCount(), clean.triangleCount() + 4 * 128);
  EXPECT_EQ(testing::countBadEdges(blobs.indices), 0) << "blobs are closed";

  ScanDamage duplicates;
  duplicates.duplicateFraction = 1.0f;
  const Primitive split = applyScanDamage(clean, duplicates);
  EXPECT_EQ(split.vertexCount(), clean.vertexCount() + 3 * clean.triangleCount());

  ScanDamage flips;
  flips.flipFraction = 0.5f;
  const Primitive flipped = applyScanDamage(clean, flips);
  EXPECT_GT(testing::countBadEdges(flipped.indices), clean.triangleCount() / 2);

  ScanDamage noise;
  noise.noiseSigma = 0.002f;
  const Primitive noisy = applyScanDamage(clean, noise);
  double meanShift = 0.0;
  for (int v = 0; v < clean.vertexCount(); ++v) meanShift += (noisy.positions[v] - clean.positions[v]).norm();
  meanShift /= clean.vertexCount();
  EXPECT_NEAR(meanShift, 0.002 * 1.596, 0.0003);  // mean of a 3D Gaussian's length: σ·√(8/π)
}

TEST(ScanDamage, SameSeedSameDamageAndSentencesForEach) {
  const Primitive clean = cleanHumanoid();
  ScanDamage all;
  all.seed = 9;
  all.noiseSigma = 0.001f;
  all.holes = 3;
  all.fins = 3;
  all.flipFraction = 0.1f;
  all.loosePieces = 2;
  all.duplicateFraction = 0.2f;
  std::vector<std::string> applied;
  const Primitive a = applyScanDamage(clean, all, &applied);
  const Primitive b = applyScanDamage(clean, all);
  EXPECT_EQ(a.positions, b.positions);
  EXPECT_EQ(a.indices, b.indices);
  EXPECT_EQ(applied.size(), 6u);
  all.seed = 10;
  EXPECT_NE(applyScanDamage(clean, all).positions, a.positions);
}

}  // namespace
}  // namespace rigforge
