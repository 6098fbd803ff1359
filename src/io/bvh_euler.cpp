#include "bvh_euler.hpp"

#include <cmath>

namespace rigforge::bvh {

namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kDegrees = 180.0 / kPi;

// +1 when (i, j, k) is a cyclic permutation of (0, 1, 2) (XYZ, YZX, ZXY), −1 otherwise.
double parity(const AxisOrder& order) { return (order[1] - order[0] + 3) % 3 == 1 ? 1.0 : -1.0; }

double unwrapNear(double degrees, double reference) {
  return degrees + 360.0 * std::round((reference - degrees) / 360.0);
}

}  // namespace

bool parseAxisOrder(std::string_view text, AxisOrder* order) {
  if (text.size() != 3) return false;
  bool seen[3] = {false, false, false};
  for (int i = 0; i < 3; ++i) {
    const char c = text[i];
    const int axis = (c == 'X' || c == 'x')   ? 0
                     : (c == 'Y' || c == 'y') ? 1
                     : (c == 'Z' || c == 'z') ? 2
                                              : -1;
    if (axis < 0 || seen[axis]) return false;
    seen[axis] = true;
    (*order)[i] = axis;
  }
  return true;
}

Quat axisRotation(int axis, float degrees) {
  const float half = static_cast<float>(0.5 * degrees / kDegrees);
  Quat q(std::cos(half), 0.0f, 0.0f, 0.0f);
  q.coeffs()[axis] = std::sin(half);  // coeffs() is (x, y, z, w)
  return q;
}

Quat eulerToQuat(const AxisOrder& order, const std::array<float, 3>& degrees) {
  return axisRotation(order[0], degrees[0]) * axisRotation(order[1], degrees[1]) *
         axisRotation(order[2], degrees[2]);
}

std::array<float, 3> quatToEuler(const AxisOrder& order, const Quat& rotation,
                                 const std::array<float, 3>* previous) {
  Eigen::Quaterniond q = rotation.cast<double>();
  const double norm = q.norm();
  if (!(norm > 1e-12) || !std::isfinite(norm)) return {0.0f, 0.0f, 0.0f};
  q.coeffs() /= norm;
  const Eigen::Matrix3d r = q.toRotationMatrix();
  const int i = order[0], j = order[1], k = order[2];
  const double s = parity(order);
  // With R = R_i(a)·R_j(b)·R_k(c): R(i,k) = s·sin b, and the angles a and c follow from row i and column k.
  const double cosB = std::hypot(r(i, i), r(i, j));
  double a = 0.0, b = std::atan2(s * r(i, k), cosB), c = 0.0;
  if (cosB > 1e-6) {
    a = std::atan2(-s * r(j, k), r(k, k));
    c = std::atan2(-s * r(i, j), r(i, i));
  } else {
    // Gimbal lock: R = R_i(a)·R_j(±90°), c = 0.
    a = std::atan2(s * r(k, j), r(j, j));
  }
  double degrees[3] = {a * kDegrees, b * kDegrees, c * kDegrees};
  if (previous != nullptr) {
    degrees[0] = unwrapNear(degrees[0], (*previous)[0]);
    degrees[2] = unwrapNear(degrees[2], (*previous)[2]);
  }
  return {static_cast<float>(degrees[0]), static_cast<float>(degrees[1]), static_cast<float>(degrees[2])};
}

}  // namespace rigforge::bvh
