#include <cmath>
#include <random>

#include "rigforge/eval/ik_comparison.hpp"
#include "rigforge/kinematics/forward_kinematics.hpp"

namespace rigforge {
namespace {

Quat randomRotation(std::mt19937& random, float maxAngle) {
  std::uniform_real_distribution<float> unit(-1.0f, 1.0f);
  Vec3 axis(unit(random), unit(random), unit(random));
  if (axis.norm() < 1e-3f) axis = Vec3::UnitY();
  return Quat(Eigen::AngleAxisf(maxAngle * unit(random), axis.normalized()));
}

Pose randomPose(const Skeleton& skeleton, std::mt19937& random, float maxAngle) {
  Pose pose = Pose::rest(skeleton);
  for (Transform& local : pose.local) local.rotation = randomRotation(random, maxAngle);
  return pose;
}

Vec3 effectorOf(const Skeleton& skeleton, const Pose& pose) {
  return computeJointPositions(skeleton, pose).back();
}

}  // namespace

const char* toString(IkTargetSet set) {
  switch (set) {
    case IkTargetSet::kReachable:
      return "reachable";
    case IkTargetSet::kUnreachable:
      return "unreachable";
    case IkTargetSet::kTracking:
      return "tracking";
  }
  return "reachable";
}

IkBenchChain makeBenchChain(int joints, unsigned seed) {
  std::mt19937 random(seed);
  std::uniform_real_distribution<float> length(0.05f, 0.3f);
  std::uniform_real_distribution<float> lean(-0.5f, 0.5f);
  IkBenchChain bench;
  bench.skeleton.name = "bench-chain-" + std::to_string(joints);
  for (int j = 0; j < joints; ++j) {
    Transform rest;
    if (j > 0) {
      const float bone = length(random);
      rest.translation = Vec3(lean(random), 1.0f, lean(random)).normalized() * bone;
      bench.reach += bone;
    }
    bench.skeleton.addJoint("joint" + std::to_string(j), j - 1, rest);
    bench.chain.joints.push_back(j);
  }
  bench.chain.name = "joint0:joint" + std::to_string(joints - 1);
  return bench;
}

std::vector<IkBenchCase> makeBenchCases(const IkBenchChain& chain, IkTargetSet set, int count,
                                        unsigned seed) {
  std::mt19937 random(seed);
  const Skeleton& skeleton = chain.skeleton;
  const Pose bent = randomPose(skeleton, random, 0.4f);
  std::vector<IkBenchCase> cases;
  if (set == IkTargetSet::kTracking) {
    // Each joint drifts about its own fixed axis by 0.02 rad per frame; the target follows the effector.
    std::vector<Quat> drift;
    for (int j = 0; j < skeleton.jointCount(); ++j) drift.push_back(randomRotation(random, 1.0f));
    Pose moving = bent;
    for (int frame = 0; frame < count; ++frame) {
      for (int j = 0; j < skeleton.jointCount(); ++j) {
        const Eigen::AngleAxisf axis(drift[j]);
        moving.local[j].rotation =
            (Quat(Eigen::AngleAxisf(0.02f, axis.axis())) * moving.local[j].rotation).normalized();
      }
      cases.push_back({bent, effectorOf(skeleton, moving)});
    }
    return cases;
  }
  std::uniform_real_distribution<float> beyond(1.2f, 2.0f);
  const Vec3 root = skeleton.restPose[0].translation;
  while (static_cast<int>(cases.size()) < count) {
    const Vec3 reached = effectorOf(skeleton, randomPose(skeleton, random, 1.2f));
    const float far = beyond(random);
    if ((reached - root).norm() < 1e-3f * static_cast<float>(chain.reach)) continue;
    if (set == IkTargetSet::kReachable) {
      cases.push_back({bent, reached});
    } else {
      cases.push_back({bent, root + (reached - root).normalized() * static_cast<float>(chain.reach) * far});
    }
  }
  return cases;
}

}  // namespace rigforge
