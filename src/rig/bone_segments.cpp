#include "bone_segments.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>
#include <utility>

#include "rigforge/kinematics/forward_kinematics.hpp"

namespace rigforge {

Result<BoneSet> buildBoneSet(const Skeleton& skeleton, std::span<const int> deformJoints,
                             float leafLengthFraction) {
  if (Status status = skeleton.validate(); !status) return status.error();
  if (skeleton.empty()) {
    return makeError(ErrorCode::kInvalidData, "expected a skeleton with at least one joint, found none");
  }
  if (!(leafLengthFraction >= 0.0f) || !std::isfinite(leafLengthFraction)) {
    return makeError(ErrorCode::kUsage, "leaf length fraction: expected a finite value >= 0, found " +
                                            std::to_string(leafLengthFraction));
  }
  BoneSet set;
  if (deformJoints.empty()) {
    for (int joint = 0; joint < skeleton.jointCount(); ++joint) set.joints.push_back(joint);
  } else {
    std::vector<bool> seen(skeleton.jointCount(), false);
    for (std::size_t i = 0; i < deformJoints.size(); ++i) {
      const int joint = deformJoints[i];
      if (joint < 0 || joint >= skeleton.jointCount()) {
        return makeError(ErrorCode::kUsage,
                         "deforming joints[" + std::to_string(i) + "]: expected a joint index in [0, " +
                             std::to_string(skeleton.jointCount()) + "), found " + std::to_string(joint));
      }
      if (seen[joint]) {
        return makeError(ErrorCode::kUsage, "deforming joints[" + std::to_string(i) +
                                                "]: expected each joint once, found joint '" +
                                                skeleton.jointNames[joint] + "' again");
      }
      seen[joint] = true;
      set.joints.push_back(joint);
    }
  }
  const std::vector<Mat4> model = computeModelMatrices(skeleton, Pose::rest(skeleton));
  const auto position = [&](int joint) -> Vec3 { return model[joint].block<3, 1>(0, 3); };
  for (int bone = 0; bone < set.boneCount(); ++bone) {
    const int joint = set.joints[bone];
    set.segmentBegin.push_back(static_cast<int>(set.segments.size()));
    const std::vector<int> children = skeleton.children(joint);
    for (int child : children) set.segments.push_back({position(joint), position(child), bone});
    if (!children.empty()) continue;
    const int parent = skeleton.parents[joint];
    const float parentLength = parent == kNoParent ? 0.0f : (position(joint) - position(parent)).norm();
    Vec3 axis = model[joint].block<3, 1>(0, 1);
    axis = axis.norm() > 0.0f ? axis.normalized() : Vec3::UnitY();
    set.segments.push_back(
        {position(joint), position(joint) + axis * (leafLengthFraction * parentLength), bone});
  }
  set.segmentBegin.push_back(static_cast<int>(set.segments.size()));
  return set;
}

float distanceToSegment(const Vec3& point, const Vec3& a, const Vec3& b, Vec3* closest) {
  const Vec3 ab = b - a;
  const float lengthSquared = ab.squaredNorm();
  float t = lengthSquared > 0.0f ? (point - a).dot(ab) / lengthSquared : 0.0f;
  t = std::clamp(t, 0.0f, 1.0f);
  const Vec3 nearest = a + t * ab;
  if (closest != nullptr) *closest = nearest;
  return (point - nearest).norm();
}

void distancesToBones(const BoneSet& bones, const Vec3& point, std::span<float> distance,
                      std::span<Vec3> closest) {
  for (int bone = 0; bone < bones.boneCount(); ++bone) {
    float best = std::numeric_limits<float>::infinity();
    Vec3 bestPoint = bones.segments.empty() ? point : bones.segments[bones.segmentBegin[bone]].start;
    for (int s = bones.segmentBegin[bone]; s < bones.segmentBegin[bone + 1]; ++s) {
      Vec3 nearest;
      const float d = distanceToSegment(point, bones.segments[s].start, bones.segments[s].end, &nearest);
      if (d < best) {
        best = d;
        bestPoint = nearest;
      }
    }
    distance[bone] = best;
    closest[bone] = bestPoint;
  }
}

int sharedJointOwner(const BoneSet& bones, const Vec3& point, int first, int second, float tolerance) {
  for (const auto& [parent, child] : {std::pair{first, second}, std::pair{second, first}}) {
    for (int in = bones.segmentBegin[parent]; in < bones.segmentBegin[parent + 1]; ++in) {
      const BoneSegment& incoming = bones.segments[in];
      for (int out = bones.segmentBegin[child]; out < bones.segmentBegin[child + 1]; ++out) {
        const BoneSegment& outgoing = bones.segments[out];
        const Vec3 joint = outgoing.start;
        if ((incoming.end - joint).norm() > tolerance) continue;
        // Strictly beyond the parent's end and behind the child's start: on a straight chain the plane
        // through the joint is neither, and its points stay shared.
        const Vec3 offset = point - joint;
        const Vec3 parentDirection = (incoming.end - incoming.start).normalized();
        const Vec3 childDirection = (outgoing.end - outgoing.start).normalized();
        if (offset.dot(parentDirection) > tolerance && offset.dot(childDirection) < -tolerance) return child;
      }
    }
  }
  return -1;
}

}  // namespace rigforge
