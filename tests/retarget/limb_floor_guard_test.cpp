#include "limb_floor_guard.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

#include "rigforge/kinematics/forward_kinematics.hpp"

namespace rigforge {
namespace {

// A shoulder, an arm of two 30 cm bones and a hand, hanging from a fixed body joint at 1 m, and a hull of
// four points per limb joint: at the joint and on a 5 cm ring around its bone's middle, each carried
// rigidly by that joint (a bare skeleton's hull would have the joints alone).
struct Arm {
  Skeleton skeleton;
  BodyHull hull;
  std::vector<int> chain = {1, 2, 3};

  Arm() {
    skeleton.name = "arm";
    const auto add = [&](const char* name, int parent, const Vec3& offset) {
      skeleton.jointNames.push_back(name);
      skeleton.parents.push_back(parent);
      Transform rest;
      rest.translation = offset;
      skeleton.restPose.push_back(rest);
    };
    add("body", kNoParent, Vec3(0.0f, 1.0f, 0.0f));
    add("upper", 0, Vec3(0.2f, 0.0f, 0.0f));
    add("fore", 1, Vec3(0.3f, 0.0f, 0.0f));
    add("hand", 2, Vec3(0.3f, 0.0f, 0.0f));
    hull.offsets.push_back(0);
    for (int j = 0; j < 4; ++j) {
      const auto point = [&](const Vec3& local) {
        BodyHull::Point p;
        p.joints = {j, 0, 0, 0};
        p.local[0] = local;
        hull.points.push_back(p);
      };
      point(Vec3::Zero());
      if (j == 1 || j == 2) {
        point(Vec3(0.15f, -0.05f, 0.0f));
        point(Vec3(0.15f, 0.0f, 0.05f));
        point(Vec3(0.15f, 0.0f, -0.05f));
      }
      hull.offsets.push_back(static_cast<int>(hull.points.size()));
    }
  }
};

// Lowest height of the points of the upper arm and the forearm in `pose`.
float lowestOfArm(const Arm& arm, const Pose& pose) {
  std::vector<Transform> world(pose.local.size());
  computeWorldTransforms(arm.skeleton.parents, pose.local, world);
  float lowest = std::numeric_limits<float>::max();
  for (int joint : {1, 2}) {
    for (const BodyHull::Point& point : arm.hull.pointsOf(joint))
      lowest = std::min(lowest, world[static_cast<size_t>(joint)].apply(point.local[0]).y());
  }
  return lowest;
}

// The arm bent down at the elbow so that the elbow's ring dips under a floor at `floor`: the upper arm
// points down and out, the forearm back up to the hand.
Pose bentDown() {
  Arm arm;
  Pose pose = Pose::rest(arm.skeleton);
  pose.local[1].rotation = Quat(Eigen::AngleAxisf(-1.0f, Vec3::UnitZ()));
  pose.local[2].rotation = Quat(Eigen::AngleAxisf(2.0f, Vec3::UnitZ()));
  return pose;
}

struct Guarded {
  Pose pose;
  float angle = 0.0f;
  std::vector<Transform> before, after;  // model transforms
};

Guarded guard(const Arm& arm, const Pose& start, float floor) {
  Guarded out;
  out.pose = start;
  out.before.resize(start.local.size());
  computeWorldTransforms(arm.skeleton.parents, start.local, out.before);
  LimbFloorGuard limbGuard;
  limbGuard.bind(arm.hull, arm.skeleton.parents, arm.chain);
  out.angle = limbGuard.apply(out.pose, out.before, Vec3::UnitY(), floor);
  out.after.resize(start.local.size());
  computeWorldTransforms(arm.skeleton.parents, out.pose.local, out.after);
  return out;
}

TEST(LimbFloorGuard, LeavesALimbAboveTheFloorAsItIs) {
  const Arm arm;
  const Pose pose = bentDown();
  const float floor = lowestOfArm(arm, pose) - 0.01f;
  const Guarded guarded = guard(arm, pose, floor);
  EXPECT_EQ(guarded.angle, 0.0f);
  for (size_t j = 0; j < pose.local.size(); ++j)
    EXPECT_TRUE(guarded.pose.local[j].rotation.isApprox(pose.local[j].rotation, 0.0f)) << j;
}

TEST(LimbFloorGuard, TurnsTheLimbByTheSmallestAngleThatClearsTheFloorAndKeepsTheHand) {
  const Arm arm;
  const Pose pose = bentDown();
  const float start = lowestOfArm(arm, pose);
  const float floor = start + 0.06f;  // the elbow's ring 6 cm under the floor
  const Guarded guarded = guard(arm, pose, floor);
  ASSERT_NE(guarded.angle, 0.0f);
  EXPECT_GE(lowestOfArm(arm, guarded.pose), floor - 1e-4f);
  // The hand stays where it was, turned as it was; the shoulder's joint does not move.
  EXPECT_LT((guarded.after[3].translation - guarded.before[3].translation).norm(), 1e-5f);
  EXPECT_LT(guarded.after[3].rotation.angularDistance(guarded.before[3].rotation), 1e-4f);
  EXPECT_LT((guarded.after[1].translation - guarded.before[1].translation).norm(), 1e-6f);
  // No smaller turn either way clears the floor (checked on a 0.05° grid about the same line).
  const Vec3 axis = (guarded.before[3].translation - guarded.before[1].translation).normalized();
  const float smallest = std::abs(guarded.angle);
  for (float trial = 0.0f; trial < smallest - 1e-3f; trial += 0.05f * std::numbers::pi_v<float> / 180.0f) {
    for (float sign : {1.0f, -1.0f}) {
      Pose turned = pose;
      const Quat turn(Eigen::AngleAxisf(sign * trial, axis));
      turned.local[1].rotation = (turn * pose.local[1].rotation).normalized();  // the body joint is unturned
      EXPECT_LT(lowestOfArm(arm, turned), floor) << sign * trial;
    }
  }
}

TEST(LimbFloorGuard, RaisesTheLowestPointAsFarAsItCanWhenNoTurnClearsTheFloor) {
  const Arm arm;
  const Pose pose = bentDown();
  const float floor = 2.0f;  // above the shoulder: no swivel clears it
  const Guarded guarded = guard(arm, pose, floor);
  const float best = lowestOfArm(arm, guarded.pose);
  EXPECT_GT(best, lowestOfArm(arm, pose));
  EXPECT_LT((guarded.after[3].translation - guarded.before[3].translation).norm(), 1e-5f);
  // Within a grid step (2.5°) of the best turn a fine search finds.
  const Vec3 axis = (guarded.before[3].translation - guarded.before[1].translation).normalized();
  float finest = -std::numeric_limits<float>::max();
  for (float trial = -std::numbers::pi_v<float>; trial <= std::numbers::pi_v<float>; trial += 0.001f) {
    Pose turned = pose;
    turned.local[1].rotation = (Quat(Eigen::AngleAxisf(trial, axis)) * pose.local[1].rotation).normalized();
    finest = std::max(finest, lowestOfArm(arm, turned));
  }
  EXPECT_GT(best, finest - 0.003f);
}

TEST(LimbFloorGuard, AChainOfTwoJointsIsLeftAlone) {
  Arm arm;
  arm.chain = {2, 3};
  const Pose pose = bentDown();
  Guarded out;
  out.pose = pose;
  std::vector<Transform> world(pose.local.size());
  computeWorldTransforms(arm.skeleton.parents, pose.local, world);
  LimbFloorGuard limbGuard;
  limbGuard.bind(arm.hull, arm.skeleton.parents, arm.chain);
  EXPECT_EQ(limbGuard.apply(out.pose, world, Vec3::UnitY(), 5.0f), 0.0f);
}

}  // namespace
}  // namespace rigforge
