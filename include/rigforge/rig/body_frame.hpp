#pragma once

#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "rigforge/core/body_axes.hpp"
#include "rigforge/core/math.hpp"
#include "rigforge/core/result.hpp"
#include "rigforge/core/up_axis.hpp"

namespace rigforge {

struct MeshBodyFrameOptions {
  std::optional<UpAxis> up;  // the mesh axis that is up, when the caller knows it; nullopt detects it
  std::uint32_t seed = 1;    // for the surface samples of the mirror and slab tests
  int samples = 6000;        // area-weighted surface samples
};

// The body's own axes found on a static mesh, in the mesh's space and units: what a rigger needs to bring
// any scan to RigForge's frame (metres, +Y up, facing +Z, left = +X, feet on y = 0). `meshToCanonical()` is
// that change. Confidences are in [0, 1]: near 0 means the rule that picked the axis or its sign was close to
// a tie, and the notes say which cue decided.
struct MeshBodyFrame : BodyAxes {
  Vec3 origin = Vec3::Zero();      // floor centre below the area centroid, mesh units
  float height = 0.0f;             // extent along `up`, mesh units
  float metresPerUnit = 1.0f;      // scale that brings the height into 1.4–2.1 m
  std::string unit = "m";          // "m", "cm", "mm", "inch", "dm", "ft", or "rescaled"
  float upConfidence = 0.0f;       // axis choice and sign of `up`
  float facingConfidence = 0.0f;   // sign of `facing`
  float symmetryError = 0.0f;      // mean mirror distance across the left-right plane / height
  std::vector<std::string> notes;  // one sentence per decision

  // Mesh space → canonical space: x' = metresPerUnit · R · (x − origin), R taking (left, up, facing) to
  // (+X, +Y, +Z).
  Transform meshToCanonical() const;
  // Height in metres.
  float heightMetres() const { return height * metresPerUnit; }
};

// Detects the frame of a standing humanoid from its surface (triangles of the body components only):
// 1. area-weighted PCA; the front-back axis is the thinnest one (a standing body is never deepest front to
//    back, and in a T-pose the arm span matches the height, so the longest axis alone is ambiguous);
// 2. of the other two, the left-right axis is the one whose mirror plane through the centroid maps the
//    surface samples closest onto the surface, and up is the remaining one;
// 3. up's sign: two legs leave the middle of a slab near the feet empty while the head fills the middle of
//    the slab near the top (fallback: the area centroid lies above mid-height);
// 4. facing's sign: the feet reach forward of the shins (fallback: the nose and face ahead of the skull);
// 5. the unit: the first of m, cm, mm, inch, dm, ft giving a height in 1.4–2.1 m closest to 1.7 m, else a
//    rescale to 1.75 m, with a note.
// With `options.up`, up is that mesh axis and only steps 2, 4 and 5 run. Errors: no triangle, non-finite
// positions, an index out of range, or zero total area.
Result<MeshBodyFrame> detectMeshBodyFrame(std::span<const Vec3> positions,
                                          std::span<const std::uint32_t> indices,
                                          const MeshBodyFrameOptions& options = {});

}  // namespace rigforge
