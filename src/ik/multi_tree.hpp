#pragma once

#include <Eigen/Geometry>
#include <span>
#include <vector>

#include "rigforge/core/result.hpp"
#include "rigforge/core/skeleton.hpp"
#include "rigforge/ik/ik_armature.hpp"
#include "rigforge/ik/joint_constraint.hpp"

namespace rigforge {

// The joints of every chain of an armature as one tree (a forest when chains do not meet), in double
// precision: the working state of the multi-effector FABRIK and whole-armature Jacobian modes. Nodes are the
// chain joints plus any joint lying between two of them ("locked": carried along, never rotated), ordered
// parent before child. `bind` allocates; `load`, the edits and `store` do not.
//
// Positions are exact for the local TRS with scales; orientations are products of rotations (as ChainState).
class MultiTree {
 public:
  Status bind(const Skeleton& skeleton, const IkArmature& armature);

  // Reads the nodes' local transforms (and the frames above each tree root) from `pose` and computes frames.
  void load(const Pose& pose);
  // Writes every node's local rotation into `pose`.
  void store(Pose& pose) const;

  int nodeCount() const { return static_cast<int>(joint_.size()); }
  int parent(int node) const { return parent_[node]; }  // node index, -1 for a tree root
  bool locked(int node) const { return locked_[node]; }
  std::span<const int> children(int node) const {
    return {childList_.data() + childStart_[node], childList_.data() + childStart_[node + 1]};
  }
  int chainCount() const { return static_cast<int>(effector_.size()); }
  int effectorNode(int chain) const { return effector_[chain]; }
  // The nodes whose rotation moves chain `chain`'s effector: the effector first, then up to its tree root.
  std::span<const int> path(int chain) const {
    return {pathList_.data() + pathStart_[chain], pathList_.data() + pathStart_[chain + 1]};
  }

  // Model-space position, metres, and orientation of a node.
  const Eigen::Vector3d& position(int node) const { return position_[node]; }
  const Eigen::Quaterniond& worldRotation(int node) const { return worldRotation_[node]; }
  const Eigen::Quaterniond& parentWorldRotation(int node) const;
  const Eigen::Quaterniond& localRotation(int node) const { return localRotation_[node]; }
  // Distance from the node's parent to the node, metres (0 for a tree root).
  double boneLength(int node) const { return boneLength_[node]; }
  // The vector from a node to its child `child` under the node's current rotation, model space, metres.
  Eigen::Vector3d childOffset(int child) const;

  void setLocalRotation(int node, const Eigen::Quaterniond& rotation) {
    localRotation_[node] = rotation.normalized();
  }
  // Turns `node` by `delta` (model space, about the node) through its parent's current orientation; call
  // `updateNode` or `updateAll` before reading frames.
  void rotateWorld(int node, const Eigen::Quaterniond& delta);
  // Recomputes one node's frame from its parent's (or its base frame) and its local transform.
  void updateNode(int node);
  void updateAll();

  // Projects a node's local rotation onto its limits (frames not updated).
  void applyConstraints(int node);
  bool hasConstraints(int node) const { return !constraints_[node].empty(); }
  double maxConstraintViolation() const;

 private:
  struct Limit {
    JointConstraint constraint;
    Eigen::Vector3d boneAxis;  // the constrained bone's direction in the joint's rest frame
  };

  std::vector<int> joint_;   // skeleton index per node
  std::vector<int> parent_;  // node index per node, -1 for tree roots
  std::vector<char> locked_;
  std::vector<int> childStart_, childList_;
  std::vector<int> effector_;  // node per chain
  std::vector<int> pathStart_, pathList_;
  std::vector<int> ancestorStart_, ancestorList_;  // per node, skeleton joints above a tree root, root first
  std::vector<Eigen::Vector3d> localTranslation_, localScale_, position_;
  std::vector<Eigen::Quaterniond> localRotation_, restRotation_, worldRotation_, baseRotation_;
  std::vector<Eigen::Matrix3d> linear_, baseLinear_;
  std::vector<Eigen::Vector3d> basePosition_;
  std::vector<double> boneLength_;
  std::vector<std::vector<Limit>> constraints_;
};

}  // namespace rigforge
