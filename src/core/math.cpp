#include "rigforge/core/math.hpp"

#include <algorithm>
#include <cmath>

namespace rigforge {

Mat4 Transform::matrix() const {
  Mat4 m = Mat4::Identity();
  m.topLeftCorner<3, 3>() = rotation.toRotationMatrix() * scale.asDiagonal();
  m.topRightCorner<3, 1>() = translation;
  return m;
}

Transform Transform::fromMatrix(const Mat4& m, float* shearOut) {
  Transform result;
  result.translation = m.topRightCorner<3, 1>();
  Mat3 linear = m.topLeftCorner<3, 3>();
  Vec3 scale(linear.col(0).norm(), linear.col(1).norm(), linear.col(2).norm());
  if (linear.determinant() < 0.0f) scale.x() = -scale.x();
  Mat3 rotation = linear;
  for (int axis = 0; axis < 3; ++axis) {
    if (scale[axis] != 0.0f) rotation.col(axis) /= scale[axis];
  }
  // Re-orthonormalize so a slightly sheared or noisy matrix still gives a proper rotation: the polar factor
  // U·Vᵀ of its SVD. Composing joints whose scales are uniform but for float noise (Assimp's decompositions
  // give 1 ± 10⁻⁶) makes such matrices at every joint of every frame: for those (RᵀR within 10⁻⁴ of I) one
  // Björck step R·(3I − RᵀR)/2 reaches the same polar factor to within 10⁻⁸, about 20 times faster.
  const Mat3 gram = rotation.transpose() * rotation;
  const float deviation = (gram - Mat3::Identity()).cwiseAbs().maxCoeff();
  Mat3 orthonormal;
  if (deviation < 1e-4f) {
    orthonormal = rotation * (1.5f * Mat3::Identity() - 0.5f * gram);
  } else {
    Eigen::JacobiSVD<Mat3> svd(rotation, Eigen::ComputeFullU | Eigen::ComputeFullV);
    orthonormal = svd.matrixU() * svd.matrixV().transpose();
  }
  result.rotation = Quat(orthonormal).normalized();
  result.scale = scale;
  if (shearOut != nullptr) {
    Mat3 rebuilt = orthonormal * scale.asDiagonal();
    *shearOut = (rebuilt - linear).cwiseAbs().maxCoeff();
  }
  return result;
}

Transform operator*(const Transform& parent, const Transform& child) {
  // Scales equal to within 10⁻⁵ of their size count as uniform: decomposed matrices (Assimp's imports) give
  // 1 ± 10⁻⁶ on every joint, and the shear the exact product would carry is below the result's float noise.
  const Vec3& s = parent.scale;
  const float spread = std::max({std::abs(s.x() - s.y()), std::abs(s.y() - s.z()), std::abs(s.x() - s.z())});
  const bool uniformScale = spread <= 1e-5f * s.cwiseAbs().maxCoeff();
  if (!uniformScale) return Transform::fromMatrix(parent.matrix() * child.matrix());
  Transform result;
  result.translation = parent.apply(child.translation);
  result.rotation = (parent.rotation * child.rotation).normalized();
  result.scale = parent.scale.cwiseProduct(child.scale);
  return result;
}

bool isFinite(const Transform& transform) {
  return transform.translation.allFinite() && transform.rotation.coeffs().allFinite() &&
         transform.scale.allFinite();
}

Vec3 lerp(const Vec3& a, const Vec3& b, float t) { return a + (b - a) * t; }

Quat nlerpShortest(const Quat& a, const Quat& b, float t) {
  const float sign = a.dot(b) < 0.0f ? -1.0f : 1.0f;
  Quat result(a.coeffs() * (1.0f - t) + b.coeffs() * (sign * t));
  return result.normalized();
}

Quat slerpShortest(const Quat& a, const Quat& b, float t) {
  // Eigen's slerp already takes the shortest path; fall back to nlerp when the angle is tiny.
  const float cosine = std::abs(a.dot(b));
  if (cosine > 0.9995f) return nlerpShortest(a, b, t);
  return a.slerp(t, b).normalized();
}

}  // namespace rigforge
