#pragma once

#include <cstdint>
#include <span>
#include <string>

#include "bone_segments.hpp"
#include "rigforge/core/progress.hpp"
#include "rigforge/rig/bone_visibility.hpp"
#include "rigforge/rig/weights_options.hpp"
#include "weights_table.hpp"

namespace rigforge {

// How a bone-heat solve on one connected component ended.
enum class HeatOutcome {
  kSolved,               // weights written
  kNoVisibleBone,        // no vertex sees a bone: the system has no heat source (singular), nothing written
  kFactorizationFailed,  // SimplicialLDLT failed or a solve gave a non-finite value (rows partly written)
  kCancelled,            // the progress callback returned false (nothing written)
};

// The outcome and what it cost, for the report.
struct HeatResult {
  HeatOutcome outcome = HeatOutcome::kSolved;
  int sourceVertices = 0;  // vertices that see a bone (H_ii > 0)
  int solves = 0;          // bones solved for (bones that heat at least one vertex)
  int degenerateTriangles = 0;
  std::string detail;  // a sentence when outcome is not kSolved
};

// Bone heat (Baran & Popović 2007) on ONE connected component: builds the robust cotangent Laplacian L and
// lumped areas A, solves (L + A·H) w_b = A·H·p_b with one SimplicialLDLT factorization and one solve per
// bone that heats a vertex, and writes w (clamped to [0, 1]) to `table` rows 0 .. #positions − 1.
// `positions` (#V, metres) and `indices` (3 × #T, local) describe the component; `globalIds` (#V, or empty
// for the identity) are the vertices' indices in the BVH's mesh for the visibility test; `bvh` null means
// every bone is visible. `diagonal` is the whole mesh's bounding-box diagonal (metres), for tolerances.
// `progress` hears "heat weights": the heat sources every 4096 vertices up to 0.5 (each vertex casts rays
// to its bones), then the factorization (0.8) and the solve of every bone's column (1).
HeatResult computeHeatWeights(std::span<const Vec3> positions, std::span<const std::uint32_t> indices,
                              std::span<const std::uint32_t> globalIds, const BoneSet& bones,
                              const TriangleBvh* bvh, const HeatOptions& options, float diagonal,
                              WeightTable& table, const ProgressCallback& progress);

}  // namespace rigforge
