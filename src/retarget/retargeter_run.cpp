#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <utility>

#include "retargeter_run_context.hpp"
#include "rigforge/kinematics/clip_sampler.hpp"
#include "rigforge/kinematics/forward_kinematics.hpp"
#include "rigforge/kinematics/motion_stats.hpp"
#include "rigforge/kinematics/pose_clip.hpp"
#include "rigforge/retarget/clip_bake.hpp"
#include "rigforge/retarget/retargeter.hpp"
#include "root_motion.hpp"
#include "target_rescale.hpp"

namespace rigforge {

// A run is a sequence of passes over the whole clip:
//   imitateFrames      steps 1-4 per frame: joint-angle imitation, root motion, free effector targets, and
//                      what the contacts need (source feet and hands, target clearances);
//   mapFloor           the source's floor onto the target's, and the body raised off it;
//   pinFeet, pinHands  step 6: contacts on the source, pins and the floor on the target;
//   solveFrames        step 5: IK cleanup per frame, spine first;
//   smoothCorrections  step 7: the IK corrections smoothed over time, planted feet put back on their pins;
//   recordBakedPoses   what is baked, measured (ankles, soles, effectors, jitter); then step 8 bakes the
//   clip.
// Progress: imitation 0–0.3, contacts at 0.3, solving 0.33–0.62, baking 0.62–1 (the record's positions,
// then the clip): each pass's share of the run's time on CMU 01_01 (2752 frames).
Result<RetargetResult> Retargeter::run(const AnimationClip& clip, int targetSkeletonIndex,
                                       const ProgressCallback& progress) const {
  return runReleasing(clip, nullptr, targetSkeletonIndex, progress);
}

Result<RetargetResult> Retargeter::run(AnimationClip&& clip, int targetSkeletonIndex,
                                       const ProgressCallback& progress) const {
  return runReleasing(clip, &clip, targetSkeletonIndex, progress);
}

Result<RetargetResult> Retargeter::runReleasing(const AnimationClip& clip, AnimationClip* release,
                                                int targetSkeletonIndex,
                                                const ProgressCallback& progress) const {
  const auto started = std::chrono::steady_clock::now();
  RunContext context;
  context.progress = &progress;
  RetargetResult result;
  RetargetRecord& record = result.record;
  if (Status status = startRun(clip, context, record); !status) return status.error();
  if (Status status = imitateFrames(clip, context, record); !status) return status.error();
  const std::string clipName = clip.name;  // `clip` is empty from here on when it is released
  if (release != nullptr) *release = AnimationClip{};
  if (!reportProgress(progress, 0.3f, "contacts")) return cancelledError("contacts");
  mapFloor(context, record);
  pinFeet(context, record);
  pinHands(context, record);
  if (Status status = solveFrames(context, record); !status) return status.error();
  smoothCorrections(context, record);
  if (Status status = recordBakedPoses(context, record); !status) return status.error();
  if (!context.baked.finite())
    return makeError(ErrorCode::kInvalidData, "expected finite retargeted poses, found NaN", clipName);
  if (options_.bake.recordPoses) {
    record.imitatedLocal = context.imitated.toTransforms();
    record.finalLocal = context.baked.toTransforms();
  }
  context.imitated = {};  // not needed by the bake: its memory goes before the clip's comes
  result.clip =
      bakeClip(bakeTarget_, std::move(context.baked), context.times,
               options_.bake.clipName.empty() ? clipName : options_.bake.clipName, targetSkeletonIndex);
  record.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  if (!reportProgress(progress, 1.0f, "baking")) return cancelledError("baking");
  return result;
}

Status Retargeter::startRun(const AnimationClip& clip, RunContext& context, RetargetRecord& record) const {
  if (Status status = clip.validate(source_.jointCount()); !status) return status;
  context.times = retargetFrameTimes(clip, options_.bake.fps);
  const size_t frames = context.frames = context.times.size();
  const size_t ns = context.ns = static_cast<size_t>(source_.jointCount());
  const size_t nt = context.nt = static_cast<size_t>(target_.jointCount());
  const size_t nc = context.nc = chains_.size();
  const size_t nf = context.nf = feet_.size();
  const size_t nh = context.nh = hands_.size();
  context.sourceUp = snappedUp(sourceAnalysis_.frame);
  context.targetUp = snappedUp(targetAnalysis_.frame);

  context.sourcePose = Pose::rest(source_);
  context.sourceWorld.resize(ns);
  context.sourceModel.resize(ns);
  context.sourceDelta.resize(ns);
  context.targetPose = Pose::rest(target_);
  context.targetWorld.resize(nt);
  context.targetModel.resize(nt);
  context.sourceVectors.resize(frames * nc);
  context.clearance.resize(frames * nf);
  context.sourceLowest.resize(frames, 0.0f);
  context.handClearance.resize(frames * nh);
  context.sourceFootLowest.resize(frames * nf);
  context.sourceHandLowest.resize(frames * nh);
  context.bodyLowest.resize(frames);
  context.restingPoints.resize(frames);
  context.sourceAnkles.resize(frames * nf);
  context.chainRoots.resize(frames * nc);
  context.handPins.resize(frames * nh);
  std::vector<IkCleanup::ChainSpec> specs;
  for (const RetargetChain& chain : chains_) specs.push_back({chain.targetJoints, kindOf(chain.label)});
  if (Status status = context.ik.bind(target_, specs, options_.ik); !status) return status;
  context.guards.resize(nc);
  for (size_t c = 0; c < nc; ++c) {
    const LimbKind kind = kindOf(chains_[c].label);
    if (kind == LimbKind::kArm || kind == LimbKind::kLeg)
      context.guards[c].bind(hull_, target_.parents, chains_[c].targetJoints);
  }

  ImitationJob& imitation = context.imitation;
  imitation.sourceModel = context.sourceModel;
  imitation.sourceRestModel = sourceRestModel_;
  imitation.sourceDelta = context.sourceDelta;
  imitation.targetParents = target_.parents;
  imitation.targetRest = target_.restPose;
  imitation.targetRestModel = targetRestModel_;
  imitation.correspondences = correspondences_;
  imitation.alignment = alignment_;
  imitation.targetRoot = targetPelvis_;
  imitation.sourceRoot = sourcePelvis_;
  imitation.targetModel = context.targetModel;
  imitation.targetLocal = context.targetPose.local;

  record.frames = static_cast<int>(frames);
  record.joints = static_cast<int>(nt);
  record.chains = static_cast<int>(nc);
  record.times = context.times;
  context.imitated = PoseFrames::repeat(target_.restPose, targetPelvis_, frames);
  if (options_.bake.recordPoses) record.finalPositions.resize(frames * nt);
  record.ankles.resize(frames * nf);
  record.rotationDivergenceMean.resize(frames, 0.0f);
  record.rotationDivergenceMax.resize(frames, 0.0f);
  record.freeTargets.resize(frames * nc);
  record.goals.resize(frames * nc);
  record.effectors.resize(frames * nc);
  record.sourceAnkles.resize(frames * nf);
  record.soleHeights.resize(frames * nf);
  record.lowestPoints.resize(frames);
  record.lifts.resize(frames, 0.0f);
  record.swivels.resize(frames * nc, 0.0f);
  record.up = context.targetUp;
  record.targetHeight = targetHeight_;
  return {};
}

Status Retargeter::imitateFrames(const AnimationClip& clip, RunContext& context,
                                 RetargetRecord& record) const {
  ClipSampler sampler(source_, clip);
  for (size_t f = 0; f < context.frames; ++f) {
    if (!context.reportFrame(f, 0.0f, 0.3f, "imitating")) return cancelledError("imitating");
    imitateFrame(f, sampler, context, record);
    measureExtremities(f, context, record);
  }
  return {};
}

// Steps 1-4 for one frame: the imitated target pose (in context.imitated), the source limb vectors, the
// chain roots and the free (rescaled) effector targets.
void Retargeter::imitateFrame(size_t f, ClipSampler& sampler, RunContext& context,
                              RetargetRecord& record) const {
  const size_t nc = context.nc;
  sampler.sample(context.times[f], context.sourcePose);
  computeWorldTransforms(source_.parents, context.sourcePose.local, context.sourceWorld);
  for (size_t j = 0; j < context.ns; ++j) context.sourceModel[j] = context.sourceWorld[j].rotation;
  std::copy(target_.restPose.begin(), target_.restPose.end(), context.targetPose.local.begin());
  context.imitation.run();
  const Vec3 targetRestPelvis = targetAnalysis_.restPositions[static_cast<size_t>(targetPelvis_)];
  const Vec3 root =
      targetRootPosition(context.sourceWorld[static_cast<size_t>(sourcePelvis_)].translation, alignment_,
                         rootScale_, context.targetUp, targetRestPelvis, options_.root.inPlace);
  Transform& pelvis = context.targetPose.local[static_cast<size_t>(targetPelvis_)];
  const int pelvisParent = target_.parents[static_cast<size_t>(targetPelvis_)];
  if (pelvisParent == kNoParent) {
    pelvis.translation = root;
  } else {
    const Transform& parent = targetRestWorld_[static_cast<size_t>(pelvisParent)];
    pelvis.translation =
        (parent.rotation.conjugate() * (root - parent.translation)).cwiseQuotient(parent.scale);
  }
  computeWorldTransforms(target_.parents, context.targetPose.local, context.targetWorld);
  context.imitated.store(f, context.targetPose);
  for (size_t c = 0; c < nc; ++c) {
    const RetargetChain& chain = chains_[c];
    const Vec3 vector =
        alignment_ * (context.sourceWorld[static_cast<size_t>(chain.sourceEffector)].translation -
                      context.sourceWorld[static_cast<size_t>(chain.sourceRoot)].translation);
    context.sourceVectors[f * nc + c] = vector;
    const Vec3& chainRoot = context.targetWorld[static_cast<size_t>(chain.targetJoints.front())].translation;
    context.chainRoots[f * nc + c] = chainRoot;
    record.freeTargets[f * nc + c] = rescaleEffectorTarget(
        chainRoot, vector, chain.sourceLength, chain.targetLength, options_.limbScaleOf(chain.label));
  }
}

// For one imitated frame, what the contacts need: the source's ankles and the lowest joints of its feet and
// hands, and the target's clearances (ankle and wrist over their lowest hull points) and lowest body point.
void Retargeter::measureExtremities(size_t f, RunContext& context, RetargetRecord& record) const {
  context.heights.measure(context.targetWorld, context.targetUp);
  const size_t nf = context.nf, nh = context.nh;
  const Vec3& sourceUp = context.sourceUp;
  float lowest = std::numeric_limits<float>::max();
  for (size_t k = 0; k < nf; ++k) {
    const RetargetFoot& foot = feet_[k];
    const Vec3& ankle = context.sourceWorld[static_cast<size_t>(foot.sourceAnkle)].translation;
    context.sourceAnkles[f * nf + k] = ankle;
    record.sourceAnkles[f * nf + k] = alignment_ * ankle * rootScale_;
    float footLowest = std::numeric_limits<float>::max();
    for (int joint : foot.sourceJoints)
      footLowest =
          std::min(footLowest, context.sourceWorld[static_cast<size_t>(joint)].translation.dot(sourceUp));
    lowest = std::min(lowest, footLowest);
    context.sourceFootLowest[f * nf + k] = footLowest;
    context.clearance[f * nf + k] = clearanceOf(foot.targetAnkle, foot.targetJoints, context);
  }
  context.sourceLowest[f] = nf > 0 ? lowest : 0.0f;
  for (size_t k = 0; k < nh; ++k) {
    const RetargetHand& hand = hands_[k];
    const Vec3& wrist = context.sourceWorld[static_cast<size_t>(hand.sourceWrist)].translation;
    float handLowest = wrist.dot(sourceUp);
    for (int joint : hand.sourceJoints)
      handLowest =
          std::min(handLowest, context.sourceWorld[static_cast<size_t>(joint)].translation.dot(sourceUp));
    context.sourceHandLowest[f * nh + k] = wrist - (wrist.dot(sourceUp) - handLowest) * sourceUp;
    context.handClearance[f * nh + k] = clearanceOf(hand.targetWrist, hand.targetJoints, context);
  }
  float body = std::numeric_limits<float>::max();
  for (int joint : bodyJoints_) body = std::min(body, context.heights.lowest(hull_, joint));
  context.bodyLowest[f] = body;
  float resting = std::numeric_limits<float>::max();
  for (int joint : restingJoints_) resting = std::min(resting, context.heights.lowest(hull_, joint));
  const Vec3& pelvis = context.targetWorld[static_cast<size_t>(targetPelvis_)].translation;
  context.restingPoints[f] = pelvis - (pelvis.dot(context.targetUp) - resting) * context.targetUp;
}

// What is baked, measured for the record frame by frame: the ankles (and every joint with
// bake.recordPoses), the jitter and the bone length change over the clip, the lowest hull point of the body
// and of each foot, the chain effectors, and how far the baked model rotations of matched joints turned from
// the imitated ones.
Status Retargeter::recordBakedPoses(RunContext& context, RetargetRecord& record) const {
  const size_t nt = context.nt, nc = context.nc, nf = context.nf;
  const Vec3& up = context.targetUp;
  std::copy(target_.restPose.begin(), target_.restPose.end(), context.targetPose.local.begin());
  Pose imitatedPose = context.targetPose;
  std::vector<Transform> imitatedWorld(nt);
  std::vector<float> jointLowest(nt);  // per joint: its lowest hull point along up, this frame
  std::vector<Vec3> positions(nt);     // per joint: its model position, this frame
  AccelerationMean jitter;
  BoneLengthChange bones(target_, targetPelvis_);
  for (size_t f = 0; f < context.frames; ++f) {
    if (!context.reportFrame(f, 0.62f, 0.88f, "baking")) return cancelledError("baking");
    context.baked.load(f, context.targetPose);
    computeWorldTransforms(target_.parents, context.targetPose.local, context.targetWorld);
    context.imitated.load(f, imitatedPose);
    computeWorldTransforms(target_.parents, imitatedPose.local, imitatedWorld);
    double angleSum = 0.0;
    float angleMax = 0.0f;
    int angles = 0;
    for (size_t j = 0; j < nt; ++j) {
      if (!correspondences_[j].source.valid()) continue;
      const float angle = imitatedWorld[j].rotation.angularDistance(context.targetWorld[j].rotation);
      angleSum += angle;
      angleMax = std::max(angleMax, angle);
      ++angles;
    }
    record.rotationDivergenceMean[f] = angles > 0 ? static_cast<float>(angleSum / angles) : 0.0f;
    record.rotationDivergenceMax[f] = angleMax;
    for (size_t j = 0; j < nt; ++j) positions[j] = context.targetWorld[j].translation;
    if (!record.finalPositions.empty())
      std::copy(positions.begin(), positions.end(),
                record.finalPositions.begin() + static_cast<std::ptrdiff_t>(f * nt));
    jitter.add(positions, context.times[f]);
    bones.add(positions);
    for (size_t k = 0; k < nf; ++k)
      record.ankles[f * nf + k] = positions[static_cast<size_t>(feet_[k].targetAnkle)];
    context.heights.measure(context.targetWorld, up);
    for (size_t j = 0; j < nt; ++j) jointLowest[j] = context.heights.lowest(hull_, static_cast<int>(j));
    record.lowestPoints[f] = *std::min_element(jointLowest.begin(), jointLowest.end());
    for (size_t k = 0; k < nf; ++k) {
      float sole = std::numeric_limits<float>::max();
      for (int joint : feet_[k].targetJoints) sole = std::min(sole, jointLowest[static_cast<size_t>(joint)]);
      record.soleHeights[f * nf + k] = sole;
    }
    for (size_t c = 0; c < nc; ++c)
      record.effectors[f * nc + c] =
          context.targetWorld[static_cast<size_t>(chains_[c].targetJoints.back())].translation;
  }
  record.jointAccelerationMean = jitter.mean();
  record.boneLengthChangeMax = bones.worst();
  return {};
}

// Moves the pelvis (its local translation `pelvis`) by `shift`, target model space.
void Retargeter::raisePelvis(Vec3& pelvis, const Vec3& shift) const {
  const int pelvisParent = target_.parents[static_cast<size_t>(targetPelvis_)];
  if (pelvisParent == kNoParent) {
    pelvis += shift;
  } else {
    const Transform& parent = targetRestWorld_[static_cast<size_t>(pelvisParent)];
    pelvis += (parent.rotation.conjugate() * shift).cwiseQuotient(parent.scale);
  }
}

// Height of `top` over the lowest hull point of `joints` in the current target pose (context.heights
// measured).
float Retargeter::clearanceOf(int top, const std::vector<int>& joints, const RunContext& context) const {
  float lowest = std::numeric_limits<float>::max();
  for (int joint : joints) lowest = std::min(lowest, context.heights.lowest(hull_, joint));
  return context.targetWorld[static_cast<size_t>(top)].translation.dot(context.targetUp) - lowest;
}

}  // namespace rigforge
