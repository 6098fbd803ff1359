#pragma once

#include <gtest/gtest.h>

#include <utility>

#include "rigforge/rig/synthetic_humanoid.hpp"

namespace rigforge::testing {

// The default humanoid with `fingers`, its arms `armAngle` degrees from its sides (90: a T-pose), meshed at
// 5 mm, fine enough to keep separate fingers apart.
inline SyntheticHumanoid humanoidWithHands(SyntheticFingers fingers, float armAngle = 90.0f) {
  SyntheticHumanoidParams params = tPose();
  params.armAngle = armAngle;
  params.voxelSize = 0.005f;
  params.fingers = fingers;
  Result<SyntheticHumanoid> made = generateHumanoid(params);
  EXPECT_TRUE(made) << made.error().toString();
  return std::move(*made);
}

}  // namespace rigforge::testing
