#pragma once

#include <span>
#include <vector>

#include "rigforge/core/math.hpp"
#include "rigforge/core/result.hpp"
#include "rigforge/core/skeleton.hpp"

namespace rigforge {

// One straight piece of a bone in model space. A joint with several children owns one segment per child; a
// leaf joint owns a short segment along its own +Y axis (or a point when it has no parent to measure by).
struct BoneSegment {
  Vec3 start = Vec3::Zero();  // model space, metres: the joint's rest position
  Vec3 end = Vec3::Zero();    // model space, metres: the child's rest position (or the leaf's tip)
  int bone = 0;               // index into BoneSet::joints
};

// The deforming bones a skin-weights method distributes weights over: bone b moves with skeleton joint
// joints[b], and its shape is the union of its segments (segments are grouped by bone, in bone order).
// Built once from the skeleton's model-space rest pose; every weights method reads it.
struct BoneSet {
  std::vector<int> joints;            // per bone: skeleton joint index
  std::vector<BoneSegment> segments;  // grouped by bone; segmentBegin[b] .. segmentBegin[b + 1]
  std::vector<int> segmentBegin;      // #bones + 1 offsets into segments

  int boneCount() const { return static_cast<int>(joints.size()); }
};

// Builds the bones of `deformJoints` (every joint when empty) from the skeleton's rest pose. A leaf joint's
// segment runs along its model-space +Y for `leafLengthFraction` × the length of its parent bone. Fails on an
// invalid skeleton, a joint index out of range or listed twice.
Result<BoneSet> buildBoneSet(const Skeleton& skeleton, std::span<const int> deformJoints,
                             float leafLengthFraction = 0.5f);

// Distance from `point` to the segment [a, b] (a point when a == b); `closest` receives the nearest point.
float distanceToSegment(const Vec3& point, const Vec3& a, const Vec3& b, Vec3* closest = nullptr);

// Distance from `point` to every bone (the nearest of its segments), written to `distance` (#bones) and the
// nearest point of each bone to `closest` (#bones).
void distancesToBones(const BoneSet& bones, const Vec3& point, std::span<float> distance,
                      std::span<Vec3> closest);

// Which of two bones owns `point` when both are nearest at a joint they share, the end of a segment of one
// (the parent) being the start of a segment of the other (the child): the child, when the point lies beyond
// the parent's end and behind the child's start by more than `tolerance` metres, on the outside of a bend:
// the heel behind and below the ankle, the point of the elbow, the top of the shoulder, all of which move
// with the child bone. -1 otherwise (no shared joint, or a point of the plane through a straight chain's
// joint).
int sharedJointOwner(const BoneSet& bones, const Vec3& point, int first, int second, float tolerance);

}  // namespace rigforge
