#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>

#include "rigforge/kinematics/clip_sampler.hpp"
#include "rigforge/retarget/clip_bake.hpp"
#include "rigforge/retarget/correction_smoothing.hpp"
#include "rigforge/retarget/ik_cleanup.hpp"
#include "rigforge/retarget/joint_imitation.hpp"
#include "rigforge/retarget/pose_world.hpp"
#include "rigforge/retarget/retargeter.hpp"
#include "rigforge/retarget/root_motion.hpp"
#include "rigforge/retarget/target_rescale.hpp"

namespace rigforge {

namespace {

// The scratch of one run, sized once per clip: nothing in the frame loops allocates.
struct RunContext {
  Pose sourcePose;
  std::vector<Transform> sourceWorld;
  std::vector<Quat> sourceModel;
  std::vector<Quat> sourceDelta;
  Pose targetPose;
  std::vector<Transform> targetWorld;
  std::vector<Quat> targetModel;
  std::vector<Vec3> sourceVectors;  // frames × chains: source limb vectors in target model space
  std::vector<float> clearance;     // frames × feet: ankle height over the foot's lowest joint, metres
  std::vector<float> sourceLowest;  // per frame: lowest source foot joint along the source's up
  std::vector<Vec3> sourceAnkles;   // frames × feet, source model space
  std::vector<Vec3> chainRoots;     // frames × chains: target chain root positions after imitation
  IkCleanup ik;
};

Vec3 unitUp(const BodyFrame& frame) { return frame.up.normalized(); }

}  // namespace

Result<RetargetResult> Retargeter::run(const AnimationClip& clip, int targetSkeletonIndex) const {
  const auto started = std::chrono::steady_clock::now();
  if (Status status = clip.validate(source_.jointCount()); !status) return status.error();
  const std::vector<float> times = retargetFrameTimes(clip, options_.bake.fps);
  const size_t frames = times.size();
  const size_t ns = static_cast<size_t>(source_.jointCount());
  const size_t nt = static_cast<size_t>(target_.jointCount());
  const size_t nc = chains_.size();
  const size_t nf = feet_.size();
  const Vec3 sourceUp = unitUp(sourceAnalysis_.frame);
  const Vec3 targetUp = unitUp(targetAnalysis_.frame);

  RunContext context;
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
  context.sourceAnkles.resize(frames * nf);
  context.chainRoots.resize(frames * nc);
  std::vector<IkCleanup::ChainSpec> specs;
  for (const RetargetChain& chain : chains_) specs.push_back({chain.targetJoints, kindOf(chain.label)});
  if (Status status = context.ik.bind(target_, specs, options_.ik); !status) return status.error();

  RetargetResult result;
  RetargetRecord& record = result.record;
  record.frames = static_cast<int>(frames);
  record.joints = static_cast<int>(nt);
  record.chains = static_cast<int>(nc);
  record.times = times;
  record.imitatedLocal.resize(frames * nt);
  record.finalLocal.resize(frames * nt);
  record.finalPositions.resize(frames * nt);
  record.freeTargets.resize(frames * nc);
  record.goals.resize(frames * nc);
  record.effectors.resize(frames * nc);
  record.sourceAnkles.resize(frames * nf);
  record.up = targetUp;
  record.targetHeight = targetHeight_;

  ClipSampler sampler(source_, clip);
  ImitationJob imitation;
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
  const int pelvisParent = target_.parents[static_cast<size_t>(targetPelvis_)];
  const Vec3 targetRestPelvis = targetAnalysis_.restPositions[static_cast<size_t>(targetPelvis_)];

  // Pass 1: steps 1-4 per frame (imitation, root motion, free effector targets).
  for (size_t f = 0; f < frames; ++f) {
    sampler.sample(times[f], context.sourcePose);
    computeWorldTransforms(source_.parents, context.sourcePose.local, context.sourceWorld);
    for (size_t j = 0; j < ns; ++j) context.sourceModel[j] = context.sourceWorld[j].rotation;
    std::copy(target_.restPose.begin(), target_.restPose.end(), context.targetPose.local.begin());
    imitation.run();
    const Vec3 root =
        targetRootPosition(context.sourceWorld[static_cast<size_t>(sourcePelvis_)].translation, alignment_,
                           rootScale_, targetUp, targetRestPelvis, options_.root.inPlace);
    Transform& pelvis = context.targetPose.local[static_cast<size_t>(targetPelvis_)];
    if (pelvisParent == kNoParent) {
      pelvis.translation = root;
    } else {
      const Transform& parent = targetRestWorld_[static_cast<size_t>(pelvisParent)];
      pelvis.translation =
          (parent.rotation.conjugate() * (root - parent.translation)).cwiseQuotient(parent.scale);
    }
    computeWorldTransforms(target_.parents, context.targetPose.local, context.targetWorld);
    std::copy(context.targetPose.local.begin(), context.targetPose.local.end(),
              record.imitatedLocal.begin() + static_cast<std::ptrdiff_t>(f * nt));
    for (size_t c = 0; c < nc; ++c) {
      const RetargetChain& chain = chains_[c];
      const Vec3 vector =
          alignment_ * (context.sourceWorld[static_cast<size_t>(chain.sourceEffector)].translation -
                        context.sourceWorld[static_cast<size_t>(chain.sourceRoot)].translation);
      context.sourceVectors[f * nc + c] = vector;
      context.chainRoots[f * nc + c] =
          context.targetWorld[static_cast<size_t>(chain.targetJoints.front())].translation;
      record.freeTargets[f * nc + c] = rescaleEffectorTarget(
          context.targetWorld[static_cast<size_t>(chain.targetJoints.front())].translation, vector,
          chain.sourceLength, chain.targetLength, options_.limbScale);
    }
    float lowest = std::numeric_limits<float>::max();
    for (size_t k = 0; k < nf; ++k) {
      const RetargetFoot& foot = feet_[k];
      const Vec3& ankle = context.sourceWorld[static_cast<size_t>(foot.sourceAnkle)].translation;
      context.sourceAnkles[f * nf + k] = ankle;
      record.sourceAnkles[f * nf + k] = alignment_ * ankle * rootScale_;
      for (int joint : foot.sourceJoints)
        lowest = std::min(lowest, context.sourceWorld[static_cast<size_t>(joint)].translation.dot(sourceUp));
      const float ankleHeight =
          context.targetWorld[static_cast<size_t>(foot.targetAnkle)].translation.dot(targetUp);
      float footLowest = ankleHeight;
      for (int joint : foot.targetJoints)
        footLowest =
            std::min(footLowest, context.targetWorld[static_cast<size_t>(joint)].translation.dot(targetUp));
      context.clearance[f * nf + k] = ankleHeight - footLowest;
    }
    context.sourceLowest[f] = nf > 0 ? lowest : 0.0f;
  }

  // Step 6: contacts on the source, pins and the floor on the target.
  std::copy(record.freeTargets.begin(), record.freeTargets.end(), record.goals.begin());
  const float sourceFloor = nf > 0 ? estimateFloorHeight(context.sourceLowest) : 0.0f;
  record.floorHeight = sourceFloor * rootScale_;
  std::vector<Vec3> footGoals(frames);
  std::vector<Vec3> ankles(frames);
  for (size_t k = 0; k < nf; ++k) {
    const RetargetFoot& foot = feet_[k];
    for (size_t f = 0; f < frames; ++f) ankles[f] = context.sourceAnkles[f * nf + k];
    // Contacts are detected even when they are not pinned, so that sliding can be reported either way.
    FootContactTrack track = detectFootContacts(ankles, times, sourceUp, sourceHeight_, options_.contacts);
    const size_t c = static_cast<size_t>(foot.chain);
    for (size_t f = 0; f < frames; ++f) footGoals[f] = record.goals[f * nc + c];
    if (options_.contacts.enabled) pinFootTargets(track, footGoals);
    for (size_t f = 0; f < frames; ++f) {
      if (options_.contacts.enabled && options_.contacts.clampToFloor)
        clampAboveFloor(footGoals[f], targetUp, record.floorHeight, context.clearance[f * nf + k]);
      // A pin the leg cannot reach (the body moved on while the source foot stayed down) gives way along
      // the line to the hip instead of leaving the foot short of its goal.
      const Vec3& hip = context.chainRoots[f * nc + c];
      const float reach =
          std::max(0.999f * chains_[c].targetLength, (record.freeTargets[f * nc + c] - hip).norm());
      if (options_.contacts.enabled && track.weight[f] > 0.0f && (footGoals[f] - hip).norm() > reach)
        footGoals[f] = hip + (footGoals[f] - hip).normalized() * reach;
      record.goals[f * nc + c] = footGoals[f];
    }
    record.feet.push_back(std::move(track));
  }

  // Pass 2: step 5, IK cleanup per frame, spine first (it moves the arms' roots).
  context.ik.reset();
  const auto parentModel = [&](int joint) {
    const int parent = target_.parents[static_cast<size_t>(joint)];
    return parent == kNoParent ? Quat::Identity() : context.targetWorld[static_cast<size_t>(parent)].rotation;
  };
  const auto solveFrame = [&](size_t f) {
    for (size_t c = 0; c < nc; ++c) {
      const RetargetChain& chain = chains_[c];
      const bool spine = kindOf(chain.label) == LimbKind::kSpine;
      if (c > 0 && spine != (kindOf(chains_[c - 1].label) == LimbKind::kSpine))
        computeWorldTransforms(target_.parents, context.targetPose.local, context.targetWorld);
      if (!spine && chain.foot < 0) {
        record.goals[f * nc + c] = rescaleEffectorTarget(
            context.targetWorld[static_cast<size_t>(chain.targetJoints.front())].translation,
            context.sourceVectors[f * nc + c], chain.sourceLength, chain.targetLength, options_.limbScale);
      }
      context.ik.solve(static_cast<int>(c), context.targetPose, record.goals[f * nc + c],
                       parentModel(chain.targetJoints.front()));
    }
  };
  for (size_t f = 0; f < frames; ++f) {
    std::copy(record.imitatedLocal.begin() + static_cast<std::ptrdiff_t>(f * nt),
              record.imitatedLocal.begin() + static_cast<std::ptrdiff_t>((f + 1) * nt),
              context.targetPose.local.begin());
    computeWorldTransforms(target_.parents, context.targetPose.local, context.targetWorld);
    solveFrame(f);
    std::copy(context.targetPose.local.begin(), context.targetPose.local.end(),
              record.finalLocal.begin() + static_cast<std::ptrdiff_t>(f * nt));
  }

  // Step 7: smooth the IK corrections over time, then put pinned feet back on their pins.
  if (options_.smoothing.enabled && nc > 0 && frames > 1) {
    std::vector<Quat> corrections(frames);
    std::vector<Quat> scratch(frames);
    for (const RetargetChain& chain : chains_) {
      for (int joint : chain.targetJoints) {
        const size_t j = static_cast<size_t>(joint);
        for (size_t f = 0; f < frames; ++f)
          corrections[f] =
              record.finalLocal[f * nt + j].rotation * record.imitatedLocal[f * nt + j].rotation.conjugate();
        smoothRotations(corrections, scratch, options_.smoothing.sigma);
        for (size_t f = 0; f < frames; ++f)
          record.finalLocal[f * nt + j].rotation =
              (corrections[f] * record.imitatedLocal[f * nt + j].rotation).normalized();
      }
    }
    for (size_t k = 0; k < nf; ++k) {
      const RetargetChain& chain = chains_[static_cast<size_t>(feet_[k].chain)];
      for (size_t f = 0; f < frames; ++f) {
        if (record.feet[k].weight[f] <= 0.0f) continue;
        std::copy(record.finalLocal.begin() + static_cast<std::ptrdiff_t>(f * nt),
                  record.finalLocal.begin() + static_cast<std::ptrdiff_t>((f + 1) * nt),
                  context.targetPose.local.begin());
        computeWorldTransforms(target_.parents, context.targetPose.local, context.targetWorld);
        context.ik.reset();
        context.ik.solve(feet_[k].chain, context.targetPose,
                         record.goals[f * nc + static_cast<size_t>(feet_[k].chain)],
                         parentModel(chain.targetJoints.front()));
        for (int joint : chain.targetJoints)
          record.finalLocal[f * nt + static_cast<size_t>(joint)] =
              context.targetPose.local[static_cast<size_t>(joint)];
      }
    }
  }

  // Positions of what is baked, for the record.
  for (size_t f = 0; f < frames; ++f) {
    const std::span<const Transform> local(record.finalLocal.data() + f * nt, nt);
    computeWorldTransforms(target_.parents, local, context.targetWorld);
    for (size_t j = 0; j < nt; ++j) record.finalPositions[f * nt + j] = context.targetWorld[j].translation;
    for (size_t c = 0; c < nc; ++c)
      record.effectors[f * nc + c] =
          context.targetWorld[static_cast<size_t>(chains_[c].targetJoints.back())].translation;
  }
  for (const Transform& local : record.finalLocal) {
    if (!isFinite(local))
      return makeError(ErrorCode::kInvalidData, "expected finite retargeted poses, found NaN", clip.name);
  }

  // Step 8: bake.
  result.clip =
      bakeClip(bakeTarget_, record.finalLocal, times,
               options_.bake.clipName.empty() ? clip.name : options_.bake.clipName, targetSkeletonIndex);
  record.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  return result;
}

}  // namespace rigforge
