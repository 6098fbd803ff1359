#include "rigforge/kinematics/motion_stats.hpp"

#include <gtest/gtest.h>

#include <vector>

namespace rigforge {
namespace {

// Two points: one falling with a constant acceleration of 9.81 m/s² (sampled at uneven steps), one still.
TEST(AccelerationMean, IsTheMeanSecondDifferenceOfEveryPoint) {
  AccelerationMean jitter;
  const std::vector<float> times = {0.0f, 0.1f, 0.25f, 0.3f, 0.5f};
  for (float t : times) {
    const std::vector<Vec3> points = {Vec3(0.0f, -0.5f * 9.81f * t * t, 0.0f), Vec3(1.0f, 2.0f, 3.0f)};
    jitter.add(points, t);
  }
  // Three interior frames, two points each: the falling one 9.81 at each (exact for a parabola), the still
  // one 0.
  EXPECT_NEAR(jitter.mean(), 0.5 * 9.81, 1e-3);
}

TEST(AccelerationMean, SkipsFramesWithoutTimeBetweenThemAndIsZeroForTwoFrames) {
  AccelerationMean two;
  two.add(std::vector<Vec3>{Vec3::Zero()}, 0.0f);
  two.add(std::vector<Vec3>{Vec3::UnitX()}, 1.0f);
  EXPECT_EQ(two.mean(), 0.0);
  AccelerationMean repeated;
  for (float t : {0.0f, 0.0f, 1.0f}) repeated.add(std::vector<Vec3>{Vec3(t, 0.0f, 0.0f)}, t);
  EXPECT_EQ(repeated.mean(), 0.0) << "the only interior frame shares its time with the one before";
}

// A chain of three joints 1 m apart along +Y; root motion on joint 1.
Skeleton chain() {
  Skeleton skeleton;
  skeleton.name = "chain";
  for (int j = 0; j < 3; ++j) {
    skeleton.jointNames.push_back("j" + std::to_string(j));
    skeleton.parents.push_back(j - 1);
    Transform rest;
    rest.translation = j == 0 ? Vec3(Vec3::Zero()) : Vec3(Vec3::UnitY());
    skeleton.restPose.push_back(rest);
  }
  return skeleton;
}

TEST(BoneLengthChange, IsTheLargestChangeOfABoneOverTheFramesButTheTranslatedOnes) {
  BoneLengthChange change(chain(), 1);
  change.add(std::vector<Vec3>{Vec3::Zero(), Vec3(0.0f, 1.0f, 0.0f), Vec3(0.0f, 2.0f, 0.0f)});
  EXPECT_EQ(change.worst(), 0.0);
  change.add(std::vector<Vec3>{Vec3::Zero(), Vec3(0.0f, 3.0f, 0.0f), Vec3(0.0f, 4.02f, 0.0f)});
  EXPECT_NEAR(change.worst(), 0.02, 1e-6) << "the bone into joint 1 moves with root motion and is left out";
  change.add(std::vector<Vec3>{Vec3::Zero(), Vec3(0.0f, 1.0f, 0.0f), Vec3(0.0f, 2.01f, 0.0f)});
  EXPECT_NEAR(change.worst(), 0.02, 1e-6) << "the largest so far";
}

}  // namespace
}  // namespace rigforge
