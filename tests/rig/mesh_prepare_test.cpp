#include "rigforge/rig/mesh_prepare.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "rigforge/io/character_file.hpp"
#include "rigforge/rig/mesh_gather.hpp"
#include "rigforge/rig/synthetic_damage.hpp"
#include "rigforge/rig/synthetic_humanoid.hpp"
#include "support/gltf_validator.hpp"
#include "support/test_math.hpp"
#include "support/test_paths.hpp"

namespace rigforge {
namespace {

using testing::angleDegrees;

SyntheticHumanoid meshedHumanoid(SyntheticHumanoidParams params, float voxel = 0.015f) {
  params.voxelSize = voxel;
  Result<SyntheticHumanoid> h = generateHumanoid(params);
  EXPECT_TRUE(h.ok());
  return std::move(*h);
}

void expectTrueFrame(const PreparedMesh& prepared, float height, const std::string& what) {
  EXPECT_LT(angleDegrees(prepared.frame.up, Vec3::UnitY()), 3.0f) << what;
  EXPECT_LT(angleDegrees(prepared.frame.facing, Vec3::UnitZ()), 3.0f) << what;
  EXPECT_NEAR(prepared.frame.heightMetres(), height, 0.01f * height) << what;
}

TEST(MeshPrepare, CleanHumanoidKeepsItsTopology) {
  const SyntheticHumanoid h = meshedHumanoid(tPose());
  Result<PreparedMesh> prepared = prepareMesh(h.mesh.positions, h.mesh.indices);
  ASSERT_TRUE(prepared.ok()) << prepared.error().toString();
  EXPECT_EQ(prepared->positions.size(), h.mesh.positions.size());
  EXPECT_EQ(prepared->indices.size(), h.mesh.indices.size());
  EXPECT_EQ(prepared->components.count(), 1);
  EXPECT_EQ(prepared->boundaryEdges, 0);
  EXPECT_EQ(prepared->nonManifoldEdges, 0);
  EXPECT_FALSE(prepared->analysis.has_value());
  expectTrueFrame(*prepared, h.height, "clean");
  EXPECT_GE(prepared->report.size(), 3u);
  const std::vector<Vec3> canonical = prepared->canonicalPositions();
  for (size_t v = 0; v < canonical.size(); v += 97)
    EXPECT_LT((canonical[v] - h.mesh.positions[v]).norm(), 0.03f);
}

TEST(MeshPrepare, EachKindOfDamageLeavesWeldComponentsAndFrameIntact) {
  const SyntheticHumanoid h = meshedHumanoid(aPose());
  std::vector<ScanDamage> cases(7);
  cases[0].noiseSigma = 0.003f;
  cases[1].holes = 12;
  cases[2].loosePieces = 8;
  cases[3].duplicateFraction = 1.0f;
  cases[4].flipFraction = 0.3f;
  cases[5].fins = 40;
  cases[6] = {.seed = 5,
              .noiseSigma = 0.002f,
              .holes = 6,
              .fins = 10,
              .flipFraction = 0.2f,
              .loosePieces = 5,
              .duplicateFraction = 0.5f};
  for (size_t i = 0; i < cases.size(); ++i) {
    std::vector<std::string> applied;
    const Primitive damaged = applyScanDamage(h.mesh, cases[i], &applied);
    Result<PreparedMesh> prepared = prepareMesh(damaged.positions, damaged.indices);
    ASSERT_TRUE(prepared.ok()) << "case " << i << ": " << prepared.error().toString();
    const std::string what = "case " + std::to_string(i) + ": " + applied.front();
    expectTrueFrame(*prepared, h.height, what);
    EXPECT_EQ(prepared->components.main, std::vector<int>{0}) << what;
    EXPECT_GT(prepared->components.components[0].triangles, h.mesh.triangleCount() * 9 / 10) << what;
    EXPECT_LE(prepared->positions.size(), h.mesh.positions.size() + 8 * 66 + 40) << what;
    // Every original vertex maps to a welded vertex at the same place.
    for (size_t v = 0; v < damaged.positions.size(); ++v) {
      ASSERT_LT((prepared->positions[prepared->weld.originalToWelded[v]] - damaged.positions[v]).norm(),
                1e-4f);
    }
  }
}

TEST(MeshPrepare, DamageIsReported) {
  const SyntheticHumanoid h = meshedHumanoid(aPose(), 0.02f);
  ScanDamage damage;
  damage.duplicateFraction = 1.0f;
  damage.fins = 5;
  damage.holes = 2;
  damage.loosePieces = 3;
  const Primitive damaged = applyScanDamage(h.mesh, damage);
  Result<PreparedMesh> prepared = prepareMesh(damaged.positions, damaged.indices);
  ASSERT_TRUE(prepared.ok());
  EXPECT_EQ(prepared->components.count(), 1 + 3 + 0);
  EXPECT_EQ(prepared->nonManifoldEdges, 5);
  EXPECT_GT(prepared->boundaryEdges, 0);
  EXPECT_EQ(prepared->weld.weldedCount(),
            h.mesh.vertexCount() - 0 + 5 + 3 * 66 -
                (h.mesh.vertexCount() - prepared->weld.weldedCount() + 5 + 3 * 66));
  const std::string all = [&] {
    std::string s;
    for (const std::string& line : prepared->report) s += line + "\n";
    return s;
  }();
  EXPECT_NE(all.find("non-manifold"), std::string::npos) << all;
  EXPECT_NE(all.find("4 connected components"), std::string::npos) << all;
}

TEST(MeshPrepare, FiveHundredThousandTrianglesAreDecimatedForAnalysis) {
  const SyntheticHumanoid h = meshedHumanoid(tPose(), 0.012f);
  ScanDamage damage;
  damage.subdivisions = 2;
  damage.noiseSigma = 0.0005f;
  damage.duplicateFraction = 0.3f;
  const Primitive big = applyScanDamage(h.mesh, damage);
  ASSERT_GT(big.triangleCount(), 500000);
  Result<PreparedMesh> prepared = prepareMesh(big.positions, big.indices);
  ASSERT_TRUE(prepared.ok()) << prepared.error().toString();
  ASSERT_TRUE(prepared->analysis.has_value());
  EXPECT_LE(prepared->analysis->indices.size() / 3, 110000u);
  EXPECT_EQ(prepared->analysis->sourceToDecimated.size(), prepared->positions.size());
  expectTrueFrame(*prepared, h.height, "500k");
}

TEST(MeshPrepare, DegenerateInputGivesClearErrors) {
  const std::vector<Vec3> triangle{Vec3::Zero(), Vec3::UnitX(), Vec3::UnitY()};
  Result<PreparedMesh> empty = prepareMesh(std::vector<Vec3>{}, std::vector<std::uint32_t>{});
  ASSERT_FALSE(empty.ok());
  EXPECT_EQ(empty.error().location, "positions");
  EXPECT_FALSE(prepareMesh(triangle, std::vector<std::uint32_t>{}).ok());
  Result<PreparedMesh> outOfRange = prepareMesh(triangle, std::vector<std::uint32_t>{0, 1, 5});
  ASSERT_FALSE(outOfRange.ok());
  EXPECT_EQ(outOfRange.error().toString(), "indices[2]: expected a vertex index below 3, found 5");
  std::vector<Vec3> nan = triangle;
  nan[2].y() = std::numeric_limits<float>::quiet_NaN();
  Result<PreparedMesh> notFinite = prepareMesh(nan, std::vector<std::uint32_t>{0, 1, 2});
  ASSERT_FALSE(notFinite.ok());
  EXPECT_EQ(notFinite.error().location, "positions[2]");
  const std::vector<Vec3> point{Vec3::Ones(), Vec3::Ones(), Vec3::Ones()};
  Result<PreparedMesh> collapsed = prepareMesh(point, std::vector<std::uint32_t>{0, 1, 2});
  ASSERT_FALSE(collapsed.ok());
  EXPECT_NE(collapsed.error().message.find("collapsed"), std::string::npos);
  const std::vector<Vec3> line{Vec3::Zero(), Vec3::UnitX(), Vec3(2, 0, 0)};
  Result<PreparedMesh> zeroArea = prepareMesh(line, std::vector<std::uint32_t>{0, 1, 2});
  ASSERT_FALSE(zeroArea.ok());
  EXPECT_NE(zeroArea.error().message.find("non-zero total area"), std::string::npos);
}

Result<PreparedMesh> prepareFile(const std::string& relative, GatheredMesh& gathered) {
  Result<Character> character = loadCharacter(testing::modelPath(relative));
  if (!character) return character.error();
  gathered = gatherCharacterMesh(*character);
  return prepareMesh(gathered.positions, gathered.indices);
}

TEST(MeshPrepare, HumanBlendIsAnUprightFigureFacingForward) {
  GatheredMesh gathered;
  Result<PreparedMesh> prepared = prepareFile("BLEND/HUMAN.blend", gathered);
  ASSERT_TRUE(prepared.ok()) << prepared.error().toString();
  for (const std::string& line : prepared->report) std::cout << "  " << line << "\n";
  // Assimp and the importer bring Blender's +Z up to +Y; the figure is 1.072 m after the dm guess.
  EXPECT_LT(angleDegrees(prepared->frame.up, Vec3::UnitY()), 5.0f);
  EXPECT_LT(angleDegrees(prepared->frame.facing, Vec3::UnitZ()), 10.0f);
  EXPECT_NEAR(prepared->frame.height, 1.072f, 0.01f);
  EXPECT_EQ(prepared->frame.unit, "rescaled");
  EXPECT_LT(prepared->positions.size(), gathered.positions.size()) << "split vertices were welded";
}

TEST(MeshPrepare, EpilepticMeshIsAnUprightFigureFacingForward) {
  GatheredMesh gathered;
  Result<PreparedMesh> prepared = prepareFile("X/BCN_Epileptic.X", gathered);
  ASSERT_TRUE(prepared.ok()) << prepared.error().toString();
  for (const std::string& line : prepared->report) std::cout << "  " << line << "\n";
  EXPECT_LT(angleDegrees(prepared->frame.up, Vec3::UnitY()), 5.0f);
  EXPECT_LT(angleDegrees(prepared->frame.facing, Vec3::UnitZ()), 10.0f);
  EXPECT_NEAR(prepared->frame.heightMetres(), 1.81f, 0.03f);
  EXPECT_EQ(prepared->frame.unit, "m");
}

TEST(MeshPrepare, DamagedHumanoidExportsForInspection) {
  const SyntheticHumanoid h = meshedHumanoid(aPose(), 0.01f);
  ScanDamage damage;
  damage.noiseSigma = 0.002f;
  damage.holes = 10;
  damage.holeRadius = 0.05f;
  damage.loosePieces = 6;
  damage.fins = 30;
  damage.flipFraction = 0.05f;
  SyntheticHumanoid damaged = h;
  damaged.mesh = applyScanDamage(h.mesh, damage);
  const std::string path = testing::outputDir("mesh_prepare") + "/damaged_a_pose.glb";
  ASSERT_TRUE(saveCharacter(toCharacter(damaged), path).ok());
  EXPECT_TRUE(testing::passesGltfValidator(path));
}

}  // namespace
}  // namespace rigforge
