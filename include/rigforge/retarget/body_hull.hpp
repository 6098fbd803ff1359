#pragma once

#include <span>
#include <vector>

#include "rigforge/core/character.hpp"
#include "rigforge/core/math.hpp"

namespace rigforge {

// Points of a target's body, each carried rigidly by one joint, that the floor steps test: a few extreme
// vertices per joint of the character's skin (and of meshes hanging from joints), or, for a bare skeleton,
// the joints themselves. `floor` is the height the body stands on in the pose the hull was made in: the
// lowest point of the skin along up, or for a bare skeleton its lowest joint (a bare skeleton has no soles).
struct BodyHull {
  std::vector<int> offsets;  // joints + 1 entries: joint j's points are points[offsets[j], offsets[j + 1])
  std::vector<Vec3> points;  // joint-local space, metres
  float floor = 0.0f;        // model space height along up of the ground under the pose, metres
  bool fromSkin = false;     // true when the points are mesh vertices

  int jointCount() const { return offsets.empty() ? 0 : static_cast<int>(offsets.size()) - 1; }
  std::span<const Vec3> pointsOf(int joint) const {
    return {
        points.data() + offsets[static_cast<size_t>(joint)],
        static_cast<size_t>(offsets[static_cast<size_t>(joint) + 1] - offsets[static_cast<size_t>(joint)])};
  }
};

// The hull of skeleton `skeletonIndex` of `character` in pose `pose` (local transforms, one per joint:
// usually the reference pose): per joint, the vertices whose strongest influence it is (or that hang from
// it rigidly), reduced to the extremes along 26 directions of the joint's frame; a joint without vertices
// gets its own origin. Without any mesh on the skeleton, the bare-skeleton hull described above.
BodyHull makeBodyHull(const Character& character, int skeletonIndex, std::span<const Transform> pose,
                      const Vec3& up = Vec3::UnitY());

// The lowest height along `up` (model space, metres) of joint `joint`'s hull points when the joint's
// model transform is `world`.
float lowestHullPoint(const BodyHull& hull, int joint, const Transform& world, const Vec3& up);

}  // namespace rigforge
