#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace rigforge {

using Vec2 = Eigen::Vector2f;
using Vec3 = Eigen::Vector3f;
using Vec4 = Eigen::Vector4f;
using Quat = Eigen::Quaternionf;
using Mat3 = Eigen::Matrix3f;
using Mat4 = Eigen::Matrix4f;

// A rigid transform with scale, stored as translation, unit quaternion and per-axis scale and applied as
// T·R·S to column vectors (glTF's convention). This is how joints store local rest and pose transforms.
struct Transform {
  Vec3 translation = Vec3::Zero();   // in the parent's space, metres
  Quat rotation = Quat::Identity();  // unit quaternion
  Vec3 scale = Vec3::Ones();         // per-axis scale factors, applied before the rotation

  static Transform identity() { return {}; }

  // The 4×4 matrix T·R·S.
  Mat4 matrix() const;

  // Decomposes an affine matrix into TRS. Shear cannot be represented; `shearOut`, if given, receives the
  // largest deviation of R·S from the decomposed matrix (0 for a clean TRS matrix).
  static Transform fromMatrix(const Mat4& m, float* shearOut = nullptr);

  // Applies the transform to a point.
  Vec3 apply(const Vec3& point) const { return translation + rotation * scale.cwiseProduct(point); }
};

// Composition parent·child. Exact when `parent.scale` is uniform (to within 10⁻⁵ of its size: float noise of
// decomposed matrices counts as uniform); with non-uniform parent scale the result is the TRS closest to the
// matrix product (the same limitation as glTF's TRS nodes).
Transform operator*(const Transform& parent, const Transform& child);

// True when every component is finite.
bool isFinite(const Transform& transform);

// Interpolation helpers used by clip sampling; `t` in [0, 1].
Vec3 lerp(const Vec3& a, const Vec3& b, float t);
// Normalized linear interpolation along the shortest path (sign of `b` flipped when the dot product is < 0).
Quat nlerpShortest(const Quat& a, const Quat& b, float t);
// Spherical linear interpolation along the shortest path.
Quat slerpShortest(const Quat& a, const Quat& b, float t);

}  // namespace rigforge
