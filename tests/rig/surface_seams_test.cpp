// Cutting a solid field where two parts of the surface far apart along it touch: a hairpin (two legs 2 cm
// apart joined at the top) voxelized coarsely enough that its legs merge, which the cut parts again.
#include "surface_seams.hpp"

#include <gtest/gtest.h>

#include <algorithm>

#include "marching_cubes.hpp"
#include "voxel_paths.hpp"

namespace rigforge {
namespace {

// Signed distance (metres, negative inside) to an axis-aligned box from `low` to `high`, exact outside.
float seamTestBoxDistance(const Vec3& p, const Vec3& low, const Vec3& high) {
  const Vec3 centre = 0.5f * (low + high), half = 0.5f * (high - low);
  const Vec3 q = (p - centre).cwiseAbs() - half;
  return q.cwiseMax(0.0f).norm() + std::min(q.maxCoeff(), 0.0f);
}

// A hairpin 1 m tall: legs 11 cm wide with a gap of `gap` metres between them, a bridge on top; or, with
// `legs` false, one leg alone.
IsoSurface seamTestHairpin(float gap, bool legs) {
  ScalarGrid grid;
  grid.voxelSize = 0.005f;
  grid.origin = Vec3(-0.2f, -0.05f, -0.1f);
  grid.nx = 80;
  grid.ny = 220;
  grid.nz = 40;
  grid.values.resize(static_cast<size_t>(grid.nx) * grid.ny * grid.nz);
  const float half = 0.5f * gap;
  for (int k = 0; k < grid.nz; ++k) {
    for (int j = 0; j < grid.ny; ++j) {
      for (int i = 0; i < grid.nx; ++i) {
        const Vec3 p = grid.position(i, j, k);
        float d = seamTestBoxDistance(p, Vec3(half, 0.0f, -0.05f), Vec3(half + 0.11f, 1.0f, 0.05f));
        if (legs) {
          d = std::min(d,
                       seamTestBoxDistance(p, Vec3(-half - 0.11f, 0.0f, -0.05f), Vec3(-half, 1.0f, 0.05f)));
          d = std::min(
              d, seamTestBoxDistance(p, Vec3(-half - 0.11f, 0.9f, -0.05f), Vec3(half + 0.11f, 1.0f, 0.05f)));
        }
        grid.at(i, j, k) = d;
      }
    }
  }
  Result<IsoSurface> surface = marchingCubes(grid);
  EXPECT_TRUE(surface) << surface.error().toString();
  return surface ? std::move(*surface) : IsoSurface{};
}

// Geodesic distance inside the field's main component between two points (metres; infinity when apart).
float seamTestInsideDistance(const SolidField& field, const Vec3& from, const Vec3& to) {
  const Eigen::Vector3i a = field.grid.cellOf(from), b = field.grid.cellOf(to);
  const int source = field.grid.index(a.x(), a.y(), a.z()), target = field.grid.index(b.x(), b.y(), b.z());
  EXPECT_TRUE(field.inMain(source));
  const VoxelDistances distances = voxelShortestPaths(field, source);
  return distances.distance[target];
}

TEST(SurfaceSeams, HairpinLegsMergedByTheVoxelsAreCutApartBelowTheBridge) {
  const IsoSurface hairpin = seamTestHairpin(0.02f, true);
  Result<SolidField> field = buildSolidField(hairpin.positions, hairpin.indices, 48, 0);
  ASSERT_TRUE(field) << field.error().toString();
  const Vec3 leftFoot(0.065f, 0.05f, 0.0f), rightFoot(-0.065f, 0.05f, 0.0f);
  EXPECT_LT(seamTestInsideDistance(*field, leftFoot, rightFoot), 0.3f)
      << "the legs should merge in the voxels";

  const SeamCut cut = cutSurfaceSeams(*field, hairpin.positions, hairpin.indices, 0.3f);
  EXPECT_GT(cut.cutCells, 0);
  // Still one body (the bridge), but from foot to foot only over it: up 0.9 m and down again.
  EXPECT_GT(seamTestInsideDistance(cut.field, leftFoot, rightFoot), 1.6f);
  // The bridge and the legs' outer halves are kept.
  for (const Vec3& kept : {Vec3(0.0f, 0.95f, 0.0f), Vec3(0.1f, 0.5f, 0.0f), Vec3(-0.1f, 0.5f, 0.0f)})
    EXPECT_GT(cut.field.depthAt(kept), 0.0f) << kept.transpose();
}

TEST(SurfaceSeams, NothingIsCutWhereNoSurfacesTouch) {
  const IsoSurface leg = seamTestHairpin(0.02f, false);
  Result<SolidField> field = buildSolidField(leg.positions, leg.indices, 48, 0);
  ASSERT_TRUE(field) << field.error().toString();
  const SeamCut cut = cutSurfaceSeams(*field, leg.positions, leg.indices, 0.3f);
  EXPECT_EQ(cut.cutCells, 0);
  EXPECT_EQ(cut.field.componentCells, field->componentCells);
}

}  // namespace
}  // namespace rigforge
