#include "rigforge/kinematics/pose_frames.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>
#include <utility>
#include <vector>

#include "rigforge/kinematics/pose_clip.hpp"
#include "support/test_math.hpp"
#include "synthetic_character.hpp"

namespace rigforge {
namespace {

Skeleton pelvisAndLeg() {
  Skeleton skeleton;
  skeleton.addJoint("root", kNoParent, Transform{Vec3(0, 1, 0)});
  skeleton.addJoint("pelvis", 0, Transform{Vec3(0, 0.1f, 0.02f), testing::aboutZ(0.2f), Vec3(1, 1, 1)});
  skeleton.addJoint("leg", 1, Transform{Vec3(0.1f, -0.4f, 0), Quat::Identity(), Vec3(1, 1.5f, 1)});
  return skeleton;
}

// Frames in which every joint turns and the pelvis moves, from a fixed seed.
PoseFrames movingFrames(const Skeleton& skeleton, size_t frames) {
  PoseFrames made = PoseFrames::repeat(skeleton.restPose, 1, frames);
  std::mt19937 random(3);
  Pose pose = Pose::rest(skeleton);
  for (size_t f = 0; f < frames; ++f) {
    for (Transform& local : pose.local) local.rotation = testing::randomRotation(random, 1.0f);
    pose.local[1].translation = Vec3(0.01f * static_cast<float>(f), 0.1f, 0.02f);
    made.store(f, pose);
  }
  return made;
}

TEST(PoseFrames, RepeatHoldsTheBasePoseInEveryFrame) {
  const Skeleton skeleton = pelvisAndLeg();
  const PoseFrames frames = PoseFrames::repeat(skeleton.restPose, 1, 4);
  EXPECT_EQ(frames.frameCount(), 4u);
  EXPECT_EQ(frames.jointCount(), 3u);
  for (size_t f = 0; f < 4; ++f) {
    for (size_t j = 0; j < 3; ++j) {
      const Transform local = frames.local(f, j);
      EXPECT_EQ(local.translation, skeleton.restPose[j].translation);
      EXPECT_EQ(local.rotation.coeffs(), skeleton.restPose[j].rotation.coeffs());
      EXPECT_EQ(local.scale, skeleton.restPose[j].scale);
    }
  }
}

TEST(PoseFrames, StoreThenLoadGivesThePoseBackAndKeepsTheOtherTranslationsAndScales) {
  const Skeleton skeleton = pelvisAndLeg();
  const PoseFrames frames = movingFrames(skeleton, 5);
  Pose pose = Pose::rest(skeleton);
  frames.load(3, pose);
  EXPECT_EQ(pose.local[1].translation, Vec3(0.03f, 0.1f, 0.02f));
  EXPECT_EQ(pose.local[2].translation, skeleton.restPose[2].translation);
  EXPECT_EQ(pose.local[2].scale, skeleton.restPose[2].scale);
  for (size_t j = 0; j < 3; ++j) {
    EXPECT_EQ(pose.local[j].rotation.coeffs(), frames.rotationsOf(3)[j].coeffs());
    const Transform local = frames.local(3, j);
    EXPECT_EQ(local.translation, pose.local[j].translation);
    EXPECT_EQ(local.rotation.coeffs(), pose.local[j].rotation.coeffs());
    EXPECT_EQ(local.scale, pose.local[j].scale);
  }
  const std::vector<Transform> whole = frames.toTransforms();
  ASSERT_EQ(whole.size(), 15u);
  EXPECT_EQ(whole[3 * 3 + 1].translation, Vec3(0.03f, 0.1f, 0.02f));
}

TEST(PoseFrames, BakingTheFramesGivesTheClipOfTheirTransforms) {
  const Skeleton skeleton = pelvisAndLeg();
  const PoseFrames frames = movingFrames(skeleton, 6);
  const std::vector<float> times = {0.0f, 0.1f, 0.2f, 0.3f, 0.4f, 0.5f};
  const AnimationClip compact = bakeClip(skeleton, frames, times, "walk", 0);
  const AnimationClip whole = bakeClip(skeleton, frames.toTransforms(), times, "walk", 0);
  ASSERT_EQ(compact.tracks.size(), whole.tracks.size());
  ASSERT_EQ(compact.tracks.size(), 3u);
  for (size_t t = 0; t < compact.tracks.size(); ++t) {
    EXPECT_EQ(compact.tracks[t].joint, whole.tracks[t].joint);
    EXPECT_EQ(compact.tracks[t].translation.values, whole.tracks[t].translation.values);
    EXPECT_EQ(compact.tracks[t].scale.values, whole.tracks[t].scale.values);
    ASSERT_EQ(compact.tracks[t].rotation.values.size(), 6u);
    for (size_t k = 0; k < 6; ++k)
      EXPECT_EQ(compact.tracks[t].rotation.values[k].coeffs(), whole.tracks[t].rotation.values[k].coeffs());
  }
  // Only the pelvis moves; no joint scales away from its rest.
  EXPECT_TRUE(compact.findTracks(0)->translation.empty());
  EXPECT_FALSE(compact.findTracks(1)->translation.empty());
  EXPECT_TRUE(compact.findTracks(2)->scale.empty());
}

// Over several blocks of frames (random rotations flip hemisphere often, across block ends too), baking
// frames given away gives the copy's clip to the bit and leaves the frames without rotations.
TEST(PoseFrames, BakingFramesGivenAwayReleasesThemAndGivesTheSameClip) {
  const Skeleton skeleton = pelvisAndLeg();
  const size_t count = 2 * PoseFrames::kBlockFrames + 300;
  PoseFrames frames = movingFrames(skeleton, count);
  ASSERT_EQ(frames.blocks.size(), 3u);
  std::vector<float> times(count);
  for (size_t f = 0; f < count; ++f) times[f] = static_cast<float>(f) / 30.0f;
  const AnimationClip kept = bakeClip(skeleton, frames, times, "walk", 0);
  const AnimationClip released = bakeClip(skeleton, std::move(frames), times, "walk", 0);
  EXPECT_TRUE(frames.blocks.empty());
  ASSERT_EQ(released.tracks.size(), kept.tracks.size());
  for (size_t t = 0; t < kept.tracks.size(); ++t) {
    const JointTracks& a = released.tracks[t];
    const JointTracks& b = kept.tracks[t];
    EXPECT_EQ(a.joint, b.joint);
    ASSERT_EQ(a.rotation.values.size(), b.rotation.values.size());
    for (size_t k = 0; k < a.rotation.values.size(); ++k)
      ASSERT_TRUE(a.rotation.values[k].coeffs() == b.rotation.values[k].coeffs()) << t << " " << k;
    EXPECT_EQ(a.translation.values, b.translation.values);
    EXPECT_EQ(a.rotation.times, b.rotation.times);
  }
  const JointTracks* leg = released.findTracks(2);
  ASSERT_NE(leg, nullptr);
  ASSERT_EQ(leg->rotation.values.size(), count);
  for (size_t k = 1; k < count; ++k)
    EXPECT_GE(leg->rotation.values[k].dot(leg->rotation.values[k - 1]), 0.0f) << "one hemisphere, key " << k;
}

TEST(PoseFrames, ANonFiniteRotationOrTranslationIsFound) {
  const Skeleton skeleton = pelvisAndLeg();
  PoseFrames frames = movingFrames(skeleton, 3);
  EXPECT_TRUE(frames.finite());
  frames.translations[2].y() = std::numeric_limits<float>::quiet_NaN();
  EXPECT_FALSE(frames.finite());
  frames = movingFrames(skeleton, 3);
  frames.rotationsOf(1)[1].w() = std::numeric_limits<float>::infinity();
  EXPECT_FALSE(frames.finite());
}

}  // namespace
}  // namespace rigforge
