#include "root_motion.hpp"

#include <algorithm>
#include <limits>

#include "rigforge/retarget/joint_indexing.hpp"

namespace rigforge {

float hipHeight(const LimbSet& limbs, const BodyFrame& frame, std::span<const Vec3> restPositions,
                int pelvis) {
  const Vec3 up = frame.up.normalized();
  const float pelvisHeight = restPositions[static_cast<size_t>(pelvis)].dot(up);
  const auto height = [&](int joint) { return restPositions[static_cast<size_t>(joint)].dot(up); };
  float sum = 0.0f;
  int legs = 0;
  for (const Limb& limb : limbs.limbs) {
    if (kindOf(limb.label) != LimbKind::kLeg) continue;
    const std::optional<std::array<int, 3>> core = findTwoBoneCore(limb, restPositions);
    if (!core) continue;
    const int hip = limb.joints[static_cast<size_t>((*core)[0])];
    const int knee = limb.joints[static_cast<size_t>((*core)[1])];
    const int ankle = limb.joints[static_cast<size_t>((*core)[2])];
    float lowest = height(ankle);
    for (size_t i = static_cast<size_t>((*core)[2]); i < limb.joints.size(); ++i)
      lowest = std::min(lowest, height(limb.joints[i]));
    if (limb.tip >= 0) lowest = std::min(lowest, height(limb.tip));
    const float thigh =
        (restPositions[static_cast<size_t>(knee)] - restPositions[static_cast<size_t>(hip)]).norm();
    const float shin =
        (restPositions[static_cast<size_t>(ankle)] - restPositions[static_cast<size_t>(knee)]).norm();
    sum += (pelvisHeight - height(hip)) + thigh + shin + (height(ankle) - lowest);
    ++legs;
  }
  if (legs > 0 && sum > 1e-6f) return sum / static_cast<float>(legs);
  float lowest = std::numeric_limits<float>::max();
  for (const Vec3& position : restPositions) lowest = std::min(lowest, position.dot(up));
  if (pelvisHeight - lowest > 1e-6f) return pelvisHeight - lowest;
  return frame.height;
}

float standingHeight(const LimbSet& limbs, const BodyFrame& frame, std::span<const int> parents,
                     std::span<const Vec3> restPositions, int pelvis, float hipHeight) {
  int top = -1;
  for (LimbLabel label : {LimbLabel::kNeck, LimbLabel::kSpine}) {
    const int limb = limbs.find(label);
    if (limb < 0) continue;
    const Limb& chain = limbs.limbs[static_cast<size_t>(limb)];
    top = chain.tip >= 0 ? chain.tip : chain.effector();
    break;
  }
  float above = 0.0f;
  int joint = top;
  for (; joint >= 0 && joint != pelvis; joint = parents[static_cast<size_t>(joint)]) {
    const int parent = parents[static_cast<size_t>(joint)];
    if (parent < 0) break;
    above += (restPositions[static_cast<size_t>(joint)] - restPositions[static_cast<size_t>(parent)]).norm();
  }
  if (joint != pelvis || above <= 0.0f) return frame.height;
  return hipHeight + above;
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
