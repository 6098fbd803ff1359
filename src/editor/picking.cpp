#include "rigforge/editor/picking.hpp"

#include <algorithm>
#include <cmath>

namespace rigforge::editor {

PickHit pickJointSphere(const Ray& ray, std::span<const Vec3> joints, float radius,
                        std::span<const std::uint8_t> skipped) {
  PickHit best;
  const float radius2 = radius * radius;
  for (size_t j = 0; j < joints.size(); ++j) {
    if (j < skipped.size() && skipped[j] != 0) continue;
    const Vec3 toCentre = joints[j] - ray.origin;
    const float along = toCentre.dot(ray.direction);
    const float miss2 = toCentre.squaredNorm() - along * along;
    if (miss2 > radius2) continue;
    const float half = std::sqrt(std::max(0.0f, radius2 - miss2));
    float entry = along - half;
    if (along + half < 0.0f) continue;  // behind the origin
    entry = std::max(entry, 0.0f);
    if (entry < best.distance) best = PickHit{static_cast<int>(j), entry};
  }
  return best;
}

float jointPickRadius(std::span<const Vec3> joints, float minimum) {
  if (joints.empty()) return minimum;
  Eigen::AlignedBox3f box;
  for (const Vec3& joint : joints) box.extend(joint);
  return std::max(minimum, 0.015f * box.diagonal().norm());
}

}  // namespace rigforge::editor
