#include "rigforge/core/animation.hpp"

#include <gtest/gtest.h>

namespace rigforge {
namespace {

AnimationClip makeClip() {
  AnimationClip clip;
  clip.name = "walk";
  JointTracks& root = clip.tracksFor(0);
  root.translation.times = {0.5f, 1.0f, 1.5f};
  root.translation.values = {Vec3::Zero(), Vec3::UnitX(), Vec3::UnitY()};
  JointTracks& arm = clip.tracksFor(2);
  for (int k = 0; k <= 30; ++k) {
    arm.rotation.times.push_back(0.2f + static_cast<float>(k) / 30.0f);
    arm.rotation.values.push_back(Quat::Identity());
  }
  arm.scale.interpolation = Interpolation::kCubicSpline;
  arm.scale.times = {0.1f, 2.0f};
  arm.scale.values = std::vector<Vec3>(6, Vec3::Ones());
  return clip;
}

TEST(Animation, StartEndDurationAndKeys) {
  const AnimationClip clip = makeClip();
  EXPECT_FLOAT_EQ(clip.startTime(), 0.1f);
  EXPECT_FLOAT_EQ(clip.endTime(), 2.0f);
  EXPECT_FLOAT_EQ(clip.duration(), 1.9f);
  EXPECT_EQ(clip.maxKeyCount(), 31);
  EXPECT_NEAR(clip.estimatedFps(), 30.0f, 0.01f);
  EXPECT_TRUE(clip.validate(3).ok());
  EXPECT_EQ(clip.findTracks(2), &clip.tracks[1]);
  EXPECT_EQ(clip.findTracks(1), nullptr);
  EXPECT_EQ(clip.tracks[1].scale.keyValue(1), Vec3::Ones());
}

TEST(Animation, EmptyClip) {
  const AnimationClip clip;
  EXPECT_EQ(clip.startTime(), 0.0f);
  EXPECT_EQ(clip.endTime(), 0.0f);
  EXPECT_EQ(clip.duration(), 0.0f);
  EXPECT_EQ(clip.estimatedFps(), 0.0f);
  EXPECT_TRUE(clip.validate(0).ok());
}

TEST(Animation, EstimatedFpsIgnoresAnOddGap) {
  AnimationClip clip;
  Track<Quat>& track = clip.tracksFor(0).rotation;
  for (float time : {0.0f, 1.0f / 24, 2.0f / 24, 3.0f / 24, 1.0f, 1.0f + 1.0f / 24}) {
    track.times.push_back(time);
    track.values.push_back(Quat::Identity());
  }
  EXPECT_NEAR(clip.estimatedFps(), 24.0f, 0.01f);
}

TEST(Animation, TracksForAddsOneEntryPerJoint) {
  AnimationClip clip;
  clip.tracksFor(4).translation.times = {0.0f};
  clip.tracksFor(4).translation.values = {Vec3::Zero()};
  EXPECT_EQ(clip.tracks.size(), 1u);
  EXPECT_EQ(clip.tracks[0].joint, 4);
}

TEST(Animation, ValidateRejectsJointOutOfRange) {
  const AnimationClip clip = makeClip();
  const Status status = clip.validate(2);
  ASSERT_FALSE(status.ok());
  EXPECT_NE(status.error().message.find("below 2"), std::string::npos) << status.error().toString();
  EXPECT_NE(status.error().location.find("tracks[1]"), std::string::npos);
}

TEST(Animation, ValidateRejectsDuplicateJointEntries) {
  AnimationClip clip = makeClip();
  clip.tracks.push_back(clip.tracks[0]);
  EXPECT_FALSE(clip.validate(3).ok());
}

TEST(Animation, ValidateRejectsUnorderedOrRepeatedTimes) {
  AnimationClip clip = makeClip();
  clip.tracks[0].translation.times[2] = 1.0f;
  const Status status = clip.validate(3);
  ASSERT_FALSE(status.ok());
  EXPECT_NE(status.error().message.find("increasing"), std::string::npos);
  EXPECT_NE(status.error().location.find("translation key 2"), std::string::npos) << status.error().location;
}

TEST(Animation, ValidateRejectsWrongValueCounts) {
  AnimationClip clip = makeClip();
  clip.tracks[1].scale.values.pop_back();  // cubic: 3 per key
  const Status status = clip.validate(3);
  ASSERT_FALSE(status.ok());
  EXPECT_NE(status.error().message.find("expected 6 values"), std::string::npos) << status.error().message;
  clip = makeClip();
  clip.tracks[0].translation.values.push_back(Vec3::Zero());
  EXPECT_FALSE(clip.validate(3).ok());
}

TEST(Animation, ValidateRejectsNonFiniteTimesAndValues) {
  AnimationClip clip = makeClip();
  clip.tracks[0].translation.times[0] = std::numeric_limits<float>::quiet_NaN();
  EXPECT_FALSE(clip.validate(3).ok());
  clip = makeClip();
  clip.tracks[1].rotation.values[4].x() = std::numeric_limits<float>::infinity();
  const Status status = clip.validate(3);
  ASSERT_FALSE(status.ok());
  EXPECT_NE(status.error().location.find("rotation value 4"), std::string::npos) << status.error().location;
}

TEST(Animation, InterpolationNames) {
  EXPECT_STREQ(toString(Interpolation::kStep), "STEP");
  EXPECT_STREQ(toString(Interpolation::kLinear), "LINEAR");
  EXPECT_STREQ(toString(Interpolation::kCubicSpline), "CUBICSPLINE");
}

}  // namespace
}  // namespace rigforge
