#pragma once

#include <cstdint>
#include <span>

#include "rigforge/core/mesh.hpp"
#include "rigforge/core/skeleton.hpp"
#include "rigforge/rig/weights_options.hpp"

namespace rigforge {

// The mesh skin weights are computed for: model-space positions (the skeleton's rest pose must sit inside
// it), triangles, and optionally a component id per vertex (from mesh preparation; found here when empty).
// Best given welded (one vertex per position), so that UV seams do not cut the surface into pieces.
struct WeightsMesh {
  std::span<const Vec3> positions;         // #V model space, metres
  std::span<const std::uint32_t> indices;  // 3 × #T into positions
  std::span<const int> componentIds = {};  // #V ids, or empty
};

// Per-vertex influences and the report of how they were made. `influences.joints` are SKELETON joint
// indices (see attachSkin in weights_skin.hpp to turn them into a Skin's indices).
struct SkinWeights {
  VertexInfluences influences;  // #V × options.influences, sorted, normalized
  WeightsReport report;
};

// Computes skin weights with the requested method, per connected component for bone heat (a component
// heat cannot solve falls back to options.heatFallback, and the report says so), then smooths, limits to
// 4 or 8 influences, prunes and normalizes. Every vertex gets at least one influence; nothing non-finite is
// written. Fails on invalid input: empty mesh or skeleton, indices out of range, non-finite positions,
// component ids of the wrong size, bad options.
Result<SkinWeights> computeSkinWeights(const WeightsMesh& mesh, const Skeleton& skeleton,
                                       const WeightsOptions& options = {});

}  // namespace rigforge
