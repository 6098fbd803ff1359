#include "heat_map.hpp"

#include <algorithm>
#include <array>
#include <cmath>

namespace rigforge {

Vec4 heatColor(float value) {
  static const std::array<Vec3, 5> kRamp = {Vec3(0.05f, 0.15f, 0.95f), Vec3(0.0f, 0.8f, 0.95f),
                                            Vec3(0.1f, 0.85f, 0.15f), Vec3(0.98f, 0.88f, 0.05f),
                                            Vec3(0.95f, 0.08f, 0.05f)};
  const float t = std::isnan(value) ? 0.0f : std::clamp(value, 0.0f, 1.0f);
  const float scaled = t * static_cast<float>(kRamp.size() - 1);
  const int below = std::min(static_cast<int>(scaled), static_cast<int>(kRamp.size()) - 2);
  const Vec3 rgb = kRamp[below] + (kRamp[below + 1] - kRamp[below]) * (scaled - static_cast<float>(below));
  return Vec4(rgb.x(), rgb.y(), rgb.z(), 1.0f);
}

}  // namespace rigforge
