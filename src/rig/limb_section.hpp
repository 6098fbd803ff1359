#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include "rigforge/core/math.hpp"
#include "solid_field.hpp"

namespace rigforge {

// The triangles near one limb's extremity that its cross-sections are measured on: the mesh (model space,
// metres) and the triangles of it within reach, so each section reads a few hundred triangles, not all.
struct LimbSurface {
  std::span<const Vec3> positions;
  std::span<const std::uint32_t> indices;  // 3 × #T into positions
  std::vector<std::uint32_t> triangles;    // triangles (indices / 3) near the limb
};

// The triangles of the mesh with a corner within `reach` metres of `centre`.
LimbSurface limbSurfaceNear(std::span<const Vec3> positions, std::span<const std::uint32_t> indices,
                            const Vec3& centre, float reach);

// Width over thickness (1 for a round limb) of the limb's cross-section through `point` across the unit
// `axis`, within `radius` metres: the solid's connected cells in a one-voxel slab choose the section (so a
// thigh beside a hand is not part of it). When `surface` is given and the mesh cuts that section in a closed
// loop, the aspect is the loop's own (area second moments of the polygon, exact to the mesh); otherwise it is
// that of the cells (quantized to voxels: a thin part aligned with the grid can look round).
float limbSectionAspect(const SolidField& field, const LimbSurface* surface, const Vec3& point,
                        const Vec3& axis, float radius);

}  // namespace rigforge
