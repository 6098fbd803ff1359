#include "rigforge/eval/rig_metrics_symmetry.hpp"

#include <algorithm>
#include <optional>
#include <string_view>
#include <utility>

#include "rigforge/eval/rig_metrics_joints.hpp"

namespace rigforge {

namespace {

// (left joint, right joint) index pairs: canonical joints whose text form ends in ".L" with a ".R" partner.
std::vector<std::pair<int, int>> mirroredJointPairs(const Skeleton& skeleton) {
  const std::vector<std::optional<CanonicalJoint>> canonical = canonicalJointsOf(skeleton);
  std::vector<int> jointOf(kCanonicalJointCount, -1);
  for (size_t j = 0; j < canonical.size(); ++j) {
    if (canonical[j] && jointOf[static_cast<size_t>(*canonical[j])] < 0)
      jointOf[static_cast<size_t>(*canonical[j])] = static_cast<int>(j);
  }
  std::vector<std::pair<int, int>> pairs;
  for (int c = 0; c < kCanonicalJointCount; ++c) {
    const std::string_view text = toString(static_cast<CanonicalJoint>(c));
    if (jointOf[c] < 0 || !text.ends_with(".L")) continue;
    std::string partner(text);
    partner.back() = 'R';
    const std::optional<CanonicalJoint> right = parseCanonicalJoint(partner);
    if (right && jointOf[static_cast<size_t>(*right)] >= 0)
      pairs.emplace_back(jointOf[c], jointOf[static_cast<size_t>(*right)]);
  }
  return pairs;
}

}  // namespace

SymmetryError symmetryError(const Skeleton& skeleton, std::span<const Vec3> positions, float height,
                            const MirrorPlane& plane) {
  SymmetryError result;
  const Vec3 n = plane.normal.normalized();
  double sum = 0.0;
  for (const auto& [left, right] : mirroredJointPairs(skeleton)) {
    if (static_cast<size_t>(std::max(left, right)) >= positions.size()) continue;
    const Vec3& r = positions[static_cast<size_t>(right)];
    const Vec3 mirrored = r - 2.0f * (n.dot(r) - plane.offset) * n;
    const double error = (positions[static_cast<size_t>(left)] - mirrored).norm();
    result.perPair.push_back(SymmetryPairError{skeleton.jointNames[static_cast<size_t>(left)],
                                               skeleton.jointNames[static_cast<size_t>(right)], error});
    sum += error;
    result.max = std::max(result.max, error);
  }
  result.pairs = static_cast<int>(result.perPair.size());
  if (result.pairs > 0) result.mean = sum / result.pairs;
  if (height > 0.0f) {
    result.meanPercent = 100.0 * result.mean / height;
    result.maxPercent = 100.0 * result.max / height;
  }
  return result;
}

MirrorPlane fitMirrorPlaneX(const Skeleton& skeleton, std::span<const Vec3> positions) {
  MirrorPlane plane;
  double sum = 0.0;
  int count = 0;
  for (const auto& [left, right] : mirroredJointPairs(skeleton)) {
    if (static_cast<size_t>(std::max(left, right)) >= positions.size()) continue;
    sum += 0.5 * (positions[static_cast<size_t>(left)].x() + positions[static_cast<size_t>(right)].x());
    ++count;
  }
  if (count > 0) plane.offset = static_cast<float>(sum / count);
  return plane;
}

}  // namespace rigforge
