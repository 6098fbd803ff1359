#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>

#include "rigforge/kinematics/clip_sampler.hpp"
#include "rigforge/kinematics/pose_clip.hpp"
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
  std::vector<Vec3> sourceVectors;   // frames × chains: source limb vectors in target model space
  std::vector<float> clearance;      // frames × feet: ankle height over the foot's lowest hull point, metres
  std::vector<float> handClearance;  // frames × hands: wrist height over the hand's lowest hull point
  std::vector<float> sourceLowest;   // per frame: lowest source foot joint along the source's up
  std::vector<float> sourceFootLowest;  // frames × feet: each source foot's lowest joint along up
  std::vector<Vec3> sourceHandLowest;   // frames × hands: source wrist moved down to its hand's lowest joint
  std::vector<float> bodyLowest;        // per frame: lowest hull point of the target's body joints (imitated)
  std::vector<Vec3> sourceAnkles;       // frames × feet, source model space
  std::vector<Vec3> chainRoots;         // frames × chains: target chain root positions after imitation
  IkCleanup ik;
};

// The source's floor height: the median of its feet's lowest joints over the frames they are planted in
// (`feet`, `footLowest` frames × feet), else the floor under the lowest foot joints of every frame
// (`lowest`, estimateFloorHeight); 0 without feet.
float sourceFloorHeight(const std::vector<FootContactTrack>& feet, std::span<const float> footLowest,
                        std::span<const float> lowest) {
  if (feet.empty()) return 0.0f;
  std::vector<float> planted;
  for (size_t k = 0; k < feet.size(); ++k) {
    for (size_t f = 0; f < feet[k].contact.size(); ++f) {
      if (feet[k].contact[f]) planted.push_back(footLowest[f * feet.size() + k]);
    }
  }
  if (planted.empty()) return estimateFloorHeight(lowest);
  std::nth_element(planted.begin(), planted.begin() + static_cast<std::ptrdiff_t>(planted.size() / 2),
                   planted.end());
  return planted[planted.size() / 2];
}

// Moves `goal` along `up` towards height `height` by `weight` (0 keeps it, 1 puts it there).
void holdAtHeight(Vec3& goal, const Vec3& up, float height, float weight) {
  if (weight > 0.0f) goal += weight * (height - goal.dot(up)) * up;
}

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
  const size_t nh = hands_.size();
  const Vec3 sourceUp = snappedUp(sourceAnalysis_.frame);
  const Vec3 targetUp = snappedUp(targetAnalysis_.frame);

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
  context.handClearance.resize(frames * nh);
  context.sourceFootLowest.resize(frames * nf);
  context.sourceHandLowest.resize(frames * nh);
  context.bodyLowest.resize(frames);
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
  record.soleHeights.resize(frames * nf);
  record.lowestPoints.resize(frames);
  record.lifts.resize(frames, 0.0f);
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

  // Moves the pelvis (its local transform `pelvis`) by `shift`, target model space.
  const auto raisePelvis = [&](Transform& pelvis, const Vec3& shift) {
    if (pelvisParent == kNoParent) {
      pelvis.translation += shift;
    } else {
      const Transform& parent = targetRestWorld_[static_cast<size_t>(pelvisParent)];
      pelvis.translation += (parent.rotation.conjugate() * shift).cwiseQuotient(parent.scale);
    }
  };

  // Height of `top` over the lowest hull point of `joints` in the current target pose.
  const auto clearanceOf = [&](int top, const std::vector<int>& joints) {
    float lowest = std::numeric_limits<float>::max();
    for (int joint : joints)
      lowest = std::min(lowest, lowestHullPoint(hull_, joint, context.targetWorld, targetUp));
    return context.targetWorld[static_cast<size_t>(top)].translation.dot(targetUp) - lowest;
  };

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
      float footLowest = std::numeric_limits<float>::max();
      for (int joint : foot.sourceJoints)
        footLowest =
            std::min(footLowest, context.sourceWorld[static_cast<size_t>(joint)].translation.dot(sourceUp));
      context.sourceFootLowest[f * nf + k] = footLowest;
      context.clearance[f * nf + k] = clearanceOf(foot.targetAnkle, foot.targetJoints);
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
      context.handClearance[f * nh + k] = clearanceOf(hand.targetWrist, hand.targetJoints);
    }
    float body = std::numeric_limits<float>::max();
    for (int joint : bodyJoints_)
      body = std::min(body, lowestHullPoint(hull_, joint, context.targetWorld, targetUp));
    context.bodyLowest[f] = body;
  }

  // The floor: for a target with a skin, the source's (its feet's lowest joints over the clip) maps onto the
  // target's lowest foot joint at rest, and the body is raised where it would go through the target's floor
  // (its soles at rest). A bare skeleton has no soles and its rest pose may hang anywhere: it keeps the
  // source's heights, scaled, and its floor is the source's. Either way the body is raised off the floor.
  // Contacts on the source's feet (detected even when they are not pinned, so that sliding is reported
  // either way); the source's floor is where its feet stand in them.
  std::vector<Vec3> ankles(frames);
  for (size_t k = 0; k < nf; ++k) {
    for (size_t f = 0; f < frames; ++f) ankles[f] = context.sourceAnkles[f * nf + k];
    record.feet.push_back(detectFootContacts(ankles, times, sourceUp, sourceHeight_, options_.contacts));
  }
  const float sourceFloor = sourceFloorHeight(record.feet, context.sourceFootLowest, context.sourceLowest);
  const bool mapFloor = nf > 0 && options_.contacts.mapFloor && hull_.fromSkin;
  const float offset = mapFloor ? targetJointFloor_ - rootScale_ * sourceFloor : 0.0f;
  record.floorHeight = mapFloor ? hull_.floor : sourceFloor * rootScale_;
  for (size_t f = 0; f < frames; ++f) {
    if (options_.contacts.mapFloor && nf > 0)
      record.lifts[f] = std::max(0.0f, record.floorHeight - (context.bodyLowest[f] + offset));
    const Vec3 shift = (offset + record.lifts[f]) * targetUp;
    raisePelvis(record.imitatedLocal[f * nt + static_cast<size_t>(targetPelvis_)], shift);
    for (size_t c = 0; c < nc; ++c) {
      record.freeTargets[f * nc + c] += shift;
      context.chainRoots[f * nc + c] += shift;
    }
    for (size_t k = 0; k < nf; ++k) record.sourceAnkles[f * nf + k] += offset * targetUp;
  }

  // Step 6: contacts on the source, pins and the floor on the target.
  std::copy(record.freeTargets.begin(), record.freeTargets.end(), record.goals.begin());
  std::vector<Vec3> footGoals(frames);
  for (size_t k = 0; k < nf; ++k) {
    const RetargetFoot& foot = feet_[k];
    const FootContactTrack& track = record.feet[k];
    const size_t c = static_cast<size_t>(foot.chain);
    for (size_t f = 0; f < frames; ++f) footGoals[f] = record.goals[f * nc + c];
    if (options_.contacts.enabled) {
      pinFootTargets(track, footGoals);
      // A planted foot stands on the floor (its lowest point on it); around a contact it leaves the floor as
      // the source's foot does.
      for (size_t f = 0; f < frames; ++f) {
        const float lift =
            track.contact[f]
                ? 0.0f
                : std::max(0.0f, context.sourceFootLowest[f * nf + k] - sourceFloor) * rootScale_;
        holdAtHeight(footGoals[f], targetUp, record.floorHeight + lift + context.clearance[f * nf + k],
                     track.weight[f]);
      }
    }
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
  }
  // Hands resting on the floor (the source's hand within contact height of the source's floor) are held
  // there; the pins are made of the free targets and applied in pass 2, where arm goals follow the spine.
  std::vector<Vec3> handPins(frames * nh);
  std::vector<Vec3> handPoints(frames);
  for (size_t k = 0; k < nh; ++k) {
    for (size_t f = 0; f < frames; ++f) handPoints[f] = context.sourceHandLowest[f * nh + k];
    FootContactTrack track =
        detectFootContacts(handPoints, times, sourceUp, sourceHeight_, options_.contacts, sourceFloor);
    const size_t c = static_cast<size_t>(hands_[k].chain);
    std::vector<Vec3> pins(frames);
    for (size_t f = 0; f < frames; ++f) pins[f] = record.freeTargets[f * nc + c];
    pinFootTargets(track, pins);
    for (size_t f = 0; f < frames; ++f) {
      const float lift = std::max(0.0f, handPoints[f].dot(sourceUp) - sourceFloor) * rootScale_;
      holdAtHeight(pins[f], targetUp, record.floorHeight + lift + context.handClearance[f * nh + k],
                   track.weight[f]);
      handPins[f * nh + k] = pins[f];
    }
    record.hands.push_back(std::move(track));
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
        Vec3 goal = rescaleEffectorTarget(
            context.targetWorld[static_cast<size_t>(chain.targetJoints.front())].translation,
            context.sourceVectors[f * nc + c], chain.sourceLength, chain.targetLength, options_.limbScale);
        if (chain.hand >= 0) {
          const size_t k = static_cast<size_t>(chain.hand);
          if (options_.contacts.enabled) goal = lerp(goal, handPins[f * nh + k], record.hands[k].weight[f]);
          if (options_.contacts.clampToFloor)
            clampAboveFloor(goal, targetUp, record.floorHeight, context.handClearance[f * nh + k]);
        }
        record.goals[f * nc + c] = goal;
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
    float lowest = std::numeric_limits<float>::max();
    for (size_t j = 0; j < nt; ++j)
      lowest = std::min(lowest, lowestHullPoint(hull_, static_cast<int>(j), context.targetWorld, targetUp));
    record.lowestPoints[f] = lowest;
    for (size_t k = 0; k < nf; ++k) {
      float sole = std::numeric_limits<float>::max();
      for (int joint : feet_[k].targetJoints)
        sole = std::min(sole, lowestHullPoint(hull_, joint, context.targetWorld, targetUp));
      record.soleHeights[f * nf + k] = sole;
    }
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
