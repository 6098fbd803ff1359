#pragma once

#include <string>

#include "rigforge/core/math.hpp"
#include "rigforge/rig/body_frame.hpp"

namespace rigforge {

// Where rigCharacter puts its output and where the body stood. Riggers work in RigForge's frame (metres, +Y
// up, facing +Z, feet on y = 0 below the body's centre). By default the output stays where the input was:
// its vertices only get the unit and axis conversion (scaled to metres, and the axis nearest the body's up
// turned onto +Y by the quarter or half turn convertUnitsAndAxes makes: +Z up −90° about X, −Z up +90° about
// X, +X up +90° about Z, −X up −90° about Z, −Y up 180° about X), and the rig is carried from RigForge's
// frame to where the body stands and faces. Normalized, the output is RigForge's frame itself: the body is
// moved to the origin and turned to face +Z (and any tilt of its up from the axis is removed).
struct RigPlacement {
  bool normalized = false;
  Mat3 axes = Mat3::Identity();  // input axes → converted axes: a signed permutation taking up to +Y
  std::string upAxis = "+Y";     // the input axis nearest the body's up
  float metresPerUnit = 1.0f;    // input units → metres
  Transform toCanonical;         // input → RigForge's frame (MeshBodyFrame::toCanonical)
  Transform canonicalToOutput;   // rigid, RigForge's frame → output (identity when normalized)
  Vec3 standing = Vec3::Zero();  // converted space, metres: the floor point below the body's centre
  float turnDegrees = 0.0f;      // about +Y, from +Z to the body's facing, in converted space
  float tiltDegrees = 0.0f;      // between the body's up and +Y, in converted space

  // An input position in the output: converted, or in RigForge's frame when normalized.
  Vec3 toOutput(const Vec3& point) const;
  // The rotation input directions (normals, tangents) get on the way to the output.
  Mat3 directionsToOutput() const;
  // Where the body stood and what the output did with that, in one sentence.
  std::string sentence() const;
};

// The placement of a body whose frame was detected as `frame`.
RigPlacement placeRig(const MeshBodyFrame& frame, bool normalize);

}  // namespace rigforge
