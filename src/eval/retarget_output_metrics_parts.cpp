#include "retarget_output_metrics_parts.hpp"

#include <algorithm>
#include <array>
#include <optional>

#include "rigforge/armature/skeleton_matching.hpp"
#include "rigforge/retarget/joint_indexing.hpp"

namespace rigforge {

namespace {

// One side of a matched chain: its limb, rest positions and canonical joint names.
struct ChainSide {
  const Limb& limb;
  const ArmatureAnalysis& analysis;
  const std::vector<std::optional<CanonicalJoint>>& names;

  std::optional<std::array<int, 3>> core() const {
    const std::optional<std::array<int, 3>> at = findTwoBoneCore(limb, analysis.restPositions, names);
    if (!at) return std::nullopt;
    return std::array<int, 3>{limb.joints[static_cast<size_t>((*at)[0])],
                              limb.joints[static_cast<size_t>((*at)[1])],
                              limb.joints[static_cast<size_t>((*at)[2])]};
  }

  // The ankle, the joints of the limb below it and the tip (RetargetFoot's joints).
  std::vector<int> footFrom(int ankle) const {
    std::vector<int> joints(std::find(limb.joints.begin(), limb.joints.end(), ankle), limb.joints.end());
    if (limb.tip >= 0) joints.push_back(limb.tip);
    return joints;
  }
};

}  // namespace

MatchedParts matchParts(const ArmatureAnalysis& source, const ArmatureAnalysis& output) {
  const std::vector<std::optional<CanonicalJoint>> sourceNames = canonicalJointNames(source);
  const std::vector<std::optional<CanonicalJoint>> outputNames = canonicalJointNames(output);
  MatchedParts parts;
  for (const ChainPair& pair : matchSkeletons(source, output).pairs) {
    if (pair.sourceLimb < 0 || pair.targetLimb < 0) continue;
    const ChainSide from{source.limbs.limbs[static_cast<size_t>(pair.sourceLimb)], source, sourceNames};
    const ChainSide to{output.limbs.limbs[static_cast<size_t>(pair.targetLimb)], output, outputNames};
    const LimbKind kind = kindOf(pair.label);
    if (kind == LimbKind::kSpine) {
      if (from.limb.jointCount() >= 2 && to.limb.jointCount() >= 2)
        parts.segments.push_back(
            {from.limb.root(), from.limb.effector(), to.limb.root(), to.limb.effector()});
      continue;
    }
    if (kind != LimbKind::kArm && kind != LimbKind::kLeg) continue;
    const std::optional<std::array<int, 3>> sourceCore = from.core();
    const std::optional<std::array<int, 3>> outputCore = to.core();
    if (!sourceCore || !outputCore) continue;
    for (size_t bone = 0; bone < 2; ++bone)
      parts.segments.push_back(
          {(*sourceCore)[bone], (*sourceCore)[bone + 1], (*outputCore)[bone], (*outputCore)[bone + 1]});
    if (kind != LimbKind::kLeg || kindOf(from.limb.label) != LimbKind::kLeg) continue;
    parts.feet.push_back({from.limb.label, (*sourceCore)[2], (*outputCore)[2],
                          from.footFrom((*sourceCore)[2]), to.footFrom((*outputCore)[2])});
  }
  return parts;
}

}  // namespace rigforge
