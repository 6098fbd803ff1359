#include "rigforge/eval/rig_metrics_joints.hpp"

#include <algorithm>
#include <limits>

#include "rigforge/armature/name_profile.hpp"

namespace rigforge {

namespace {

// For each canonical joint, the first joint of `canonical` naming it, -1 when none does.
std::vector<int> firstJointPerCanonical(const std::vector<std::optional<CanonicalJoint>>& canonical) {
  std::vector<int> first(kCanonicalJointCount, -1);
  for (size_t j = 0; j < canonical.size(); ++j) {
    if (!canonical[j]) continue;
    int& slot = first[static_cast<size_t>(*canonical[j])];
    if (slot < 0) slot = static_cast<int>(j);
  }
  return first;
}

double meanNearestJointDistance(std::span<const Vec3> from, std::span<const Vec3> to) {
  double sum = 0.0;
  for (const Vec3& p : from) {
    double nearest = std::numeric_limits<double>::infinity();
    for (const Vec3& q : to) nearest = std::min(nearest, static_cast<double>((p - q).norm()));
    sum += nearest;
  }
  return sum / static_cast<double>(from.size());
}

}  // namespace

std::vector<std::optional<CanonicalJoint>> canonicalJointsOf(const Skeleton& skeleton,
                                                             std::span<const NameProfile> profiles) {
  ProfileMatch match = detectNameProfile(skeleton, {}, 0.0f, profiles);
  match.canonical.resize(static_cast<size_t>(skeleton.jointCount()));
  return match.canonical;
}

std::vector<JointPairing> pairJointsByName(const Skeleton& evaluated, const Skeleton& reference,
                                           std::span<const NameProfile> profiles) {
  const std::vector<std::optional<CanonicalJoint>> evaluatedCanonical =
      canonicalJointsOf(evaluated, profiles);
  const std::vector<int> evaluatedFirst = firstJointPerCanonical(evaluatedCanonical);
  const std::vector<int> referenceFirst = firstJointPerCanonical(canonicalJointsOf(reference, profiles));
  std::vector<JointPairing> pairs;
  for (size_t j = 0; j < evaluatedCanonical.size(); ++j) {
    if (!evaluatedCanonical[j]) continue;
    const size_t c = static_cast<size_t>(*evaluatedCanonical[j]);
    if (evaluatedFirst[c] != static_cast<int>(j) || referenceFirst[c] < 0) continue;
    pairs.push_back(JointPairing{static_cast<int>(j), referenceFirst[c], *evaluatedCanonical[j]});
  }
  return pairs;
}

namespace {

// Mean, max and worst joint of the entries.
void summarizeEntries(JointPositionError& result, float height) {
  result.paired = static_cast<int>(result.joints.size());
  result.mean = 0.0;
  result.max = 0.0;
  result.worstJoint.clear();
  for (const JointErrorEntry& entry : result.joints) {
    result.mean += entry.error;
    if (entry.error >= result.max) {
      result.max = entry.error;
      result.worstJoint = entry.name;
    }
  }
  if (result.paired > 0) result.mean /= result.paired;
  if (height > 0.0f) {
    result.meanPercent = 100.0 * result.mean / height;
    result.maxPercent = 100.0 * result.max / height;
  }
}

}  // namespace

JointPositionError splitFingerJointErrors(JointPositionError& all, float height) {
  JointPositionError fingers;
  std::vector<JointErrorEntry> rest;
  for (JointErrorEntry& entry : all.joints)
    (isFingerJoint(entry.joint) ? fingers.joints : rest).push_back(std::move(entry));
  all.joints = std::move(rest);
  summarizeEntries(all, height);
  summarizeEntries(fingers, height);
  return fingers;
}

JointPositionError jointPositionError(const Skeleton& evaluated, std::span<const Vec3> evaluatedPositions,
                                      const Skeleton& reference, std::span<const Vec3> referencePositions,
                                      float height, std::span<const NameProfile> profiles) {
  JointPositionError result;
  const std::vector<JointPairing> pairs = pairJointsByName(evaluated, reference, profiles);
  std::vector<bool> evaluatedPaired(static_cast<size_t>(evaluated.jointCount()), false);
  std::vector<bool> canonicalPaired(kCanonicalJointCount, false);
  for (const JointPairing& pair : pairs) {
    if (static_cast<size_t>(pair.evaluated) >= evaluatedPositions.size() ||
        static_cast<size_t>(pair.reference) >= referencePositions.size())
      continue;
    const double error = (evaluatedPositions[static_cast<size_t>(pair.evaluated)] -
                          referencePositions[static_cast<size_t>(pair.reference)])
                             .norm();
    result.joints.push_back(JointErrorEntry{evaluated.jointNames[static_cast<size_t>(pair.evaluated)],
                                            reference.jointNames[static_cast<size_t>(pair.reference)],
                                            pair.joint, error});
    evaluatedPaired[static_cast<size_t>(pair.evaluated)] = true;
    canonicalPaired[static_cast<size_t>(pair.joint)] = true;
  }
  summarizeEntries(result, height);
  for (size_t j = 0; j < evaluatedPaired.size(); ++j) {
    if (!evaluatedPaired[j]) result.unpairedEvaluated.push_back(evaluated.jointNames[j]);
  }
  const std::vector<std::optional<CanonicalJoint>> referenceCanonical =
      canonicalJointsOf(reference, profiles);
  for (size_t j = 0; j < referenceCanonical.size(); ++j) {
    if (!referenceCanonical[j] || canonicalPaired[static_cast<size_t>(*referenceCanonical[j])]) continue;
    canonicalPaired[static_cast<size_t>(*referenceCanonical[j])] = true;
    result.unpairedReference.push_back(reference.jointNames[j]);
  }
  return result;
}

double chamferJointDistance(std::span<const Vec3> a, std::span<const Vec3> b) {
  if (a.empty() || b.empty()) return 0.0;
  return 0.5 * (meanNearestJointDistance(a, b) + meanNearestJointDistance(b, a));
}

}  // namespace rigforge
