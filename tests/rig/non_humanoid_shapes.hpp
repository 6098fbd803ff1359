#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <numbers>
#include <random>
#include <vector>

#include "marching_cubes.hpp"
#include "rigforge/core/math.hpp"

namespace rigforge::testing {

// A capsule: the points within `radius` metres of the segment from `a` to `b`.
struct ShapeCapsule {
  Vec3 a = Vec3::Zero();
  Vec3 b = Vec3::Zero();
  float radius = 0.0f;
};

// A watertight mesh of a union of capsules (marching cubes over the smallest distance, `voxel` metres).
inline IsoSurface meshCapsules(const std::vector<ShapeCapsule>& capsules, float voxel = 0.02f) {
  Vec3 low = Vec3::Constant(1e9f), high = Vec3::Constant(-1e9f);
  for (const ShapeCapsule& c : capsules) {
    low = low.cwiseMin(c.a.cwiseMin(c.b) - Vec3::Constant(c.radius));
    high = high.cwiseMax(c.a.cwiseMax(c.b) + Vec3::Constant(c.radius));
  }
  ScalarGrid grid;
  grid.voxelSize = voxel;
  grid.origin = low - Vec3::Constant(2 * voxel);
  grid.nx = static_cast<int>((high.x() - low.x()) / voxel) + 5;
  grid.ny = static_cast<int>((high.y() - low.y()) / voxel) + 5;
  grid.nz = static_cast<int>((high.z() - low.z()) / voxel) + 5;
  grid.values.assign(static_cast<size_t>(grid.nx) * grid.ny * grid.nz, 1e9f);
  for (int k = 0; k < grid.nz; ++k) {
    for (int j = 0; j < grid.ny; ++j) {
      for (int i = 0; i < grid.nx; ++i) {
        const Vec3 p = grid.position(i, j, k);
        float& value = grid.at(i, j, k);
        for (const ShapeCapsule& c : capsules) {
          const Vec3 axis = c.b - c.a;
          const float t = std::clamp((p - c.a).dot(axis) / std::max(axis.squaredNorm(), 1e-12f), 0.0f, 1.0f);
          value = std::min(value, (p - (c.a + t * axis)).norm() - c.radius);
        }
      }
    }
  }
  Result<IsoSurface> surface = marchingCubes(grid);
  return surface ? std::move(*surface) : IsoSurface{};
}

// An axis-aligned box of the given size (metres), its floor on y = 0, twelve outward triangles.
inline IsoSurface boxShape(const Vec3& size) {
  IsoSurface box;
  for (int corner = 0; corner < 8; ++corner) {
    box.positions.emplace_back((corner & 1 ? 0.5f : -0.5f) * size.x(), (corner & 2 ? 1.0f : 0.0f) * size.y(),
                               (corner & 4 ? 0.5f : -0.5f) * size.z());
  }
  box.indices = {0, 2, 3, 0, 3, 1, 4, 5, 7, 4, 7, 6, 0, 1, 5, 0, 5, 4,
                 2, 6, 7, 2, 7, 3, 0, 4, 6, 0, 6, 2, 1, 3, 7, 1, 7, 5};
  return box;
}

// A ball of radius `radius` metres resting on y = 0.
inline IsoSurface ballShape(float radius) {
  return meshCapsules({{Vec3(0, radius, 0), Vec3(0, radius, 0), radius}});
}

// A four-legged animal about a metre tall: a horizontal trunk along Z, four legs, a neck with a head and
// a tail, each leg's foot moved by up to 5 cm from `seed`.
inline IsoSurface quadrupedShape(std::uint32_t seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<float> jitter(-0.05f, 0.05f);
  std::vector<ShapeCapsule> parts = {{Vec3(0, 0.75f, -0.5f), Vec3(0, 0.75f, 0.5f), 0.2f},
                                     {Vec3(0, 0.8f, 0.5f), Vec3(0, 1.1f, 0.75f), 0.09f},
                                     {Vec3(0, 1.1f, 0.75f), Vec3(0, 1.1f, 0.95f), 0.1f},
                                     {Vec3(0, 0.8f, -0.5f), Vec3(0, 0.95f, -0.85f), 0.04f}};
  for (const float x : {-0.14f, 0.14f}) {
    for (const float z : {-0.4f, 0.4f}) {
      parts.push_back({Vec3(x, 0.7f, z), Vec3(x + jitter(rng), 0.05f, z + jitter(rng)), 0.06f});
    }
  }
  return meshCapsules(parts);
}

// A spider: a round body and abdomen low above the floor and eight legs that rise to a knee and come down
// to the floor, fanned around the body at angles moved by up to 6° from `seed`.
inline IsoSurface spiderShape(std::uint32_t seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<float> jitter(-6.0f, 6.0f);
  std::vector<ShapeCapsule> parts = {{Vec3(0, 0.3f, 0.1f), Vec3(0, 0.3f, 0.1f), 0.2f},
                                     {Vec3(0, 0.35f, -0.35f), Vec3(0, 0.35f, -0.35f), 0.26f}};
  for (int leg = 0; leg < 8; ++leg) {
    const float side = leg < 4 ? 1.0f : -1.0f;
    const float degrees = side * (30.0f + 40.0f * float(leg % 4)) + jitter(rng);
    const float angle = degrees * std::numbers::pi_v<float> / 180.0f;
    const Vec3 out(std::sin(angle), 0.0f, std::cos(angle));
    const Vec3 hip = Vec3(0, 0.3f, 0.1f) + 0.15f * out;
    const Vec3 knee = Vec3(0, 0.6f, 0.1f) + 0.55f * out;
    const Vec3 foot = Vec3(0, 0.03f, 0.1f) + 0.95f * out;
    parts.push_back({hip, knee, 0.035f});
    parts.push_back({knee, foot, 0.03f});
  }
  return meshCapsules(parts);
}

}  // namespace rigforge::testing
