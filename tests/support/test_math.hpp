#pragma once

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "rigforge/core/math.hpp"
#include "rigforge/core/skeleton.hpp"

// Small math helpers several test files share (one definition, so test files can be compiled in batches).
namespace rigforge::testing {

inline constexpr float kHalfPi = 1.57079632679489661923f;

// The rotation by `angle` radians about +Z.
inline Quat aboutZ(float angle) { return Quat(Eigen::AngleAxisf(angle, Vec3::UnitZ())); }

// The angle between two directions, degrees.
inline float angleDegrees(const Vec3& a, const Vec3& b) {
  return std::acos(std::clamp(a.normalized().dot(b.normalized()), -1.0f, 1.0f)) * 57.2957795f;
}

// Expects two points within `tolerance` metres of each other, printing both when they are not.
inline void expectNear(const Vec3& actual, const Vec3& expected, float tolerance = 1e-5f) {
  EXPECT_LT((actual - expected).norm(), tolerance)
      << "actual " << actual.transpose() << ", expected " << expected.transpose();
}

// True when every local transform of `pose` is finite.
inline bool allFinite(const Pose& pose) {
  for (const Transform& transform : pose.local) {
    if (!isFinite(transform)) return false;
  }
  return true;
}

}  // namespace rigforge::testing
