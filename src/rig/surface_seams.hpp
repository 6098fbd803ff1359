#pragma once

#include <cstdint>
#include <span>

#include "solid_field.hpp"

namespace rigforge {

// A solid field with its seams cut: the cells where two parts of the surface that lie far apart along the
// surface meet (a forearm resting on the hip, thighs pressed together), which the voxelization merged
// into one volume. A path through the cut field must go the way the surface goes (down the arm from the
// shoulder, not across the hip into the hand).
struct SeamCut {
  SolidField field;  // the input's voxels less the seam cells, depths and components recomputed
  int cutCells = 0;  // solid cells removed
};

// Finds the seams from geodesic distances on the surface (Dijkstra over the mesh's edges, exactly coincident
// vertices joined) from its lowest vertex inside the main solid: a solid cell is a seam when the surface
// samples in it and its 26 neighbours span more than `jump` metres of that distance (two surfaces that
// meet there are at least that far apart along the surface). Triangles are sampled at half a voxel; cells
// up to three voxels inside the surface with no samples take their outer neighbours' (so surfaces that
// pass through each other are cut too).
SeamCut cutSurfaceSeams(const SolidField& field, std::span<const Vec3> positions,
                        std::span<const std::uint32_t> indices, float jump);

}  // namespace rigforge
