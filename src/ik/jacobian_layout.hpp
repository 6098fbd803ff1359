#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <vector>

#include "chain_state.hpp"
#include "rigforge/core/skeleton.hpp"
#include "rigforge/ik/ik_target.hpp"

namespace rigforge {

// Rows of the Jacobian of one end effector: 3 position rows, then 3 orientation rows when the target has an
// orientation. Storage is always 6 rows; a position-only system uses the top 3.
using JacobianMatrix = Eigen::Matrix<double, 6, Eigen::Dynamic>;
using TaskVector = Eigen::Matrix<double, 6, 1>;

// The degrees of freedom of one chain joint in the Jacobian: three columns (rotations about the model X, Y
// and Z axes through the joint) for a free, ball-socket or twist-limited joint, or one column (its hinge
// axis) for a hinge joint, together with that hinge's limits.
struct JacobianJoint {
  int firstColumn = 0;                                  // column of the joint's first degree of freedom
  int columnCount = 3;                                  // 3 (model axes) or 1 (hinge axis)
  Eigen::Vector3d hingeAxis = Eigen::Vector3d::Zero();  // unit, in the joint's rest frame (hinge only)
  double minAngle = 0.0;                                // hinge limits on the rest-relative angle, radians
  double maxAngle = 0.0;
};

// How a chain's joints map onto the columns of its Jacobian (Buss 2004: one column per rotational degree of
// freedom, its entry the rotation axis × the lever arm to the effector). Built once in bind from the chain's
// constraints; every per-iteration function here works on bind-sized storage and never allocates.
class JacobianLayout {
 public:
  // Assigns columns to the joints of `state` (bound to a chain of `skeleton`). A joint with a hinge limit
  // gets its hinge axis only.
  void build(const ChainState& state, const Skeleton& skeleton);
  // Reads the scales of the chain and of the joints above it from `pose` (the pose `state` was loaded from).
  // With non-uniform scales a turn of a joint does not move its subtree rigidly, and `fill` then uses the
  // exact columns M·[b]×·M⁻¹·(p_effector − p_joint) (M the parent's model-space linear frame, b the turn axis
  // in the parent's rotation frame) instead of a × (p_effector − p_joint).
  void loadScales(const Pose& pose);
  // Whether the last `loadScales` found a non-uniform scale.
  bool nonUniform() const { return nonUniform_; }

  int columns() const { return columns_; }
  int jointCount() const { return static_cast<int>(joints_.size()); }
  const JacobianJoint& joint(int i) const { return joints_[i]; }
  bool isHinge(int i) const { return joints_[i].columnCount == 1; }

  // Model-space unit axis of column `c` (0 .. columnCount-1) of chain joint `i` in the current frames.
  Eigen::Vector3d axis(const ChainState& state, int i, int c) const;
  // The rest-relative angle of hinge joint `i` about its axis, radians in [-π, π].
  double hingeAngle(const ChainState& state, int i) const;

  // Fills the top `rows` rows (3: position, 6: position and orientation) of `jacobian` (6 × columns()):
  // position rows ∂p_effector/∂θ × positionWeight, metres per radian; orientation rows ∂ω_effector/∂θ ×
  // orientationWeight. Columns listed in `dropped` (non-zero entries) are zeroed.
  void fill(const ChainState& state, int rows, double positionWeight, double orientationWeight,
            const Eigen::VectorXi& dropped, JacobianMatrix& jacobian) const;

  // Turns every joint by its step: `step` (columns()) holds model-space rotation angles per column,
  // radians, all taken in the current frames (a linearised update). Updates the frames from joint 0.
  void apply(ChainState& state, const Eigen::VectorXd& step) const;

  // The largest rotation any single joint makes under `step`, radians.
  double largestJointAngle(const Eigen::VectorXd& step) const;

  // Marks in `dropped` the hinge joints at a limit (within `slack` rad) that `step` pushes further out;
  // returns whether any column was newly marked.
  bool markPinnedHinges(const ChainState& state, const Eigen::VectorXd& step, double slack,
                        Eigen::VectorXi& dropped) const;

 private:
  std::vector<JacobianJoint> joints_;
  int columns_ = 0;
  std::vector<int> skeletonJoints_;      // per chain joint, its skeleton index
  std::vector<int> ancestors_;           // skeleton joints above the chain root, root-most first
  std::vector<Eigen::Vector3d> scales_;  // per chain joint, local scale (non-uniform case only)
  Eigen::Matrix3d baseLinear_ = Eigen::Matrix3d::Identity();  // model linear frame above the chain root
  bool nonUniform_ = false;  // some scale in or above the chain is non-uniform
};

// The error the Jacobian step drives to zero, weighted like the Jacobian rows: rows 0-2 (target − effector)
// × positionWeight, shortened to at most `maxPositionStep` metres; rows 3-5 (when the target has an
// orientation) the model-space rotation vector from the effector's orientation to the target's ×
// orientationWeight, shortened to at most `maxOrientationStep` radians before weighting. Returns the number
// of rows used (3 or 6); unused rows are zero.
int taskError(const ChainState& state, const IkTarget& target, double maxPositionStep,
              double maxOrientationStep, TaskVector& error);

// Stretches the chain straight from its root towards `point` (model space): each joint from the root on is
// turned by the minimal rotation that lays its bone along the root-to-point direction, so each keeps its
// twist. Zero-length bones are left as they are. Does nothing when `point` is at the root.
void straightenTowards(ChainState& state, const Eigen::Vector3d& point);

// Turns the effector joint (the last one) by the minimal rotation onto `orientation` (model space): the
// effector's orientation moves nothing else in the chain.
void orientEffector(ChainState& state, const Eigen::Quaterniond& orientation);

}  // namespace rigforge
