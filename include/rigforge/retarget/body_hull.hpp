#pragma once

#include <array>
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
  // One point, skinned: up to four joints, each with its weight and the point in that joint's space.
  struct Point {
    std::array<int, 4> joints = {0, 0, 0, 0};
    std::array<float, 4> weights = {1.0f, 0.0f, 0.0f, 0.0f};  // summing to one
    std::array<Vec3, 4> local = {Vec3::Zero(), Vec3::Zero(), Vec3::Zero(),
                                 Vec3::Zero()};  // in each joint's space, m
  };
  std::vector<int> offsets;   // joints + 1 entries: joint j's points are points[offsets[j], offsets[j + 1])
  std::vector<Point> points;  // grouped by their strongest joint
  float floor = 0.0f;         // model space height along up of the ground under the pose, metres
  bool fromSkin = false;      // true when the points are mesh vertices

  int jointCount() const { return offsets.empty() ? 0 : static_cast<int>(offsets.size()) - 1; }
  std::span<const Point> pointsOf(int joint) const {
    return {
        points.data() + offsets[static_cast<size_t>(joint)],
        static_cast<size_t>(offsets[static_cast<size_t>(joint) + 1] - offsets[static_cast<size_t>(joint)])};
  }
};

// The hull of skeleton `skeletonIndex` of `character` in pose `pose` (local transforms, one per joint:
// usually the reference pose): per joint, the vertices whose strongest influence it is (or that hang from
// it rigidly), reduced to the extremes along 26 directions of the joint's frame and of the model's in that
// pose, each kept
// with its four strongest influences so that it follows the skin; a joint without vertices gets its own
// origin. Without any mesh on the skeleton, the bare-skeleton hull described above.
BodyHull makeBodyHull(const Character& character, int skeletonIndex, std::span<const Transform> pose,
                      const Vec3& up = Vec3::UnitY());

// Heights along an up axis of hull points skinned by one pose: `measure` keeps, per joint of the pose's model
// transforms, its height (translation·up) and the up axis in its scaled frame (S·Rᵀ·up), so that a point's
// height is one dot product per influence (Σ wᵢ·(hᵢ + lᵢ·aᵢ)) rather than a rotation; `lowest` is then the
// lowest height (model space, metres) of a joint's hull points. No allocation after the first measure.
class HullHeights {
 public:
  void measure(std::span<const Transform> world, const Vec3& up);
  float lowest(const BodyHull& hull, int joint) const;

 private:
  std::vector<Vec4> axes_;  // per joint: (S·Rᵀ·up, translation·up)
};

}  // namespace rigforge
