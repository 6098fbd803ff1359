#pragma once

#include <span>
#include <vector>

#include "rigforge/core/skeleton.hpp"
#include "rigforge/retarget/body_hull.hpp"

namespace rigforge {

// Step 5's floor guard for one limb (an arm or a leg of three joints or more), run after its IK solve: when
// a hull point carried by the limb's upper joints (thigh and shin, upper arm and forearm) is below the
// floor, the limb turns about the line from its root to its effector (the swivel, which leaves the effector
// where the solve put it, and its model rotation too) by the smallest angle that brings every such point
// onto or above the floor; when no angle does, by the angle that brings the lowest point highest. A point's
// height is a sinusoid of the swivel angle (K + B·cos θ + C·sin θ), so the search evaluates three numbers per
// point and angle. `bind` allocates; `apply` does not.
class LimbFloorGuard {
 public:
  // `joints` root → effector; the points are those of `hull` grouped under every joint but the effector.
  void bind(const BodyHull& hull, std::span<const int> parents, std::span<const int> joints);

  // Guards the limb in `pose` (local transforms). `world` holds the model transforms of every joint outside
  // the limb this frame (the limb's own are recomputed from `pose`); `floor` is a height along `up`
  // (target model space, metres). Returns the swivel angle applied, radians (0 when nothing was under).
  float apply(Pose& pose, std::span<const Transform> world, const Vec3& up, float floor);

 private:
  struct Sinusoid {
    float k = 0.0f, b = 0.0f, c = 0.0f;  // height(θ) = k + b·cos θ + c·sin θ, metres
  };

  // Lowest height over the points at swivel angle `angle`.
  float lowestAt(float angle) const;

  const BodyHull* hull_ = nullptr;
  std::vector<int> joints_;            // root → effector
  int rootParent_ = -1;                // the root's parent joint, or kNoParent
  std::vector<int> chainIndex_;        // per skeleton joint: its index in joints_, or -1
  std::vector<int> points_;            // indices into hull_->points grouped under the swivelled joints
  std::vector<float> reach_;           // per joint of joints_: how far its points reach from it, metres
  std::vector<Transform> chainWorld_;  // scratch: model transforms of joints_ this frame
  std::vector<Sinusoid> sinusoids_;    // scratch: one per entry of points_
};

}  // namespace rigforge
