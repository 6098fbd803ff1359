#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "rigforge/core/mesh.hpp"

namespace rigforge {

// Scan-like defects to put on a clean mesh, each switched on by a non-zero value and all drawn from one seed,
// so tests can check that mesh preparation survives what photogrammetry and game exports produce. Applied in
// this order: subdivision, noise, holes, fins, flipped faces, loose pieces, duplicated vertices.
struct ScanDamage {
  std::uint32_t seed = 1;
  int subdivisions = 0;       // passes of 1→4 midpoint subdivision (each ×4 triangles, stays watertight)
  float noiseSigma = 0.0f;    // standard deviation of Gaussian noise on every vertex, metres
  int holes = 0;              // patches of removed faces
  float holeRadius = 0.03f;   // radius of each patch, metres
  int fins = 0;               // extra triangles on existing edges (edges shared by three faces)
  float flipFraction = 0.0f;  // fraction of faces whose winding is reversed
  int loosePieces = 0;        // small closed blobs floating around the body
  float looseRadius = 0.02f;  // blob radius, metres
  float duplicateFraction = 0.0f;  // fraction of faces given their own copies of their three vertices
};

// Applies `damage` to a mesh (positions and indices; normals are recomputed) and lists what it did, one
// sentence per defect, in `applied` when given.
Primitive applyScanDamage(const Primitive& mesh, const ScanDamage& damage,
                          std::vector<std::string>* applied = nullptr);

// Midpoint subdivision: every triangle split into four, edge midpoints shared between neighbours.
Primitive subdivide(const Primitive& mesh);

}  // namespace rigforge
