#pragma once

#include "rigforge/core/math.hpp"

// Private helpers of the kinematics layer for affine 4×4 matrices (last row 0 0 0 1) stored as Eigen's
// column-major Mat4: building T·R·S directly from a Transform and multiplying only the affine parts, so the
// hot loops of forward kinematics and skinning avoid full 4×4 products and Eigen temporaries.
namespace rigforge::detail {

// The matrix T·R·S of `transform`, assuming a unit rotation quaternion.
EIGEN_ALWAYS_INLINE Mat4 affineFromTransform(const Transform& transform) {
  const float x = transform.rotation.x(), y = transform.rotation.y(), z = transform.rotation.z();
  const float w = transform.rotation.w();
  const float x2 = x + x, y2 = y + y, z2 = z + z;
  const float xx = x * x2, yy = y * y2, zz = z * z2;
  const float xy = x * y2, xz = x * z2, yz = y * z2;
  const float wx = w * x2, wy = w * y2, wz = w * z2;
  const float sx = transform.scale.x(), sy = transform.scale.y(), sz = transform.scale.z();
  Mat4 m;
  float* d = m.data();
  d[0] = (1.0f - (yy + zz)) * sx;
  d[1] = (xy + wz) * sx;
  d[2] = (xz - wy) * sx;
  d[3] = 0.0f;
  d[4] = (xy - wz) * sy;
  d[5] = (1.0f - (xx + zz)) * sy;
  d[6] = (yz + wx) * sy;
  d[7] = 0.0f;
  d[8] = (xz + wy) * sz;
  d[9] = (yz - wx) * sz;
  d[10] = (1.0f - (xx + yy)) * sz;
  d[11] = 0.0f;
  d[12] = transform.translation.x();
  d[13] = transform.translation.y();
  d[14] = transform.translation.z();
  d[15] = 1.0f;
  return m;
}

// out = a · b for affine a and b (out may not alias a or b). Works column by column on four-float columns so
// the compiler keeps each column in one SIMD register.
EIGEN_ALWAYS_INLINE void multiplyAffine(const Mat4& a, const Mat4& b, Mat4& out) {
  const auto a0 = a.col(0), a1 = a.col(1), a2 = a.col(2);
  out.col(0).noalias() = a0 * b(0, 0) + a1 * b(1, 0) + a2 * b(2, 0);
  out.col(1).noalias() = a0 * b(0, 1) + a1 * b(1, 1) + a2 * b(2, 1);
  out.col(2).noalias() = a0 * b(0, 2) + a1 * b(1, 2) + a2 * b(2, 2);
  out.col(3).noalias() = a0 * b(0, 3) + a1 * b(1, 3) + a2 * b(2, 3) + a.col(3);
}

}  // namespace rigforge::detail
