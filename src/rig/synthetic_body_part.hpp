#pragma once

#include <algorithm>
#include <utility>

#include "rigforge/core/math.hpp"

namespace rigforge {

// One piece of the implicit body: a tapered capsule (radius ra at a to rb at b) or an axis-aligned
// ellipsoid (centre a, semi-axes `radii`), optionally squashed by `flatten` along the unit axis `flatAxis`.
struct BodyPart {
  bool ellipsoid = false;
  Vec3 a = Vec3::Zero();          // capsule start or ellipsoid centre, metres
  Vec3 b = Vec3::Zero();          // capsule end, metres
  float ra = 0.0f, rb = 0.0f;     // capsule radii at a and b, metres
  Vec3 radii = Vec3::Ones();      // ellipsoid semi-axes, metres
  Vec3 flatAxis = Vec3::UnitZ();  // capsule squash axis (unit)
  float flatten = 1.0f;           // capsule extent along flatAxis relative to its radius (≤ 1)
  int joint = 0;                  // the skeleton joint that moves this part in the reference skin
  int nextJoint = -1;             // a capsule spanning two bones: the joint that moves it beyond `split`
  Vec3 split = Vec3::Zero();      // that joint's position, metres
  bool finger = false;            // a finger's phalanx: joined to the rest over a short blend, not fused
  float skinBlend = 0.0f;         // metres the reference skin blends this part over; 0 for the body's
  bool jointEnds = false;         // the reference skin ends this capsule at its joints, not its round caps

  // An approximate signed distance (metres; exact for an unsquashed capsule of constant radius).
  float distance(const Vec3& p) const {
    if (ellipsoid) {
      const Vec3 q = (p - a).cwiseQuotient(radii);
      return (q.norm() - 1.0f) * radii.minCoeff();
    }
    Vec3 d = p - a;
    d += (1.0f / flatten - 1.0f) * flatAxis.dot(d) * flatAxis;
    const Vec3 ab = b - a;
    const float h = std::clamp(d.dot(ab) / ab.squaredNorm(), 0.0f, 1.0f);
    return (d - h * ab).norm() * flatten - (ra + h * (rb - ra)) * flatten;
  }

  // The distance the reference skin blends parts by (metres): a squashed capsule's distance in its unsquashed
  // space, which `distance` scales down in every direction (so a hand would reach far up the forearm).
  // A capsule with jointEnds measures a point beyond an end by how far it lies beyond (a finger's next
  // phalanx, which its round cap would reach into, is not part of it).
  float skinDistance(const Vec3& p) const {
    if (ellipsoid) return distance(p);
    if (!jointEnds) return distance(p) / flatten;
    const Vec3 ab = b - a;
    const float length = ab.norm();
    const float along = (p - a).dot(ab) / length;
    const float beyond = std::max(-along, along - length);
    const float h = std::clamp(along / length, 0.0f, 1.0f);
    const float radial = (p - a - (along / length) * ab).norm() - (ra + h * (rb - ra));
    return std::max(radial, beyond);
  }

  // Bounding box corners, metres.
  std::pair<Vec3, Vec3> bounds() const {
    if (ellipsoid) return {a - radii, a + radii};
    const float r = std::max(ra, rb);
    return {a.cwiseMin(b) - Vec3::Constant(r), a.cwiseMax(b) + Vec3::Constant(r)};
  }
};

}  // namespace rigforge
