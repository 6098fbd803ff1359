#include "correction_smoothing.hpp"

#include <algorithm>
#include <cmath>

namespace rigforge {

void smoothRotations(std::span<Quat> corrections, std::span<Quat> scratch, float sigma) {
  if (sigma <= 0.0f || corrections.size() < 2) return;
  std::copy(corrections.begin(), corrections.end(), scratch.begin());
  const int frames = static_cast<int>(corrections.size());
  const int radius = static_cast<int>(std::ceil(3.0f * sigma));
  for (int f = 0; f < frames; ++f) {
    const Quat& centre = scratch[static_cast<size_t>(f)];
    Vec4 sum = Vec4::Zero();
    for (int g = std::max(0, f - radius); g <= std::min(frames - 1, f + radius); ++g) {
      const float d = static_cast<float>(g - f) / sigma;
      const float weight = std::exp(-0.5f * d * d);
      Vec4 value = scratch[static_cast<size_t>(g)].coeffs();
      if (value.dot(centre.coeffs()) < 0.0f) value = -value;
      sum += weight * value;
    }
    if (sum.squaredNorm() > 1e-20f) corrections[static_cast<size_t>(f)] = Quat(sum.normalized());
  }
}

}  // namespace rigforge
