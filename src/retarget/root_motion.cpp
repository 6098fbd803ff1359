#include "rigforge/retarget/root_motion.hpp"

#include <algorithm>
#include <limits>

namespace rigforge {

float hipHeight(const LimbSet& limbs, const BodyFrame& frame, std::span<const Vec3> restPositions,
                int pelvis) {
  const Vec3 up = frame.up.normalized();
  const float pelvisHeight = restPositions[static_cast<size_t>(pelvis)].dot(up);
  float lowestLeg = std::numeric_limits<float>::max();
  for (const Limb& limb : limbs.limbs) {
    if (kindOf(limb.label) != LimbKind::kLeg) continue;
    for (int joint : limb.joints)
      lowestLeg = std::min(lowestLeg, restPositions[static_cast<size_t>(joint)].dot(up));
    if (limb.tip >= 0) lowestLeg = std::min(lowestLeg, restPositions[static_cast<size_t>(limb.tip)].dot(up));
  }
  if (lowestLeg < std::numeric_limits<float>::max() && pelvisHeight - lowestLeg > 1e-6f)
    return pelvisHeight - lowestLeg;
  float lowest = std::numeric_limits<float>::max();
  for (const Vec3& position : restPositions) lowest = std::min(lowest, position.dot(up));
  if (pelvisHeight - lowest > 1e-6f) return pelvisHeight - lowest;
  return frame.height;
}

float rootTranslationScale(float sourceHipHeight, float targetHipHeight, const RootMotionOptions& options) {
  const float ratio = sourceHipHeight > 0.0f ? targetHipHeight / sourceHipHeight : 1.0f;
  return 1.0f + options.rootScale * (ratio - 1.0f);
}

Vec3 targetRootPosition(const Vec3& sourceRoot, const Quat& alignment, float scale, const Vec3& targetUp,
                        const Vec3& targetRestRoot, bool inPlace) {
  const Vec3 mapped = alignment * sourceRoot * scale;
  if (!inPlace) return mapped;
  const Vec3 up = targetUp.normalized();
  return targetRestRoot - targetRestRoot.dot(up) * up + mapped.dot(up) * up;
}

}  // namespace rigforge
