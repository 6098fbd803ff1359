#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "rigforge/core/progress.hpp"
#include "rigforge/rig/laplacian.hpp"

namespace rigforge {

// The skin-weights methods: bone heat (Baran & Popović 2007), geodesic voxel binding (Dionne & de Lasa
// 2013) and the nearest-bone baseline.
enum class WeightsMethod { kHeat, kVoxel, kNearest };

const char* toString(WeightsMethod method);
// Parses a name given by `toString` ("heat", "voxel" or "nearest"); nullopt when unknown.
std::optional<WeightsMethod> parseWeightsMethod(std::string_view name);

// Options of the nearest-bone baseline: weight ∝ (d_min / d)^falloffPower over the bones, so a vertex belongs
// to its nearest bone except where two bones are almost as near (a joint), where the weights blend.
struct NearestOptions {
  float falloffPower = 8.0f;  // larger: sharper transitions; 0 not allowed
  bool rigid = false;         // one influence per vertex: its nearest bone
  bool visibility = true;     // prefer bones seen from the vertex (segment inside the mesh)
};

// Options of bone heat: −Δw + H w = H p per connected component, H_ii = heatConstant / d_i² where d_i is the
// distance to the apparently nearest bone visible from vertex i (0 when none is visible), p_i shares 1
// between the visible bones within `tieTolerance` of that apparent distance. The apparent distance is the
// distance divided by max(|cos θ|, 0.1)^normalAlignment, θ between the vertex normal and the direction to
// the bone's nearest point: of two bones about as near, the one behind the surface heats the vertex (the
// spine behind the chest rather than the collarbone above it, the thigh under a hand resting on it rather
// than the fingers). normalAlignment 0 and heatConstant 1 are Baran & Popović's method; the defaults were
// chosen against artists' and designed skins (docs/EVALUATION.md, "Bone heat against an artist's skin").
struct HeatOptions {
  double heatConstant = 4.0;          // c; larger keeps each bone's weight closer to its own part
  float tieTolerance = 0.01f;         // relative distance within which bones share a vertex's heat source
  float minDistanceFraction = 1e-3f;  // floor of d_i as a fraction of the mesh's bounding-box diagonal
  float normalAlignment = 1.0f;       // exponent of |cos θ| in the apparent distance; 0: plain distance
  LaplacianOptions laplacian;
};

// Options of geodesic voxel binding: the mesh is voxelized (surface + interior, holes up to about
// 2 × closingRadius voxels closed), geodesic distances d run from every bone through the solid voxels, and
// weight = (1 / ((1 − alpha) d + alpha d²))^exponent with d in voxels.
struct VoxelOptions {
  int resolution = 128;   // voxels along the longest side of the bounding box
  int closingRadius = 2;  // voxels of dilation before the outside flood fill (closes holes)
  float alpha = 0.5f;     // Dionne & de Lasa's falloff blend between d and d²
  float exponent = 2.0f;  // power of the falloff
};

// Everything a weights computation can be asked: the method, the deforming joints, the post-processing
// (influence limit, pruning, smoothing) and each method's own options.
struct WeightsOptions {
  WeightsMethod method = WeightsMethod::kHeat;
  std::vector<int> joints;          // deforming skeleton joints; empty: every joint
  int influences = 4;               // per vertex, 4 or 8
  float pruneBelow = 0.01f;         // drop influences below this fraction of a vertex's total
  int smoothIterations = 0;         // neighbour-averaging passes after the method
  float smoothStrength = 0.5f;      // in (0, 1]
  float leafLengthFraction = 0.5f;  // a leaf joint's segment length as a fraction of its parent bone
  WeightsMethod heatFallback = WeightsMethod::kNearest;  // for a component heat cannot solve (not kHeat)
  NearestOptions nearest;
  HeatOptions heat;
  VoxelOptions voxel;
  // "heat weights" (per connected component: every 4096 vertices' heat sources, the factorization, the
  // solve of all bones), "voxel weights" (per bone) or "nearest weights" (start and end only), then
  // "finishing weights"; returning false cancels with kCancelled.
  ProgressCallback progress;
};

// What happened to one connected component of the mesh.
struct ComponentWeightsReport {
  int component = 0;  // index of the component (by first vertex)
  int vertexCount = 0;
  int triangleCount = 0;
  WeightsMethod method = WeightsMethod::kHeat;  // method that produced this component's weights
  bool fellBack = false;                        // true when `method` is not the requested one
  std::string note;                             // why it fell back, or a remark; empty when there is none
};

// The account a weights computation gives of itself: per component which method ran and why it fell back,
// plus warnings on the whole mesh (bones outside the volume, vertices nothing could reach).
struct WeightsReport {
  WeightsMethod requested = WeightsMethod::kHeat;
  std::vector<ComponentWeightsReport> components;
  std::vector<std::string> warnings;  // sentences

  int fallbackCount() const;
  // One sentence per fallback or note, then the warnings.
  std::vector<std::string> sentences() const;
};

}  // namespace rigforge
