#pragma once

#include "rigforge/core/math.hpp"

namespace rigforge {

// A character's own axes, as found on its skeleton (armature's BodyFrame) or on its surface (rig's
// MeshBodyFrame): which way is up, which way it faces, and its left, in the space they were found in.
// RigForge's canonical frame has them along +Y, +Z and +X; `toCanonical()` is the turn that gets there.
struct BodyAxes {
  Vec3 up = Vec3::UnitY();      // unit
  Vec3 facing = Vec3::UnitZ();  // unit, orthogonal to up: the direction the character looks
  Vec3 left = Vec3::UnitX();    // unit, up × facing (the character's left)

  // The rotation taking (left, up, facing) to (+X, +Y, +Z).
  Quat toCanonical() const;
  // A direction in the axes' space → canonical (rotation only): (left·d, up·d, facing·d).
  Vec3 directionToCanonical(const Vec3& direction) const {
    return Vec3(left.dot(direction), up.dot(direction), facing.dot(direction));
  }
};

}  // namespace rigforge
