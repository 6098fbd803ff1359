#pragma once

#include <cmath>

#include "rigforge/core/math.hpp"

// Private helper of the kinematics layer: spherical linear interpolation on the shortest path without
// trigonometric calls for the common case of nearby keys. The slerp weights sin(u·θ)/sin(θ) are evaluated by
// their power series in x = cos θ − 1: w(u) = Σᵢ aᵢ(u)·xⁱ with a₀ = u and aᵢ = aᵢ₋₁·(u² − i²)/(i·(2i+1)).
// For u in [0, 1], |aᵢ| ≤ cᵢ·|x|ⁱ with cᵢ = Πₖ k/(2k+1), so the terms after the n-th add at most about
// cₙ₊₁·|x|ⁿ⁺¹: the series stops at the first n that keeps this below 3·10⁻⁸ (below float precision) — two
// terms for keys less than about 15° apart (x > −0.008, motion capture at 30–120 Hz), up to seven for keys
// less than about 91° apart (cos θ ≥ 0.7); wider key pairs fall back to the trigonometric slerp.
namespace rigforge::detail {

template <int Terms>
EIGEN_ALWAYS_INLINE float slerpWeight(float u, float cosineMinusOne) {
  // 1 / (i·(2i+1)) for i = 1…7.
  constexpr float kInverse[7] = {1.0f / 3.0f,  1.0f / 10.0f, 1.0f / 21.0f, 1.0f / 36.0f,
                                 1.0f / 55.0f, 1.0f / 78.0f, 1.0f / 105.0f};
  const float u2 = u * u;
  float term = u;
  float sum = u;
#pragma GCC unroll 7
  for (int i = 1; i <= Terms; ++i) {
    term *= (u2 - static_cast<float>(i * i)) * kInverse[i - 1] * cosineMinusOne;
    sum += term;
  }
  return sum;
}

// The series blend of unit keys a and ±b (sign), normalized.
template <int Terms>
EIGEN_ALWAYS_INLINE Quat seriesBlend(const Quat& a, const Quat& b, float u, float sign,
                                     float cosineMinusOne) {
  const float w0 = slerpWeight<Terms>(1.0f - u, cosineMinusOne);
  const float w1 = slerpWeight<Terms>(u, cosineMinusOne) * sign;
  const Vec4 blended = a.coeffs() * w0 + b.coeffs() * w1;
  const float normSquared = blended.squaredNorm();
  // Unit keys give a blend of norm 1 ± 10⁻⁷: one Newton step for 1/√x around 1 is then exact to float
  // precision (error ≤ ⅜·(x−1)²) and avoids the square root and division; other keys take the exact path.
  const float deviation = normSquared - 1.0f;
  const float inverseNorm =
      std::abs(deviation) < 1e-4f ? 1.0f - 0.5f * deviation : 1.0f / std::sqrt(normSquared);
  return Quat(blended * inverseNorm);
}

EIGEN_ALWAYS_INLINE Quat slerpShortestFast(const Quat& a, const Quat& b, float u) {
  float cosine = a.dot(b);
  const float sign = cosine < 0.0f ? -1.0f : 1.0f;
  cosine *= sign;
  const float x = cosine - 1.0f;
  if (x > -0.008f) return seriesBlend<2>(a, b, u, sign, x);
  if (x > -0.033f) return seriesBlend<3>(a, b, u, sign, x);
  if (x > -0.076f) return seriesBlend<4>(a, b, u, sign, x);
  if (x > -0.133f) return seriesBlend<5>(a, b, u, sign, x);
  if (cosine < 0.7f) return slerpShortest(a, b, u);
  return seriesBlend<7>(a, b, u, sign, x);
}

}  // namespace rigforge::detail
