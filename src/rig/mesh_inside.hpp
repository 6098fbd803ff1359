#pragma once

#include <cstdint>
#include <span>

#include "rigforge/core/math.hpp"

namespace rigforge {

// Whether a point lies inside a triangle mesh by ray parity: rays along six fixed, well-spread directions,
// each crossing the surface an odd number of times votes "inside"; more than half decide. Holes, loose
// pieces and face orientation fool only the rays that meet them. Used to check joints against the true
// surface where the voxels are too coarse (a flat hand a voxel or two thick).
bool insideMeshByRays(const Vec3& point, std::span<const Vec3> positions,
                      std::span<const std::uint32_t> indices);

// `point` when it is inside the mesh; else the nearest inside point among offsets on a lattice of
// `step` metres within `radius` metres of it (tried nearest first); `point` itself when there is none.
// `moved` says which.
Vec3 nearestInsideMesh(const Vec3& point, std::span<const Vec3> positions,
                       std::span<const std::uint32_t> indices, float step, float radius, bool& moved);

}  // namespace rigforge
