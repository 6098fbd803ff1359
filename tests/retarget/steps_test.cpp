#include <gtest/gtest.h>

#include <random>

#include "correction_smoothing.hpp"
#include "ik_cleanup.hpp"
#include "rigforge/retarget/clip_bake.hpp"
#include "root_motion.hpp"
#include "target_rescale.hpp"

namespace rigforge {
namespace {

TEST(TargetRescale, LerpsBetweenSourceAndTargetLengths) {
  const Vec3 root(1.0f, 1.0f, 0.0f);
  const Vec3 vector(0.0f, -0.8f, 0.0f);
  EXPECT_LT((rescaleEffectorTarget(root, vector, 0.8f, 0.4f, 1.0f) - Vec3(1.0f, 0.6f, 0.0f)).norm(), 1e-6f);
  EXPECT_LT((rescaleEffectorTarget(root, vector, 0.8f, 0.4f, 0.0f) - Vec3(1.0f, 0.2f, 0.0f)).norm(), 1e-6f);
  EXPECT_LT((rescaleEffectorTarget(root, vector, 0.8f, 0.4f, 0.5f) - Vec3(1.0f, 0.4f, 0.0f)).norm(), 1e-6f);
  EXPECT_LT((rescaleEffectorTarget(root, vector, 0.0f, 0.4f, 1.0f) - Vec3(1.0f, 0.2f, 0.0f)).norm(), 1e-6f);
}

TEST(RootMotion, ScalesByHipHeightAndKeepsInPlace) {
  RootMotionOptions options;
  EXPECT_FLOAT_EQ(rootTranslationScale(1.0f, 0.6f, options), 0.6f);
  options.rootScale = 0.0f;
  EXPECT_FLOAT_EQ(rootTranslationScale(1.0f, 0.6f, options), 1.0f);
  const Vec3 moved = targetRootPosition(Vec3(2.0f, 1.0f, 3.0f), Quat::Identity(), 0.5f, Vec3::UnitY(),
                                        Vec3(0.1f, 0.4f, 0.2f), false);
  EXPECT_LT((moved - Vec3(1.0f, 0.5f, 1.5f)).norm(), 1e-6f);
  const Vec3 inPlace = targetRootPosition(Vec3(2.0f, 1.0f, 3.0f), Quat::Identity(), 0.5f, Vec3::UnitY(),
                                          Vec3(0.1f, 0.4f, 0.2f), true);
  EXPECT_LT((inPlace - Vec3(0.1f, 0.5f, 0.2f)).norm(), 1e-6f);
}

TEST(CorrectionSmoothing, KeepsAConstantAndDampsNoise) {
  std::mt19937 random(5);
  std::normal_distribution<float> noise(0.0f, 0.05f);
  const Quat base(Eigen::AngleAxisf(0.7f, Vec3(1.0f, 2.0f, 0.5f).normalized()));
  std::vector<Quat> constant(50, base);
  std::vector<Quat> scratch(50);
  smoothRotations(constant, scratch, 2.0f);
  for (const Quat& q : constant) EXPECT_LT(q.angularDistance(base), 1e-5f);
  std::vector<Quat> noisy;
  for (int f = 0; f < 50; ++f) {
    noisy.push_back((base * Quat(Eigen::AngleAxisf(noise(random), Vec3::UnitX()))).normalized());
    if (f % 2) noisy.back().coeffs() = -noisy.back().coeffs();  // sign flips are the same rotation
  }
  const auto roughness = [](const std::vector<Quat>& values) {
    double total = 0.0;
    for (size_t f = 1; f < values.size(); ++f) total += values[f].angularDistance(values[f - 1]);
    return total;
  };
  const double before = roughness(noisy);
  smoothRotations(noisy, scratch, 2.0f);
  EXPECT_LT(roughness(noisy), 0.3 * before);
}

TEST(ClipBake, FrameTimesFollowTheSourceOrTheRate) {
  AnimationClip clip;
  JointTracks tracks;
  tracks.rotation.times = {0.0f, 0.1f, 0.2f, 0.35f};
  tracks.rotation.values.assign(4, Quat::Identity());
  clip.tracks.push_back(tracks);
  EXPECT_EQ(retargetFrameTimes(clip, 0.0f), tracks.rotation.times);
  const std::vector<float> resampled = retargetFrameTimes(clip, 10.0f);
  ASSERT_EQ(resampled.size(), 5u);
  EXPECT_FLOAT_EQ(resampled.back(), 0.35f);
}

TEST(IkCleanup, DefaultSolversAndAReachedLeg) {
  IkCleanupOptions options;
  EXPECT_EQ(cleanupSolverKind(LimbKind::kLeg, 3, options), SolverKind::kTwoBone);
  EXPECT_EQ(cleanupSolverKind(LimbKind::kSpine, 4, options), SolverKind::kFabrik);
  options.solver = SolverKind::kDampedLeastSquares;
  EXPECT_EQ(cleanupSolverKind(LimbKind::kLeg, 3, options), SolverKind::kDampedLeastSquares);
  options.byKind.push_back({LimbKind::kSpine, SolverKind::kCcdBackward, std::nullopt});
  EXPECT_EQ(cleanupSolverKind(LimbKind::kSpine, 4, options), SolverKind::kCcdBackward);
  EXPECT_EQ(cleanupSolverKind(LimbKind::kLeg, 3, options), SolverKind::kDampedLeastSquares);

  Skeleton leg;
  leg.addJoint("hip", kNoParent, {Vec3(0.0f, 1.0f, 0.0f), Quat::Identity(), Vec3::Ones()});
  leg.addJoint("knee", 0, {Vec3(0.0f, -0.5f, 0.0f), Quat::Identity(), Vec3::Ones()});
  leg.addJoint("ankle", 1, {Vec3(0.0f, -0.5f, 0.0f), Quat::Identity(), Vec3::Ones()});
  leg.addJoint("toe", 2, {Vec3(0.0f, -0.05f, 0.1f), Quat::Identity(), Vec3::Ones()});
  IkCleanup cleanup;
  const std::vector<IkCleanup::ChainSpec> specs = {{{0, 1, 2}, LimbKind::kLeg}};
  ASSERT_TRUE(cleanup.bind(leg, specs, IkCleanupOptions{}).ok());
  EXPECT_EQ(cleanup.solverKind(0), SolverKind::kTwoBone);
  Pose pose = Pose::rest(leg);
  pose.local[1].rotation = Quat(Eigen::AngleAxisf(0.2f, Vec3::UnitX()));  // a slight bend gives the plane
  const Vec3 goal(0.0f, 0.3f, 0.2f);
  const SolveResult result = cleanup.solve(0, pose, goal, Quat::Identity());
  EXPECT_LT(result.positionError, 1e-3);
  // The ankle keeps the model orientation it had before the solve (the knee's bend), so the foot does not
  // swing with the leg.
  const Quat ankleModel = pose.local[0].rotation * pose.local[1].rotation * pose.local[2].rotation;
  EXPECT_LT(ankleModel.angularDistance(Quat(Eigen::AngleAxisf(0.2f, Vec3::UnitX()))), 1e-4f);
  EXPECT_GT(pose.local[1].rotation.angularDistance(Quat(Eigen::AngleAxisf(0.2f, Vec3::UnitX()))), 0.1f);
}

}  // namespace
}  // namespace rigforge
