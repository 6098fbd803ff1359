#include "rigforge/kinematics/clip_sampler.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>

#include "support/test_math.hpp"
#include "synthetic_character.hpp"

namespace rigforge {
namespace {

using testing::aboutZ;
using testing::kHalfPi;

// Angle between two rotations in radians (q and −q are the same rotation).
float angleBetween(const Quat& a, const Quat& b) { return a.angularDistance(b); }

Skeleton twoJoints() {
  Skeleton skeleton;
  skeleton.addJoint("root", kNoParent, Transform{Vec3(0, 1, 0)});
  skeleton.addJoint("tip", 0, Transform{Vec3(0, 0.5f, 0), aboutZ(0.3f), Vec3(1, 2, 3)});
  return skeleton;
}

TEST(ClipSampler, LinearTranslationAndSlerpRotation) {
  const Skeleton skeleton = twoJoints();
  AnimationClip clip;
  JointTracks& tracks = clip.tracksFor(0);
  tracks.translation.times = {0.0f, 1.0f};
  tracks.translation.values = {Vec3(0, 0, 0), Vec3(2, 4, 6)};
  tracks.rotation.times = {0.0f, 1.0f};
  tracks.rotation.values = {Quat::Identity(), aboutZ(kHalfPi)};
  ASSERT_TRUE(clip.validate(skeleton.jointCount()).ok());
  const Pose quarter = samplePose(skeleton, clip, 0.25f);
  EXPECT_LT((quarter.local[0].translation - Vec3(0.5f, 1.0f, 1.5f)).norm(), 1e-6f);
  EXPECT_LT(angleBetween(quarter.local[0].rotation, aboutZ(kHalfPi * 0.25f)), 1e-5f);
  const Pose half = samplePose(skeleton, clip, 0.5f);
  EXPECT_LT(angleBetween(half.local[0].rotation, aboutZ(kHalfPi * 0.5f)), 1e-5f);
  EXPECT_NEAR(half.local[0].rotation.norm(), 1.0f, 1e-6f);
}

TEST(ClipSampler, RotationTakesTheShortestPathForNegatedKeys) {
  const Skeleton skeleton = twoJoints();
  AnimationClip positive, negative;
  positive.tracksFor(0).rotation.times = {0.0f, 1.0f};
  positive.tracksFor(0).rotation.values = {Quat::Identity(), aboutZ(2.0f)};
  negative = positive;
  negative.tracksFor(0).rotation.values[1].coeffs() *= -1.0f;
  for (float time : {0.1f, 0.5f, 0.9f}) {
    const Quat a = samplePose(skeleton, positive, time).local[0].rotation;
    const Quat b = samplePose(skeleton, negative, time).local[0].rotation;
    EXPECT_LT(angleBetween(a, b), 1e-5f) << "time " << time;
    EXPECT_LT(angleBetween(a, aboutZ(2.0f * time)), 1e-5f) << "time " << time;
  }
  // The long way round would pass 180°: with keys 0° and 350° the midpoint is −5°, not 175°.
  AnimationClip wrap;
  wrap.tracksFor(0).rotation.times = {0.0f, 1.0f};
  wrap.tracksFor(0).rotation.values = {Quat::Identity(), aboutZ(350.0f * kHalfPi / 90.0f)};
  EXPECT_LT(angleBetween(samplePose(skeleton, wrap, 0.5f).local[0].rotation, aboutZ(-5.0f * kHalfPi / 90.0f)),
            1e-4f);
}

TEST(ClipSampler, LinearRotationMatchesExactSlerpForNearAndFarKeys) {
  // The sampler's series slerp must agree with the trigonometric one from core for every key distance.
  const Skeleton skeleton = twoJoints();
  std::mt19937 random(11);
  std::uniform_real_distribution<float> unit(0.0f, 1.0f);
  for (int trial = 0; trial < 400; ++trial) {
    const float maxAngle = trial < 200 ? 0.3f : 3.1f;
    const Quat a = testing::randomRotation(random, 3.1f);
    const Quat b = a * testing::randomRotation(random, maxAngle);
    AnimationClip clip;
    clip.tracksFor(0).rotation.times = {0.0f, 1.0f};
    clip.tracksFor(0).rotation.values = {a, unit(random) < 0.5f ? b : Quat(-b.coeffs())};
    const float u = unit(random);
    const Quat sampled = samplePose(skeleton, clip, u).local[0].rotation;
    EXPECT_LT(angleBetween(sampled, slerpShortest(a, b, u)), 1e-5f) << "trial " << trial;
    EXPECT_NEAR(sampled.norm(), 1.0f, 1e-6f);
  }
}

TEST(ClipSampler, LinearRotationIsExactToFloatPrecisionAtEveryKeyDistance) {
  // Key pairs from 0.05° to 175° apart, across every switch between series lengths and the trigonometric
  // fallback: each sample within a few float ulps of the double-precision slerp.
  const Skeleton skeleton = twoJoints();
  std::mt19937 random(17);
  std::uniform_real_distribution<float> unit(0.0f, 1.0f);
  for (int step = 0; step < 120; ++step) {
    const float degrees = 0.05f * std::pow(3500.0f, static_cast<float>(step) / 119.0f);
    const Quat a = testing::randomRotation(random, 3.1f);
    const Eigen::Vector3f axis =
        Eigen::Vector3f(unit(random), unit(random), unit(random)) - Eigen::Vector3f::Constant(0.5f);
    const Quat b = a * Quat(Eigen::AngleAxisf(degrees * kHalfPi / 90.0f, axis.normalized()));
    AnimationClip clip;
    clip.tracksFor(0).rotation.times = {0.0f, 1.0f};
    clip.tracksFor(0).rotation.values = {a, step % 2 == 0 ? b : Quat(-b.coeffs())};
    for (const float u : {0.013f, 0.25f, 0.5f, 0.77f, 0.999f}) {
      const Quat sampled = samplePose(skeleton, clip, u).local[0].rotation;
      const Eigen::Quaterniond exact = a.cast<double>().slerp(u, b.cast<double>());
      const double sameSign = sampled.cast<double>().dot(exact) < 0.0 ? -1.0 : 1.0;
      EXPECT_LT((sameSign * sampled.cast<double>().coeffs() - exact.coeffs()).cwiseAbs().maxCoeff(), 3e-7)
          << degrees << "° apart, u " << u;
    }
  }
}

TEST(ClipSampler, StepHoldsTheEarlierKey) {
  const Skeleton skeleton = twoJoints();
  AnimationClip clip;
  Track<Vec3>& track = clip.tracksFor(1).translation;
  track.interpolation = Interpolation::kStep;
  track.times = {0.0f, 1.0f, 2.0f};
  track.values = {Vec3(1, 0, 0), Vec3(2, 0, 0), Vec3(3, 0, 0)};
  EXPECT_EQ(samplePose(skeleton, clip, 0.999f).local[1].translation, Vec3(1, 0, 0));
  EXPECT_EQ(samplePose(skeleton, clip, 1.0f).local[1].translation, Vec3(2, 0, 0));
  EXPECT_EQ(samplePose(skeleton, clip, 1.5f).local[1].translation, Vec3(2, 0, 0));
  EXPECT_EQ(samplePose(skeleton, clip, 2.5f).local[1].translation, Vec3(3, 0, 0));
}

TEST(ClipSampler, CubicSplineMatchesHandComputedHermite) {
  // Keys at 0 s and 2 s (Δ = 2): v0 = 0 with out-tangent 1/s, v1 = 1 with in-tangent 0. At u = ½ the glTF
  // spline is h00·v0 + h10·Δ·b0 + h01·v1 + h11·Δ·a1 = 0.5·0 + 0.125·2·1 + 0.5·1 + (−0.125)·2·0 = 0.75.
  const Skeleton skeleton = twoJoints();
  AnimationClip clip;
  Track<Vec3>& track = clip.tracksFor(0).translation;
  track.interpolation = Interpolation::kCubicSpline;
  track.times = {0.0f, 2.0f};
  track.values = {Vec3(9, 9, 9), Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(9, 9, 9)};
  ASSERT_TRUE(clip.validate(skeleton.jointCount()).ok());
  EXPECT_NEAR(samplePose(skeleton, clip, 1.0f).local[0].translation.x(), 0.75f, 1e-6f);
  // u = ¼: h10 = 1/64 − 2/16 + 1/4 = 0.140625, h01 = −2/64 + 3/16 = 0.15625 → 0.28125 + 0.15625.
  EXPECT_NEAR(samplePose(skeleton, clip, 0.5f).local[0].translation.x(), 0.4375f, 1e-6f);
  EXPECT_EQ(samplePose(skeleton, clip, 0.0f).local[0].translation, Vec3(0, 0, 0));
  EXPECT_EQ(samplePose(skeleton, clip, 2.0f).local[0].translation, Vec3(1, 0, 0));
}

TEST(ClipSampler, CubicSplineRotationIsNormalized) {
  const Skeleton skeleton = twoJoints();
  AnimationClip clip;
  Track<Quat>& track = clip.tracksFor(0).rotation;
  track.interpolation = Interpolation::kCubicSpline;
  track.times = {0.0f, 1.0f};
  const Quat zero(0, 0, 0, 0);
  track.values = {zero, Quat::Identity(), zero, zero, aboutZ(kHalfPi), zero};
  const Quat mid = samplePose(skeleton, clip, 0.5f).local[0].rotation;
  EXPECT_NEAR(mid.norm(), 1.0f, 1e-6f);
  // With zero tangents the spline is (1−h)·q0 + h·q1 with h = ½ at the middle: the normalized sum is 45°.
  EXPECT_LT(angleBetween(mid, aboutZ(kHalfPi * 0.5f)), 1e-5f);
}

TEST(ClipSampler, ClampsBeforeAndAfterTheRange) {
  const Skeleton skeleton = twoJoints();
  AnimationClip clip;
  Track<Vec3>& track = clip.tracksFor(0).translation;
  track.times = {1.0f, 2.0f};
  track.values = {Vec3(1, 1, 1), Vec3(2, 2, 2)};
  EXPECT_EQ(samplePose(skeleton, clip, -5.0f).local[0].translation, Vec3(1, 1, 1));
  EXPECT_EQ(samplePose(skeleton, clip, 0.5f).local[0].translation, Vec3(1, 1, 1));
  EXPECT_EQ(samplePose(skeleton, clip, 2.5f).local[0].translation, Vec3(2, 2, 2));
  EXPECT_EQ(samplePose(skeleton, clip, 1e9f).local[0].translation, Vec3(2, 2, 2));
  EXPECT_EQ(samplePose(skeleton, clip, std::numeric_limits<float>::quiet_NaN()).local[0].translation,
            Vec3(1, 1, 1));
}

TEST(ClipSampler, UntrackedJointsAndPropertiesKeepTheirRest) {
  const Skeleton skeleton = twoJoints();
  AnimationClip clip;
  clip.tracksFor(0).rotation.times = {0.0f, 1.0f};
  clip.tracksFor(0).rotation.values = {Quat::Identity(), aboutZ(1.0f)};
  Pose pose = Pose::rest(skeleton);
  pose.local[1].translation = Vec3(7, 7, 7);  // stale data must be overwritten by rest
  ClipSampler sampler(skeleton, clip);
  sampler.sample(0.5f, pose);
  EXPECT_EQ(pose.local[0].translation, skeleton.restPose[0].translation);
  EXPECT_EQ(pose.local[0].scale, skeleton.restPose[0].scale);
  EXPECT_EQ(pose.local[1].translation, skeleton.restPose[1].translation);
  EXPECT_EQ(pose.local[1].rotation.coeffs(), skeleton.restPose[1].rotation.coeffs());
  EXPECT_EQ(pose.local[1].scale, skeleton.restPose[1].scale);
}

TEST(ClipSampler, ForwardPlaybackEqualsRandomAccess) {
  const Character character = testing::makeSyntheticCharacter();
  const Skeleton& skeleton = character.skeletons[0];
  const AnimationClip& clip = character.clips[0];
  std::vector<float> times;
  for (int step = -10; step <= 130; ++step) times.push_back(static_cast<float>(step) / 120.0f);
  ClipSampler forward(skeleton, clip);
  std::vector<Pose> played;
  for (float time : times) {
    Pose pose = Pose::rest(skeleton);
    forward.sample(time, pose);
    played.push_back(pose);
  }
  std::vector<size_t> order(times.size());
  for (size_t i = 0; i < order.size(); ++i) order[i] = i;
  std::shuffle(order.begin(), order.end(), std::mt19937(3));
  ClipSampler random(skeleton, clip);
  for (size_t i : order) {
    Pose pose = Pose::rest(skeleton);
    random.sample(times[i], pose);
    for (int joint = 0; joint < skeleton.jointCount(); ++joint) {
      ASSERT_EQ(pose.local[joint].translation, played[i].local[joint].translation) << "time " << times[i];
      ASSERT_EQ(pose.local[joint].rotation.coeffs(), played[i].local[joint].rotation.coeffs())
          << "time " << times[i];
      ASSERT_EQ(pose.local[joint].scale, played[i].local[joint].scale);
    }
  }
}

TEST(ClipSampler, KeyTimesReproduceKeyValues) {
  const Character character = testing::makeSyntheticCharacter();
  const Skeleton& skeleton = character.skeletons[0];
  const AnimationClip& clip = character.clips[0];
  ClipSampler sampler(skeleton, clip);
  Pose pose = Pose::rest(skeleton);
  const JointTracks& tracks = clip.tracks[2];
  for (int k = 0; k < tracks.translation.keyCount(); ++k) {
    sampler.sample(tracks.translation.times[k], pose);
    EXPECT_LT((pose.local[tracks.joint].translation - tracks.translation.keyValue(k)).norm(), 1e-6f)
        << "key " << k;
  }
}

}  // namespace
}  // namespace rigforge
