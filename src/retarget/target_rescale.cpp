#include "target_rescale.hpp"

#include "rigforge/retarget/retarget_options.hpp"

namespace rigforge {

Vec3 rescaleEffectorTarget(const Vec3& targetChainRoot, const Vec3& sourceLimbVector, float sourceLength,
                           float targetLength, float limbScale) {
  const float ratio = sourceLength > 1e-8f ? targetLength / sourceLength : 1.0f;
  const float scale = 1.0f + limbScale * (ratio - 1.0f);
  return targetChainRoot + sourceLimbVector * scale;
}

float RetargetOptions::limbScaleOf(LimbLabel label) const {
  for (const auto& [chainLabel, scale] : limbScaleByLabel) {
    if (chainLabel == label) return scale;
  }
  return limbScale;
}

}  // namespace rigforge
