#include "mesh_inside.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <vector>

namespace rigforge {
namespace {

// Crossings of the ray from `origin` along `direction` with the triangles (Möller–Trumbore, t > 0).
int insideRayCrossings(const Vec3& origin, const Vec3& direction, std::span<const Vec3> positions,
                       std::span<const std::uint32_t> indices) {
  int crossings = 0;
  for (size_t t = 0; t + 2 < indices.size(); t += 3) {
    const Vec3& a = positions[indices[t]];
    const Vec3 e1 = positions[indices[t + 1]] - a, e2 = positions[indices[t + 2]] - a;
    const Vec3 p = direction.cross(e2);
    const float det = e1.dot(p);
    if (std::abs(det) < 1e-12f) continue;
    const float inverse = 1.0f / det;
    const Vec3 s = origin - a;
    const float u = s.dot(p) * inverse;
    if (u < 0.0f || u > 1.0f) continue;
    const Vec3 q = s.cross(e1);
    const float v = direction.dot(q) * inverse;
    if (v < 0.0f || u + v > 1.0f) continue;
    if (e2.dot(q) * inverse > 0.0f) ++crossings;
  }
  return crossings;
}

}  // namespace

bool insideMeshByRays(const Vec3& point, std::span<const Vec3> positions,
                      std::span<const std::uint32_t> indices) {
  // Six directions off the axes (an axis-aligned ray would run along grid-aligned edges and faces).
  static const std::array<Vec3, 6> kDirections = {
      Vec3(0.87f, 0.31f, 0.38f).normalized(),  Vec3(-0.79f, 0.42f, -0.45f).normalized(),
      Vec3(0.23f, -0.91f, 0.35f).normalized(), Vec3(-0.34f, 0.88f, 0.33f).normalized(),
      Vec3(0.41f, 0.27f, -0.87f).normalized(), Vec3(-0.29f, -0.36f, 0.89f).normalized()};
  int votes = 0;
  for (const Vec3& direction : kDirections)
    votes += insideRayCrossings(point, direction, positions, indices) % 2;
  return 2 * votes > static_cast<int>(kDirections.size());
}

Vec3 nearestInsideMesh(const Vec3& point, std::span<const Vec3> positions,
                       std::span<const std::uint32_t> indices, float step, float radius, bool& moved) {
  moved = false;
  if (insideMeshByRays(point, positions, indices)) return point;
  const int reach = static_cast<int>(std::floor(radius / step));
  std::vector<Vec3> offsets;
  for (int z = -reach; z <= reach; ++z) {
    for (int y = -reach; y <= reach; ++y) {
      for (int x = -reach; x <= reach; ++x) {
        const Vec3 offset = step * Vec3(float(x), float(y), float(z));
        if (offset.squaredNorm() > 0.0f && offset.squaredNorm() <= radius * radius) offsets.push_back(offset);
      }
    }
  }
  std::stable_sort(offsets.begin(), offsets.end(),
                   [](const Vec3& a, const Vec3& b) { return a.squaredNorm() < b.squaredNorm(); });
  for (const Vec3& offset : offsets) {
    if (!insideMeshByRays(point + offset, positions, indices)) continue;
    moved = true;
    return point + offset;
  }
  return point;
}

}  // namespace rigforge
