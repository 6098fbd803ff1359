#pragma once

#include <Eigen/Geometry>
#include <vector>

#include "rigforge/core/result.hpp"
#include "rigforge/core/skeleton.hpp"
#include "rigforge/ik/ik_chain.hpp"
#include "rigforge/ik/ik_target.hpp"
#include "rigforge/ik/solve_types.hpp"

namespace rigforge {

// The working copy of one chain that every solver edits: the chain joints' local rotations and their
// model-space positions and orientations, in double precision. `bind` allocates once per chain; `load`,
// the rotation edits and `store` never allocate, so a solver built on it can run every frame.
//
// Model-space frames are computed exactly from the local TRS (scale included) for positions; orientations are
// the product of the rotations along the hierarchy (the rotation part of the frame when scales are uniform).
// A model-space rotation applied to a joint is turned into a local rotation through its parent's orientation.
// When every scale on the way is uniform (the usual case) the frames are similarities, kept as a rotation, a
// scale and a position per joint, which is several times cheaper than the general 3 × 3 products; the frame
// above the chain root is kept between loads while the ancestors' transforms in the pose stay the same.
class ChainState {
 public:
  // Checks the chain (validateChain) and sizes the scratch for it. Keeps a copy of the chain's constraints.
  Status bind(const Skeleton& skeleton, const IkChain& chain);

  // Reads the chain's local transforms and its ancestors' (for the frame above the chain root) from `pose`,
  // which must have one transform per skeleton joint, and computes every chain joint's model frame.
  // The ancestors' frame is recomputed only when one of their transforms changed since the last load.
  void load(const Pose& pose);
  // Writes the chain joints' local rotations (normalized, float) into `pose`; nothing else is touched.
  void store(Pose& pose) const;

  int size() const { return static_cast<int>(joints_.size()); }
  int effector() const { return size() - 1; }
  int skeletonJoint(int i) const { return joints_[i]; }

  // Model-space position of chain joint `i`, metres.
  const Eigen::Vector3d& position(int i) const { return position_[i]; }
  const Eigen::Vector3d& effectorPosition() const { return position_.back(); }
  // Model-space orientation of chain joint `i` and of the frame its local rotation is expressed in.
  const Eigen::Quaterniond& worldRotation(int i) const { return worldRotation_[i]; }
  const Eigen::Quaterniond& parentWorldRotation(int i) const {
    return i == 0 ? baseRotation_ : worldRotation_[i - 1];
  }
  const Eigen::Quaterniond& effectorRotation() const { return worldRotation_.back(); }

  // Local (parent-space) rotation of chain joint `i` and its rest rotation from the skeleton.
  const Eigen::Quaterniond& localRotation(int i) const { return localRotation_[i]; }
  const Eigen::Quaterniond& restRotation(int i) const { return restRotation_[i]; }
  // Sets the local rotation of joint `i` (normalized here); call `updateFrom(i)` before reading frames.
  void setLocalRotation(int i, const Eigen::Quaterniond& rotation);
  // Turns joint `i` by `delta`, a rotation in model space about the joint's own position, and updates the
  // frames of joints i..effector.
  void rotateWorld(int i, const Eigen::Quaterniond& delta);
  // Recomputes the model frames of joints i..effector from the local rotations.
  void updateFrom(int i);

  // Distance from joint `i` to joint `i + 1`, metres (fixed by translations and scales, not by rotations).
  double boneLength(int i) const { return boneLength_[i]; }
  // Sum of the bone lengths: the farthest the effector can be from the chain root.
  double reach() const { return reach_; }
  // Unit direction from joint `i` to its chain child in joint i's own space (+Y for the effector or a
  // zero-length bone): the twist axis of its constraints.
  const Eigen::Vector3d& boneAxis(int i) const { return boneAxis_[i]; }

  // Limits on chain joint `i`, in application order (empty when the joint is free).
  const std::vector<JointConstraint>& constraints(int i) const { return constraints_[i]; }
  bool hasConstraints() const { return constrained_; }
  // Projects joint i's local rotation onto its limits (does not update frames).
  void applyConstraints(int i);
  // The largest violation of any limit in the chain, radians.
  double maxConstraintViolation() const;

  // Checks a solve's inputs: the pose has one transform per skeleton joint and the target is valid.
  Status checkInputs(const Pose& pose, const IkTarget& target) const;
  // Measures the current frames against `target`: errors, converged (per `parameters`) and reachable.
  SolveResult measure(const IkTarget& target, const SolveParameters& parameters, int iterations) const;
  // Position error plus orientation error × its weight: the quantity solvers drive to zero and whose
  // progress decides a stall.
  double weightedError(const IkTarget& target) const;

 private:
  // Reads the frame above the chain root from the ancestors' transforms in `pose`, unless they are the ones
  // of the last load.
  void loadBase(const Pose& pose);
  void updateSimilarFrom(int i);
  void updateAffineFrom(int i);

  std::vector<int> joints_;
  std::vector<int> ancestors_;                               // joints above the chain root, root-most first
  int jointCount_ = 0;                                       // joints in the skeleton, the expected pose size
  Eigen::Matrix4d baseFrame_ = Eigen::Matrix4d::Identity();  // model frame of the chain root's parent
  Eigen::Quaterniond baseRotation_ = Eigen::Quaterniond::Identity();
  double baseScale_ = 1.0;               // uniform scale of the base frame (when baseUniform_)
  bool baseUniform_ = true;              // every ancestor's scale is uniform
  bool baseLoaded_ = false;              // ancestorPose_ holds the transforms the base frame came from
  std::vector<Transform> ancestorPose_;  // per ancestor, the local transform of the last load
  bool uniform_ = true;                  // base and chain scales uniform: frames are similarities
  std::vector<Eigen::Vector3d> localTranslation_;  // per chain joint, parent space, metres
  std::vector<Eigen::Vector3d> localScale_;        // per chain joint
  std::vector<Eigen::Quaterniond> localRotation_;
  std::vector<Eigen::Quaterniond> restRotation_;
  std::vector<Eigen::Matrix3d> linear_;  // per chain joint, model-space R·S product (general path only)
  std::vector<double> worldScale_;       // per chain joint, model-space uniform scale (similarity path)
  std::vector<Eigen::Quaterniond> worldRotation_;
  std::vector<Eigen::Vector3d> position_;  // model space, metres
  std::vector<double> boneLength_;
  std::vector<Eigen::Vector3d> boneAxis_;
  std::vector<std::vector<JointConstraint>> constraints_;
  bool constrained_ = false;
  double reach_ = 0.0;
};

}  // namespace rigforge
