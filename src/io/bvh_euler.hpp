#pragma once

#include <array>
#include <string_view>

#include "rigforge/core/math.hpp"

namespace rigforge::bvh {

// The order of three rotation axes (0 = X, 1 = Y, 2 = Z) as written in a BVH file: "ZXY" is {2, 0, 1}.
using AxisOrder = std::array<int, 3>;

// Parses a rotation order such as "ZXY" or "xyz" (any permutation of X, Y and Z). Returns false otherwise.
bool parseAxisOrder(std::string_view text, AxisOrder* order);

// BVH's Euler convention: the angles (degrees, one per axis of `order`, in that order) give the rotation
// R = R_first · R_second · R_third acting on column vectors.
Quat eulerToQuat(const AxisOrder& order, const std::array<float, 3>& degrees);
Quat axisRotation(int axis, float degrees);

// The inverse of eulerToQuat: angles in degrees for `order`, the middle one in [-90, 90]. At gimbal lock
// (middle angle ±90°) the third angle is set to 0 and the first absorbs the rest, so the result is always
// finite. When `previous` is given, the first and third angles are shifted by whole turns to lie within
// 180° of it, so that a sequence of frames does not jump by 360°.
std::array<float, 3> quatToEuler(const AxisOrder& order, const Quat& rotation,
                                 const std::array<float, 3>* previous = nullptr);

}  // namespace rigforge::bvh
