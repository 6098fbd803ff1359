#pragma once

#include <span>

#include "rigforge/core/math.hpp"
#include "rigforge/core/skeleton.hpp"
#include "rigforge/retarget/rest_alignment.hpp"

namespace rigforge {

// Step 2 for one frame (thesis Algorithm 3.20 in rotation form). Inputs and outputs are caller-owned spans,
// so the frame loop does not allocate; the job reads the source's model rotations of this frame and writes
// the target's local rotations. Per target joint k, parents first:
//   matched:    W_k = A·slerp(D_a, D_b, t)·A⁻¹ · C_k · R_k   with D_j = S_j · Sr_j⁻¹ (source model rotation
//               relative to its rest), A the body alignment, C_k the rest correction, R_k the target's rest
//               model rotation;
//   `rootJoint`: W = A·D_root·A⁻¹·R (its rotation through the body alignment, no rest correction);
//   unmatched:  W_k = W_parent · rest local rotation.
// The local rotation is then W_parent⁻¹·W_k. Translations and scales of `targetLocal` are not touched.
struct ImitationJob {
  std::span<const Quat> sourceModel;      // per source joint: model rotation this frame
  std::span<const Quat> sourceRestModel;  // per source joint: model rotation at rest
  std::span<Quat> sourceDelta;            // scratch per source joint: A·D_j·A⁻¹
  std::span<const int> targetParents;
  std::span<const Transform> targetRest;                 // per target joint: local rest transform
  std::span<const Quat> targetRestModel;                 // per target joint: model rotation at rest
  std::span<const JointCorrespondence> correspondences;  // per target joint
  Quat alignment = Quat::Identity();                     // A: source model space → target model space
  int targetRoot = -1;               // target joint that takes the source root's rotation (-1 none)
  int sourceRoot = -1;               // source joint it takes it from
  std::span<Quat> targetModel;       // output per target joint: model rotation
  std::span<Transform> targetLocal;  // output: rotations written, one per target joint

  void run() const;
};

}  // namespace rigforge
