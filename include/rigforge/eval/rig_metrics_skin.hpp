#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include "rigforge/core/math.hpp"

namespace rigforge {

// Thresholds of the skin-quality comparison.
struct SkinComparisonOptions {
  float tornStretch = 2.0f;      // an edge longer than this × its rest length is torn (edges shorter than
                                 // the mesh's mean edge count as mean-length, so slivers do not count)
  float stuckFraction = 0.1f;    // a vertex moving less than this fraction of the reference's motion …
  float stuckMinMotion = 0.05f;  // … where the reference moves it more than this (metres) is stuck
  float beyondPercent = 2.0f;    // a vertex farther than this (% of the height) from the reference in some
                                 // frame counts in verticesBeyond
};

// Skin quality of an evaluated rig against a reference rig playing the same motion on the same mesh.
// Distances are per vertex and frame between the two skinned meshes.
struct SkinComparison {
  int frames = 0;
  int vertices = 0;
  double mean = 0.0;  // metres, over every vertex and frame
  double p95 = 0.0;   // 95th percentile, metres
  double max = 0.0;   // metres
  double meanPercent = 0.0;
  double p95Percent = 0.0;
  double maxPercent = 0.0;        // of the height
  int tornVertices = 0;           // evaluated: vertices of an edge stretched beyond tornStretch in a frame
  int referenceTornVertices = 0;  // the same on the reference, for context
  int tornBeyondReference = 0;    // vertices of edges torn on the evaluated rig but not on the reference
  int stuckVertices = 0;          // evaluated: left behind where the reference moves them
  int verticesBeyond = 0;         // vertices farther than beyondPercent of the height in some frame
  double verticesBeyondPercent = 0.0;  // the same, % of `vertices`
};

// Compares two skinned animations of one mesh: `rest` (#V positions, metres) and `indices` (3 × #T) give the
// edges and rest lengths; `evaluated` and `reference` hold frames × #V skinned positions, frame-major, in the
// rest's space. Stuck: at the frame where the reference moves a vertex farthest from its rest position, that
// motion exceeds stuckMinMotion and the evaluated rig moves it less than stuckFraction of it. `height`
// (metres) scales the percentages. Mismatched sizes give an empty comparison (frames = 0).
SkinComparison compareSkinnedMotion(std::span<const Vec3> rest, std::span<const std::uint32_t> indices,
                                    std::span<const Vec3> evaluated, std::span<const Vec3> reference,
                                    float height, const SkinComparisonOptions& options = {});

// The same comparison for groups of vertices (body regions): `groupOfVertex` (#V) gives each vertex's group,
// 0 … groupCount − 1, or −1 to leave it out. Entry g compares the vertices of group g: their distances,
// torn vertices (of edges torn anywhere), stuck vertices and vertices beyond. Empty on mismatched sizes.
std::vector<SkinComparison> compareSkinnedMotionByGroup(std::span<const Vec3> rest,
                                                        std::span<const std::uint32_t> indices,
                                                        std::span<const Vec3> evaluated,
                                                        std::span<const Vec3> reference, float height,
                                                        std::span<const int> groupOfVertex, int groupCount,
                                                        const SkinComparisonOptions& options = {});

}  // namespace rigforge
