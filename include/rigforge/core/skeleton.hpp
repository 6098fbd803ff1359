#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "rigforge/core/math.hpp"
#include "rigforge/core/result.hpp"

namespace rigforge {

inline constexpr int kNoParent = -1;

// A joint hierarchy stored as flat arrays in parent-before-child order (every joint's parent has a smaller
// index), with unique names and one local rest transform per joint. Several roots are allowed: a glTF node
// graph with a mesh node beside the armature, or two characters, is one Skeleton with several roots. Inverse
// bind matrices are not here: they belong to a Skin.
struct Skeleton {
  std::string name;
  std::vector<std::string> jointNames;  // unique, non-empty
  std::vector<int> parents;             // index of each joint's parent, kNoParent for roots
  std::vector<Transform> restPose;      // local rest transform of each joint, in its parent's space, metres

  int jointCount() const { return static_cast<int>(parents.size()); }
  bool empty() const { return parents.empty(); }

  // Appends a joint and returns its index. `parent` must be kNoParent or an existing joint.
  int addJoint(std::string jointName, int parent, const Transform& rest = {});

  // Index of the joint called `jointName`, or -1.
  int findJoint(std::string_view jointName) const;

  // Direct children of `joint`, in index order.
  std::vector<int> children(int joint) const;

  // Number of ancestors of `joint` (0 for a root).
  int depth(int joint) const;

  // Checks the invariants: equal array sizes, parent-before-child order, unique non-empty names, finite rest
  // transforms with unit quaternions. The error names the first offending joint.
  Status validate() const;
};

// The transforms of every joint of one skeleton at one instant, in each joint's parent space (local). A Pose
// is what clip sampling writes, IK solvers edit and forward kinematics reads.
struct Pose {
  std::vector<Transform> local;  // one per joint, in the parent's space, metres

  static Pose rest(const Skeleton& skeleton) { return Pose{skeleton.restPose}; }
  int jointCount() const { return static_cast<int>(local.size()); }
};

}  // namespace rigforge
