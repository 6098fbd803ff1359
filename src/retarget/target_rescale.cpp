#include "target_rescale.hpp"

namespace rigforge {

Vec3 rescaleEffectorTarget(const Vec3& targetChainRoot, const Vec3& sourceLimbVector, float sourceLength,
                           float targetLength, float limbScale) {
  const float ratio = sourceLength > 1e-8f ? targetLength / sourceLength : 1.0f;
  const float scale = 1.0f + limbScale * (ratio - 1.0f);
  return targetChainRoot + sourceLimbVector * scale;
}

}  // namespace rigforge
