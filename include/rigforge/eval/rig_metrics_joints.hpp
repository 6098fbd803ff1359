#pragma once

#include <optional>
#include <span>
#include <string>
#include <vector>

#include "rigforge/armature/canonical_joint.hpp"
#include "rigforge/armature/name_profile.hpp"
#include "rigforge/core/math.hpp"
#include "rigforge/core/skeleton.hpp"

namespace rigforge {

// One joint of an evaluated skeleton paired with the reference joint that stands for the same canonical
// joint (by name, through each skeleton's best-matching name profile).
struct JointPairing {
  int evaluated = -1;  // joint index in the evaluated skeleton
  int reference = -1;  // joint index in the reference skeleton
  CanonicalJoint joint = CanonicalJoint::kRoot;
};

// The canonical joint of every joint of `skeleton`, from the best-matching of `profiles` (nullopt for names
// that profile does not know, e.g. helpers and face bones).
std::vector<std::optional<CanonicalJoint>> canonicalJointsOf(
    const Skeleton& skeleton, std::span<const NameProfile> profiles = builtinNameProfiles());

// Pairs joints of two skeletons that name the same canonical joint, so a Mixamo-named fit compares with a
// Mixamo-, CMU- or BCN-named reference. Ordered by evaluated joint index; when a skeleton has two joints for
// one canonical joint, the first is used.
std::vector<JointPairing> pairJointsByName(const Skeleton& evaluated, const Skeleton& reference,
                                           std::span<const NameProfile> profiles = builtinNameProfiles());

// The position error of one paired joint.
struct JointErrorEntry {
  std::string name;           // evaluated joint name
  std::string referenceName;  // reference joint name
  CanonicalJoint joint = CanonicalJoint::kRoot;
  double error = 0.0;  // distance, metres
};

// Joint position error of an evaluated rig against a reference (ground truth or a reference rig), both in
// the same model space.
struct JointPositionError {
  int paired = 0;
  double mean = 0.0;         // metres, over paired joints
  double max = 0.0;          // metres
  double meanPercent = 0.0;  // mean / height × 100
  double maxPercent = 0.0;   // max / height × 100
  std::string worstJoint;    // evaluated name of the joint with the largest error, "" when none paired
  std::vector<JointErrorEntry> joints;         // per paired joint, in evaluated order
  std::vector<std::string> unpairedEvaluated;  // evaluated joints with no reference counterpart
  std::vector<std::string> unpairedReference;  // reference joints with a canonical joint the fit lacks
};

// Compares joint positions (model space, metres, one per skeleton joint) paired by name; `height` (metres)
// scales the percentages; `profiles` name the joints (add one for a convention no built-in profile knows).
// Unpaired reference joints list only those with a canonical joint (not helpers).
JointPositionError jointPositionError(const Skeleton& evaluated, std::span<const Vec3> evaluatedPositions,
                                      const Skeleton& reference, std::span<const Vec3> referencePositions,
                                      float height,
                                      std::span<const NameProfile> profiles = builtinNameProfiles());

// Moves the finger joints' entries (thumb1.L … pinky3.R) out of `all` into the result, and sums up both
// again (mean, max, worst joint; `height` in metres scales the percentages).
JointPositionError splitFingerJointErrors(JointPositionError& all, float height);

// RigNet's CD-J2J: the symmetric Chamfer distance between two joint sets, no pairing: the mean over `a` of
// the distance to the nearest joint of `b`, and the same from `b` to `a`, averaged. Metres; 0 when either
// set is empty.
double chamferJointDistance(std::span<const Vec3> a, std::span<const Vec3> b);

}  // namespace rigforge
