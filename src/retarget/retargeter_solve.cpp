#include <algorithm>

#include "correction_smoothing.hpp"
#include "retargeter_run_context.hpp"
#include "rigforge/kinematics/forward_kinematics.hpp"
#include "rigforge/retarget/retargeter.hpp"
#include "target_rescale.hpp"

namespace rigforge {

// Step 5 for every frame, from its imitated pose (context.imitated) into context.baked.
Status Retargeter::solveFrames(RunContext& context, RetargetRecord& record) const {
  context.ik.reset();
  context.baked = context.imitated;
  std::copy(target_.restPose.begin(), target_.restPose.end(), context.targetPose.local.begin());
  for (size_t f = 0; f < context.frames; ++f) {
    if (!context.reportFrame(f, 0.33f, 0.62f, "solving")) return cancelledError("solving");
    context.imitated.load(f, context.targetPose);
    computeWorldTransforms(target_.parents, context.targetPose.local, context.targetWorld);
    solveFrame(f, context, record);
    context.baked.store(f, context.targetPose);
  }
  return {};
}

// IK cleanup of one frame, spine first (it moves the arms' roots): chains other than the spine and the feet
// get their goals here, from their roots after the spine moved, pulled to a hand's pin while it rests; arms
// and legs are then kept above the floor.
void Retargeter::solveFrame(size_t f, RunContext& context, RetargetRecord& record) const {
  const size_t nc = context.nc, nh = context.nh;
  for (size_t c = 0; c < nc; ++c) {
    const RetargetChain& chain = chains_[c];
    const bool spine = kindOf(chain.label) == LimbKind::kSpine;
    if (c > 0 && spine != (kindOf(chains_[c - 1].label) == LimbKind::kSpine))
      computeWorldTransforms(target_.parents, context.targetPose.local, context.targetWorld);
    if (!spine && chain.foot < 0) {
      Vec3 goal = rescaleEffectorTarget(
          context.targetWorld[static_cast<size_t>(chain.targetJoints.front())].translation,
          context.sourceVectors[f * nc + c], chain.sourceLength, chain.targetLength,
          options_.limbScaleOf(chain.label));
      if (chain.hand >= 0) {
        const size_t k = static_cast<size_t>(chain.hand);
        if (options_.contacts.enabled)
          goal = lerp(goal, context.handPins[f * nh + k], record.hands[k].weight[f]);
        if (options_.contacts.clampToFloor)
          clampAboveFloor(goal, context.targetUp, record.floorHeight, context.handClearance[f * nh + k]);
      }
      record.goals[f * nc + c] = goal;
    }
    if (options_.ik.enabled) {
      context.ik.solve(static_cast<int>(c), context.targetPose, record.goals[f * nc + c],
                       parentModel(chain.targetJoints.front(), context));
      guardLimb(f, c, context, record);
    }
  }
}

// After a limb's solve, the limb turned about its root-to-effector line where it went through the floor.
void Retargeter::guardLimb(size_t f, size_t c, RunContext& context, RetargetRecord& record) const {
  if (!options_.contacts.clampToFloor) return;
  const float angle =
      context.guards[c].apply(context.targetPose, context.targetWorld, context.targetUp, record.floorHeight);
  if (angle != 0.0f) record.swivels[f * context.nc + c] = angle;
}

// Step 7: the IK corrections (final rotation against imitated rotation) of every chain joint smoothed over
// time, then each planted foot solved again onto its goal, since smoothing moves it off its pin.
void Retargeter::smoothCorrections(RunContext& context, RetargetRecord& record) const {
  const size_t frames = context.frames, nc = context.nc, nf = context.nf;
  if (!options_.smoothing.enabled || !options_.ik.enabled || nc == 0 || frames <= 1) return;
  std::vector<Quat> corrections(frames);
  std::vector<Quat> scratch(frames);
  for (const RetargetChain& chain : chains_) {
    for (int joint : chain.targetJoints) {
      const size_t j = static_cast<size_t>(joint);
      for (size_t f = 0; f < frames; ++f)
        corrections[f] = context.baked.rotationsOf(f)[j] * context.imitated.rotationsOf(f)[j].conjugate();
      smoothRotations(corrections, scratch, options_.smoothing.sigma);
      for (size_t f = 0; f < frames; ++f)
        context.baked.rotationsOf(f)[j] = (corrections[f] * context.imitated.rotationsOf(f)[j]).normalized();
    }
  }
  for (size_t k = 0; k < nf; ++k) {
    const RetargetChain& chain = chains_[static_cast<size_t>(feet_[k].chain)];
    for (size_t f = 0; f < frames; ++f) {
      if (record.feet[k].weight[f] <= 0.0f) continue;
      context.baked.load(f, context.targetPose);
      computeWorldTransforms(target_.parents, context.targetPose.local, context.targetWorld);
      context.ik.reset();
      context.ik.solve(feet_[k].chain, context.targetPose,
                       record.goals[f * nc + static_cast<size_t>(feet_[k].chain)],
                       parentModel(chain.targetJoints.front(), context));
      guardLimb(f, static_cast<size_t>(feet_[k].chain), context, record);
      for (int joint : chain.targetJoints)
        context.baked.rotationsOf(f)[static_cast<size_t>(joint)] =
            context.targetPose.local[static_cast<size_t>(joint)].rotation;
    }
  }
}

// Model rotation of `joint`'s parent in the current target pose (identity for a root).
Quat Retargeter::parentModel(int joint, const RunContext& context) const {
  return parentWorldRotation(target_.parents, context.targetWorld, joint);
}

}  // namespace rigforge
