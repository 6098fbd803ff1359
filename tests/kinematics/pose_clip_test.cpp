#include "rigforge/kinematics/pose_clip.hpp"

#include <gtest/gtest.h>

#include <vector>

namespace rigforge {
namespace {

Skeleton threeJoints() {
  Skeleton skeleton;
  skeleton.addJoint("root", kNoParent);
  skeleton.addJoint("still", 0, {Vec3(0.0f, 1.0f, 0.0f), Quat::Identity(), Vec3::Ones()});
  skeleton.addJoint("turning", 1);
  return skeleton;
}

TEST(PoseClip, TracksOnlyForJointsThatMove) {
  const Skeleton skeleton = threeJoints();
  const std::vector<float> times = {0.0f, 0.5f, 1.0f};
  std::vector<Transform> locals;
  for (int f = 0; f < 3; ++f) {
    for (int j = 0; j < 3; ++j) {
      Transform local = skeleton.restPose[static_cast<size_t>(j)];
      if (j == 0) local.translation = Vec3(0.0f, 0.0f, static_cast<float>(f));
      if (j == 2) local.rotation = Quat(Eigen::AngleAxisf(0.3f * static_cast<float>(f), Vec3::UnitY()));
      locals.push_back(local);
    }
  }
  const AnimationClip clip = bakeClip(skeleton, locals, times, "baked", 0);
  EXPECT_TRUE(clip.validate(3).ok());
  ASSERT_EQ(clip.tracks.size(), 2u);
  EXPECT_EQ(clip.findTracks(1), nullptr);
  EXPECT_EQ(clip.findTracks(0)->translation.keyCount(), 3);
  EXPECT_TRUE(clip.findTracks(0)->rotation.empty());
  EXPECT_EQ(clip.findTracks(2)->rotation.keyCount(), 3);
  EXPECT_FLOAT_EQ(clip.duration(), 1.0f);
}

TEST(PoseClip, EveryJointKeyedForOnePose) {
  const Skeleton skeleton = threeJoints();
  std::vector<Transform> locals = skeleton.restPose;
  locals[2].rotation = Quat(Eigen::AngleAxisf(0.3f, Vec3::UnitY()));
  const std::vector<float> times = {0.0f};
  const AnimationClip clip = bakeClip(skeleton, locals, times, "ik", 0, BakedTracks::kEvery);
  EXPECT_TRUE(clip.validate(3).ok());
  ASSERT_EQ(clip.tracks.size(), 3u);
  for (int j = 0; j < 3; ++j) {
    const JointTracks* tracks = clip.findTracks(j);
    ASSERT_NE(tracks, nullptr);
    EXPECT_EQ(tracks->translation.keyCount(), 1);
    EXPECT_EQ(tracks->rotation.keyCount(), 1);
    EXPECT_EQ(tracks->scale.keyCount(), 1);
  }
  EXPECT_TRUE(clip.findTracks(1)->translation.values[0].isApprox(Vec3(0.0f, 1.0f, 0.0f)));
  EXPECT_TRUE(clip.findTracks(2)->rotation.values[0].isApprox(locals[2].rotation));
}

}  // namespace
}  // namespace rigforge
