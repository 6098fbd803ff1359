#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include "rigforge/armature/armature_analysis.hpp"
#include "rigforge/armature/limb_label.hpp"
#include "rigforge/core/animation.hpp"
#include "rigforge/core/math.hpp"
#include "rigforge/core/skeleton.hpp"
#include "rigforge/eval/retarget_output_metrics.hpp"
#include "rigforge/retarget/body_hull.hpp"
#include "rigforge/retarget/clip_foot_contacts.hpp"

// The pieces measureRetargetOutput composes (include/rigforge/eval/retarget_output_metrics.hpp).
namespace rigforge {

// A foot both characters have, as the retargeter's RetargetFoot defines it: the source leg whose contacts
// count, each side's ankle (the leg's two-bone core end) and the joints of the foot.
struct OutputFoot {
  LimbLabel leg = LimbLabel::kLegL;  // the source leg's label (clipFootContacts' spans name it)
  int sourceAnkle = -1;              // source skeleton joint
  int outputAnkle = -1;              // output skeleton joint
  std::vector<int> sourceJoints;     // the ankle, every joint of the leg below it, and the leg tip
  std::vector<int> outputJoints;     // the same on the output
};

// A segment of each skeleton whose model-space directions are compared: from → to, joint indices.
struct SegmentPair {
  int sourceFrom = -1;
  int sourceTo = -1;
  int outputFrom = -1;
  int outputTo = -1;
};

// What of the two skeletons is compared, from their chain map.
struct MatchedParts {
  std::vector<OutputFoot> feet;       // one per matched leg with a two-bone core on both sides
  std::vector<SegmentPair> segments;  // arms and legs: upper and lower bone of the two-bone core (hip →
                                      // knee → ankle, shoulder → elbow → wrist); spine: root → end
};

// The feet and segments of the chains matchSkeletons pairs between `source` and `output`.
MatchedParts matchParts(const ArmatureAnalysis& source, const ArmatureAnalysis& output);

// The inputs of one measurement, checked and analysed.
struct MeasureSetup {
  const Skeleton& sourceSkeleton;
  const AnimationClip& sourceClip;
  const Skeleton& outputSkeleton;
  const AnimationClip& outputClip;
  float sourceFps = 30.0f;  // the source clip's frame rate (30 when it has none), frames per second
  Vec3 sourceUp;            // unit, source model space (snappedUp)
  Vec3 outputUp;            // unit, output model space (snappedUp)
  Quat alignment;           // source model → output model (alignBodyFrames)
  MatchedParts parts;
  BodyHull hull;  // the output's body in its rest pose
};

// Both motions sampled at the measured frames.
struct SampledMotion {
  std::vector<Vec3> sourcePositions;    // frames × source joints, source model space, metres
  std::vector<Vec3> outputPositions;    // frames × output joints, output model space, metres
  std::vector<float> bodyLowest;        // per frame: lowest output hull point along up, metres
  std::vector<float> soles;             // frames × feet: lowest output hull point of each foot, metres
  std::vector<float> sourceFootLowest;  // frames × feet: lowest source foot joint along up, metres
  std::vector<std::uint8_t> contact;    // frames × feet: 1 where the source's foot is planted
};

// Samples both clips at metrics.times (the source at the same time from its clip's start), returns their
// positions, hull heights and contacts (the source frame nearest each time in one of `contacts`' spans), and
// fills the divergence figures of `metrics`.
SampledMotion sampleMotion(const MeasureSetup& setup, const ClipFootContacts& contacts,
                           RetargetOutputMetrics& metrics);

// The source's floor as the retargeter finds it: the median of its feet's lowest joints over their planted
// frames, else estimateFloorHeight of the lowest foot joints of every frame; 0 without feet. Metres along
// the source's up.
float sourceFloor(const SampledMotion& motion, size_t feet);

// The foot figures of `metrics` against its floorHeight: contact frames, sliding of both characters (the
// source's times `heightScale`), planted-foot gaps and the lowest foot height of every frame.
void measureFeet(const MeasureSetup& setup, const SampledMotion& motion, float heightScale,
                 RetargetOutputMetrics& metrics);

// Mean magnitude of the third finite difference of every point over time, metres per second³, over all
// `count` points and every pair of consecutive interior frames (where meanAcceleration takes its second
// differences); `positions` frame-major (frames × count), `times` seconds. 0 with fewer than four frames.
double meanJerk(std::span<const Vec3> positions, int count, std::span<const float> times);

// The joint carrying the root motion of `clip`: of the joints whose translation track varies, the one
// nearest a skeleton root (the lowest index among equals); -1 when no translation varies.
int rootMotionJoint(const Skeleton& skeleton, const AnimationClip& clip);

}  // namespace rigforge
