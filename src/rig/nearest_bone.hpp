#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include "bone_segments.hpp"
#include "rigforge/rig/bone_visibility.hpp"
#include "rigforge/rig/weights_options.hpp"
#include "weights_table.hpp"

namespace rigforge {

// Distances from one vertex to every bone, sorted, with the visibility test on demand: the shared first step
// of nearest-bone and bone-heat weights. Holds its scratch so that one query serves a whole mesh without
// allocating per vertex.
class NearestBoneQuery {
 public:
  // `bvh` may be null (every bone is then visible). `epsilon` (metres) is the length near the vertex in which
  // hits are ignored, so the vertex's own surface does not hide the bone.
  NearestBoneQuery(const BoneSet& bones, const TriangleBvh* bvh, float epsilon);

  // Measures the distances from `point` to every bone and orders the bones nearest first (ties by index).
  // With `normalAlignment` > 0 the order is by apparent distance: the distance divided by
  // max(|cos θ|, 0.1)^normalAlignment, θ the angle between the unit `normal` and the direction to the bone's
  // nearest point, so that of two bones about as near, the one behind the surface comes first.
  void measure(const Vec3& point, const Vec3& normal = Vec3::Zero(), float normalAlignment = 0.0f);
  std::span<const float> distances() const { return distance_; }          // per bone, metres
  std::span<const float> apparentDistances() const { return apparent_; }  // per bone, metres (the order's)
  std::span<const int> order() const { return order_; }                   // bones, apparently nearest first

  // True when the segment from the measured point to the nearest point of `bone` stays off the mesh
  // (`vertex` is the point's vertex index in the BVH's mesh, or UINT32_MAX).
  bool visible(int bone, std::uint32_t vertex) const;

 private:
  const BoneSet& bones_;
  const TriangleBvh* bvh_;
  float epsilon_;
  Vec3 point_ = Vec3::Zero();
  std::vector<float> distance_;
  std::vector<float> apparent_;
  std::vector<Vec3> closest_;
  std::vector<int> order_;
};

// Nearest-bone baseline: fills `table` (#positions by #bones) with weights ∝ (d_min / d)^falloffPower (or
// one weight on the nearest bone when rigid). With visibility on, bones hidden from the vertex are left out
// unless none is visible. `globalIds` maps each position to its vertex index in the BVH's mesh (empty: the
// identity). Returns the number of vertices that saw no bone.
int computeNearestWeights(std::span<const Vec3> positions, std::span<const std::uint32_t> globalIds,
                          const BoneSet& bones, const TriangleBvh* bvh, const NearestOptions& options,
                          float epsilon, WeightTable& table);

}  // namespace rigforge
