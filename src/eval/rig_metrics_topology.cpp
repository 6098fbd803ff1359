#include "rigforge/eval/rig_metrics_topology.hpp"

#include <optional>
#include <string_view>

#include "rigforge/armature/name_profile.hpp"
#include "rigforge/core/humanoid_joint.hpp"
#include "rigforge/eval/rig_metrics_joints.hpp"

namespace rigforge {

namespace {

// The canonical joint of a template joint, through the Mixamo profile its names follow.
std::optional<CanonicalJoint> templateCanonical(HumanoidJoint joint) {
  const NameProfile* mixamo = findNameProfile("mixamo");
  if (mixamo == nullptr) return std::nullopt;
  return mixamo->find(humanoidJointName(joint));
}

Side sideOfCanonical(CanonicalJoint joint) {
  const std::string_view text = toString(joint);
  if (text.ends_with(".L")) return Side::kLeft;
  if (text.ends_with(".R")) return Side::kRight;
  return Side::kCenter;
}

}  // namespace

HumanoidTopology checkHumanoidTopology(const Skeleton& skeleton) {
  HumanoidTopology result;
  const std::vector<std::optional<CanonicalJoint>> canonical = canonicalJointsOf(skeleton);
  std::vector<int> jointOf(kCanonicalJointCount, -1);
  std::vector<bool> inTemplate(kCanonicalJointCount, false);
  for (int t = 0; t < kHumanoidJointCount; ++t) {
    if (const auto c = templateCanonical(static_cast<HumanoidJoint>(t)))
      inTemplate[static_cast<size_t>(*c)] = true;
  }
  for (size_t j = 0; j < canonical.size(); ++j) {
    if (canonical[j] && jointOf[static_cast<size_t>(*canonical[j])] < 0)
      jointOf[static_cast<size_t>(*canonical[j])] = static_cast<int>(j);
  }
  for (int t = 0; t < kHumanoidJointCount; ++t) {
    const HumanoidJoint joint = static_cast<HumanoidJoint>(t);
    const std::optional<CanonicalJoint> c = templateCanonical(joint);
    if (!c) continue;
    ++result.expected;
    const int index = jointOf[static_cast<size_t>(*c)];
    if (index < 0) {
      result.missing.push_back(toString(*c));
      continue;
    }
    ++result.found;
    // Canonical joints as ints (-1: none) so the comparison needs no optional.
    const HumanoidJoint parent = humanoidJointParent(joint);
    int expectedParent = -1;
    if (parent != HumanoidJoint::kCount) {
      if (const std::optional<CanonicalJoint> p = templateCanonical(parent))
        expectedParent = static_cast<int>(*p);
    }
    int ancestor = skeleton.parents[static_cast<size_t>(index)];
    int actualParent = -1;
    for (; ancestor != kNoParent; ancestor = skeleton.parents[static_cast<size_t>(ancestor)]) {
      const std::optional<CanonicalJoint>& a = canonical[static_cast<size_t>(ancestor)];
      if (a && inTemplate[static_cast<size_t>(*a)]) {
        actualParent = static_cast<int>(*a);
        break;
      }
    }
    if (actualParent != expectedParent) {
      result.wrongParents.push_back(
          skeleton.jointNames[static_cast<size_t>(index)] + ": parent " +
          (ancestor == kNoParent ? std::string("none") : skeleton.jointNames[static_cast<size_t>(ancestor)]) +
          ", expected " +
          (expectedParent < 0 ? std::string("none") : toString(static_cast<CanonicalJoint>(expectedParent))));
    }
  }
  result.ok = result.expected > 0 && result.missing.empty() && result.wrongParents.empty();
  return result;
}

LimbLabelCheck checkLimbLabels(const ArmatureAnalysis& analysis) {
  LimbLabelCheck result;
  const std::vector<std::optional<CanonicalJoint>>& canonical = analysis.profile.canonical;
  for (const Limb& limb : analysis.limbs.limbs) {
    const std::string& first = analysis.jointNames[static_cast<size_t>(limb.root())];
    const std::string& last = analysis.jointNames[static_cast<size_t>(limb.effector())];
    result.limbs.push_back(std::string(toString(limb.label)) + ": " + first + " … " + last + " (" +
                           std::to_string(limb.jointCount()) + ")");
    const Side side = sideOf(limb.label);
    if (side == Side::kCenter) continue;
    for (int joint : limb.joints) {
      if (static_cast<size_t>(joint) >= canonical.size() || !canonical[static_cast<size_t>(joint)]) continue;
      const Side named = sideOfCanonical(*canonical[static_cast<size_t>(joint)]);
      if (named != Side::kCenter && named != side)
        result.problems.push_back(analysis.jointNames[static_cast<size_t>(joint)] + " in " +
                                  toString(limb.label));
    }
  }
  for (LimbLabel label : {LimbLabel::kSpine, LimbLabel::kNeck, LimbLabel::kArmL, LimbLabel::kArmR,
                          LimbLabel::kLegL, LimbLabel::kLegR}) {
    if (analysis.limbs.find(label) < 0)
      result.problems.push_back(std::string("no ") + toString(label) + " limb");
  }
  result.ok = result.problems.empty();
  return result;
}

}  // namespace rigforge
