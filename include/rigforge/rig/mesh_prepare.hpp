#pragma once

#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "rigforge/core/math.hpp"
#include "rigforge/core/result.hpp"
#include "rigforge/rig/body_frame.hpp"
#include "rigforge/rig/components.hpp"
#include "rigforge/rig/decimation.hpp"
#include "rigforge/rig/weld.hpp"

namespace rigforge {

struct MeshPrepareOptions {
  WeldOptions weld;
  float mainComponentFraction = 0.05f;  // share of the largest component's area that makes a piece body
  MeshBodyFrameOptions frame;
  int decimateAbove = 200000;  // welded triangle count above which analysis uses a decimated copy
  DecimationOptions decimation;
};

// A static mesh made ready for rigging: welded, cleaned, split into components, oriented, and (when very
// large) paired with a lighter copy for analysis. All positions stay in the input's space and units; the
// frame says how to reach RigForge's metres, +Y up, facing +Z. Results computed per welded vertex go back to
// the input's vertices with transferToOriginal(weld, …); results on the analysis mesh go to the welded mesh
// with transferToSource(*analysis, …) first.
struct PreparedMesh {
  std::vector<Vec3> positions;            // #W welded vertices, input space
  std::vector<std::uint32_t> indices;     // 3 × #T welded triangles (collapsed and repeated ones removed)
  WeldMap weld;                           // input vertex ↔ welded vertex
  MeshComponents components;              // over the welded triangles
  MeshBodyFrame frame;                    // detected on the body components
  std::optional<DecimatedMesh> analysis;  // decimated copy of the welded mesh, when it was large
  int collapsedTriangles = 0;             // input triangles removed because welding collapsed them
  int repeatedTriangles = 0;        // input triangles removed as repeats of another (same three vertices)
  int nonManifoldEdges = 0;         // welded edges shared by more than two triangles
  int boundaryEdges = 0;            // welded edges used by one triangle (holes, open borders)
  std::vector<std::string> report;  // what was welded, removed and detected, one sentence each

  // Positions in RigForge's canonical frame (metres, +Y up, facing +Z, feet on y = 0).
  std::vector<Vec3> canonicalPositions() const;
};

// The whole preparation: checks the input (empty mesh, NaN positions, indices out of range, zero-area
// everything → a clear error naming the element), welds, drops collapsed and repeated triangles, finds
// components and the body, decimates above the threshold, and detects the body frame.
Result<PreparedMesh> prepareMesh(std::span<const Vec3> positions, std::span<const std::uint32_t> indices,
                                 const MeshPrepareOptions& options = {});

}  // namespace rigforge
