#include <algorithm>
#include <limits>
#include <string>

#include "rigforge/armature/name_profile.hpp"
#include "rigforge/kinematics/forward_kinematics.hpp"
#include "rigforge/retarget/ik_cleanup.hpp"
#include "rigforge/retarget/joint_indexing.hpp"
#include "rigforge/retarget/retargeter.hpp"
#include "rigforge/retarget/root_motion.hpp"

namespace rigforge {

namespace {

// The joint that carries root motion: the joint both legs hang from (a root above the hips, as Maya
// files have, only places the body), else the first joint of the lowest spine limb, else of the first limb.
int pelvisJoint(const Skeleton& skeleton, const LimbSet& limbs) {
  const int legL = limbs.find(LimbLabel::kLegL);
  const int legR = limbs.find(LimbLabel::kLegR);
  if (legL >= 0 && legR >= 0) {
    const int parentL = skeleton.parents[static_cast<size_t>(limbs.limbs[static_cast<size_t>(legL)].root())];
    const int parentR = skeleton.parents[static_cast<size_t>(limbs.limbs[static_cast<size_t>(legR)].root())];
    if (parentL == parentR && parentL != kNoParent) return parentL;
  }
  for (const Limb& limb : limbs.limbs) {
    if (limb.label == LimbLabel::kSpine && !limb.joints.empty()) return limb.root();
  }
  return limbs.limbs.empty() || limbs.limbs.front().joints.empty() ? 0 : limbs.limbs.front().root();
}

bool isAncestorOrSelf(const Skeleton& skeleton, int ancestor, int joint) {
  for (int j = joint; j != kNoParent; j = skeleton.parents[static_cast<size_t>(j)]) {
    if (j == ancestor) return true;
  }
  return false;
}

float pathLength(std::span<const Vec3> positions, std::span<const int> joints) {
  float length = 0.0f;
  for (size_t i = 1; i < joints.size(); ++i)
    length +=
        (positions[static_cast<size_t>(joints[i])] - positions[static_cast<size_t>(joints[i - 1])]).norm();
  return length;
}

Status checkAnalysis(const Skeleton& skeleton, const ArmatureAnalysis& analysis, const char* side) {
  if (Status status = skeleton.validate(); !status) return status;
  if (analysis.parents != skeleton.parents ||
      analysis.restPositions.size() != static_cast<size_t>(skeleton.jointCount()) ||
      analysis.limbs.roles.size() != static_cast<size_t>(skeleton.jointCount())) {
    return makeError(ErrorCode::kInvalidData,
                     std::string("expected the ") + side + " analysis of skeleton '" + skeleton.name +
                         "', found one of another skeleton ('" + analysis.skeletonName + "')");
  }
  return {};
}

std::vector<Quat> restModelRotations(const Skeleton& skeleton, std::vector<Transform>* worldOut = nullptr) {
  std::vector<Transform> world(static_cast<size_t>(skeleton.jointCount()));
  computeWorldTransforms(skeleton.parents, skeleton.restPose, world);
  std::vector<Quat> rotations(world.size());
  for (size_t j = 0; j < world.size(); ++j) rotations[j] = world[j].rotation;
  if (worldOut) *worldOut = std::move(world);
  return rotations;
}

}  // namespace

Result<Retargeter> Retargeter::create(const Skeleton& source, const ArmatureAnalysis& sourceAnalysis,
                                      const Skeleton& target, const ArmatureAnalysis& targetAnalysis,
                                      ChainMap map, const RetargetOptions& options) {
  if (Status status = checkAnalysis(source, sourceAnalysis, "source"); !status) return status.error();
  if (Status status = checkAnalysis(target, targetAnalysis, "target"); !status) return status.error();
  const LimbSet& sourceLimbs = sourceAnalysis.limbs;
  const LimbSet& targetLimbs = targetAnalysis.limbs;
  // The chains each pair drives: its limbs, or limbs made of its resolved joint lists.
  std::vector<Limb> sourceChains;
  std::vector<Limb> targetChains;
  for (size_t p = 0; p < map.pairs.size(); ++p) {
    const ChainPair& pair = map.pairs[p];
    const auto chainOf = [&](const LimbSet& limbs, int index, const std::vector<int>& joints, int jointCount,
                             const char* side) -> Result<Limb> {
      if (index >= static_cast<int>(limbs.limbs.size())) {
        return makeError(ErrorCode::kInvalidData,
                         std::string("expected a ") + side + " limb index below " +
                             std::to_string(limbs.limbs.size()) + ", found " + std::to_string(index),
                         {}, "/chains/" + std::to_string(p));
      }
      if (index >= 0) return limbs.limbs[static_cast<size_t>(index)];
      Limb limb;
      limb.label = pair.label;
      limb.joints = joints;
      if (limb.joints.empty() ||
          std::any_of(joints.begin(), joints.end(), [&](int j) { return j < 0 || j >= jointCount; })) {
        return makeError(ErrorCode::kInvalidData,
                         std::string("expected a resolved ") + side + " chain (see resolveChainMap), found " +
                             std::to_string(joints.size()) + " joints",
                         {}, "/chains/" + std::to_string(p));
      }
      return limb;
    };
    Result<Limb> sourceChain =
        chainOf(sourceLimbs, pair.sourceLimb, pair.sourceJoints, source.jointCount(), "source");
    if (!sourceChain) return sourceChain.error();
    Result<Limb> targetChain =
        chainOf(targetLimbs, pair.targetLimb, pair.targetJoints, target.jointCount(), "target");
    if (!targetChain) return targetChain.error();
    if (targetChain->label == LimbLabel::kOther) targetChain->label = pair.label;
    sourceChains.push_back(std::move(*sourceChain));
    targetChains.push_back(std::move(*targetChain));
  }

  Retargeter r;
  r.source_ = source;
  r.target_ = target;
  r.bakeTarget_ = target;
  r.sourceAnalysis_ = sourceAnalysis;
  r.targetAnalysis_ = targetAnalysis;
  r.map_ = std::move(map);
  r.options_ = options;
  r.alignment_ = options.alignBodyFrames ? alignBodyFrames(sourceAnalysis.frame, targetAnalysis.frame)
                                         : Quat::Identity();
  r.sourcePelvis_ = pelvisJoint(source, sourceLimbs);
  r.targetPelvis_ = pelvisJoint(target, targetLimbs);
  const std::span<const Vec3> sourceRest = sourceAnalysis.restPositions;
  const std::span<const Vec3> targetRest = targetAnalysis.restPositions;
  const float sourceHip = hipHeight(sourceLimbs, sourceAnalysis.frame, sourceRest, r.sourcePelvis_);
  const float targetHip = hipHeight(targetLimbs, targetAnalysis.frame, targetRest, r.targetPelvis_);
  r.rootScale_ = rootTranslationScale(sourceHip, targetHip, options.root);
  r.sourceHeight_ = standingHeight(sourceLimbs, sourceAnalysis.frame, source.parents, sourceRest,
                                   r.sourcePelvis_, sourceHip);
  r.targetHeight_ = standingHeight(targetLimbs, targetAnalysis.frame, target.parents, targetRest,
                                   r.targetPelvis_, targetHip);
  r.sourceRestModel_ = restModelRotations(source);
  r.targetRestModel_ = restModelRotations(target, &r.targetRestWorld_);

  // Steps 1-2: which source sample every target joint imitates, and its rest correction.
  r.correspondences_.assign(static_cast<size_t>(target.jointCount()), {});
  std::vector<RetargetChain> limbChains;
  std::vector<RetargetChain> spineChains;
  const std::vector<std::optional<CanonicalJoint>> sourceNames = canonicalJointNames(sourceAnalysis);
  const std::vector<std::optional<CanonicalJoint>> targetNames = canonicalJointNames(targetAnalysis);
  for (size_t p = 0; p < r.map_.pairs.size(); ++p) {
    const Limb& sourceLimb = sourceChains[p];
    const Limb& targetLimb = targetChains[p];
    const LimbKind kind = kindOf(targetLimb.label);
    std::vector<std::pair<int, int>> anchors;
    std::optional<std::array<int, 3>> sourceCore;
    std::optional<std::array<int, 3>> targetCore;
    if (kind == LimbKind::kArm || kind == LimbKind::kLeg) {
      sourceCore = findTwoBoneCore(sourceLimb, sourceRest, sourceNames);
      targetCore = findTwoBoneCore(targetLimb, targetRest, targetNames);
      if (sourceCore && targetCore && options.keyJointAnchors) {
        for (int i = 0; i < 3; ++i)
          anchors.emplace_back((*sourceCore)[static_cast<size_t>(i)], (*targetCore)[static_cast<size_t>(i)]);
      }
    }
    const std::vector<JointSample> samples =
        mapChainJoints({&sourceLimb, sourceRest, &sourceAnalysis.frame},
                       {&targetLimb, targetRest, &targetAnalysis.frame}, options.indexing, anchors);
    for (int i = 0; i < targetLimb.jointCount(); ++i) {
      const int joint = targetLimb.joints[static_cast<size_t>(i)];
      if (isAncestorOrSelf(target, joint, r.targetPelvis_)) continue;
      r.correspondences_[static_cast<size_t>(joint)].source = samples[static_cast<size_t>(i)];
    }
    // Step 5's chains: the two-bone core of arms and legs, the spine above the pelvis.
    RetargetChain chain;
    chain.pair = static_cast<int>(p);
    chain.label = targetLimb.label;
    if (sourceCore && targetCore) {
      for (int i = (*targetCore)[0]; i <= (*targetCore)[2]; ++i)
        chain.targetJoints.push_back(targetLimb.joints[static_cast<size_t>(i)]);
      std::vector<int> sourceJoints;
      for (int i = (*sourceCore)[0]; i <= (*sourceCore)[2]; ++i)
        sourceJoints.push_back(sourceLimb.joints[static_cast<size_t>(i)]);
      chain.sourceRoot = sourceJoints.front();
      chain.sourceEffector = sourceJoints.back();
      chain.sourceLength = pathLength(sourceRest, sourceJoints);
      limbChains.push_back(chain);
    } else if (kind == LimbKind::kSpine && options.ik.spine) {
      for (int joint : targetLimb.joints) {
        if (!isAncestorOrSelf(target, joint, r.targetPelvis_)) chain.targetJoints.push_back(joint);
      }
      std::vector<int> sourceJoints;
      for (int joint : sourceLimb.joints) {
        if (!isAncestorOrSelf(source, joint, r.sourcePelvis_)) sourceJoints.push_back(joint);
      }
      if (chain.targetJoints.size() < 2 || sourceJoints.size() < 2) continue;
      chain.sourceRoot = sourceJoints.front();
      chain.sourceEffector = sourceJoints.back();
      chain.sourceLength = pathLength(sourceRest, sourceJoints);
      spineChains.push_back(chain);
    }
  }
  const std::vector<Vec3> sourceDirections = restBoneDirections(sourceLimbs, sourceRest);
  const std::vector<Vec3> targetDirections = restBoneDirections(targetLimbs, targetRest);
  computeRestCorrections(target.parents, targetDirections, sourceDirections, r.alignment_,
                         options.restAlignment, r.correspondences_);

  // Spine chains first: solving them moves the roots of the arms.
  if (options.ik.enabled) {
    r.chains_ = spineChains;
    r.chains_.insert(r.chains_.end(), limbChains.begin(), limbChains.end());
  }
  for (size_t c = 0; c < r.chains_.size(); ++c) {
    RetargetChain& chain = r.chains_[c];
    chain.targetLength = pathLength(targetRest, chain.targetJoints);
    chain.solver =
        cleanupSolverKind(kindOf(chain.label), static_cast<int>(chain.targetJoints.size()), options.ik);
    if (kindOf(chain.label) != LimbKind::kLeg) continue;
    RetargetFoot foot;
    foot.chain = static_cast<int>(c);
    foot.sourceAnkle = chain.sourceEffector;
    foot.targetAnkle = chain.targetJoints.back();
    const Limb& sourceLimb = sourceChains[static_cast<size_t>(chain.pair)];
    const Limb& targetLimb = targetChains[static_cast<size_t>(chain.pair)];
    const auto below = [](const Limb& limb, int ankle, std::vector<int>& out) {
      const auto at = std::find(limb.joints.begin(), limb.joints.end(), ankle);
      out.assign(at, limb.joints.end());
      if (limb.tip >= 0) out.push_back(limb.tip);
    };
    below(targetLimb, foot.targetAnkle, foot.targetJoints);
    below(sourceLimb, foot.sourceAnkle, foot.sourceJoints);
    chain.foot = static_cast<int>(r.feet_.size());
    r.feet_.push_back(std::move(foot));
  }
  // Hands: each arm chain's wrist with its descendants; the body: every joint that is no hand or foot.
  const auto withDescendants = [](const Skeleton& skeleton, int top) {
    std::vector<int> joints;
    for (int j = 0; j < skeleton.jointCount(); ++j) {
      if (isAncestorOrSelf(skeleton, top, j)) joints.push_back(j);
    }
    return joints;
  };
  std::vector<bool> limbEnd(static_cast<size_t>(target.jointCount()), false);
  for (size_t c = 0; c < r.chains_.size(); ++c) {
    const RetargetChain chain = r.chains_[c];
    const LimbKind kind = kindOf(chain.label);
    if (kind != LimbKind::kArm && kind != LimbKind::kLeg) continue;
    for (int joint : withDescendants(target, chain.targetJoints.back()))
      limbEnd[static_cast<size_t>(joint)] = true;
    if (kind != LimbKind::kArm) continue;
    RetargetHand hand;
    hand.chain = static_cast<int>(c);
    hand.sourceWrist = chain.sourceEffector;
    hand.targetWrist = chain.targetJoints.back();
    hand.targetJoints = withDescendants(target, hand.targetWrist);
    hand.sourceJoints = withDescendants(source, hand.sourceWrist);
    r.chains_[c].hand = static_cast<int>(r.hands_.size());
    r.hands_.push_back(std::move(hand));
  }
  for (int j = 0; j < target.jointCount(); ++j) {
    if (!limbEnd[static_cast<size_t>(j)]) r.bodyJoints_.push_back(j);
  }
  const Vec3 targetUp = snappedUp(targetAnalysis.frame);
  r.targetJointFloor_ = std::numeric_limits<float>::max();
  for (const RetargetFoot& foot : r.feet_) {
    for (int joint : foot.targetJoints)
      r.targetJointFloor_ =
          std::min(r.targetJointFloor_, targetRest[static_cast<size_t>(joint)].dot(targetUp));
  }
  if (r.feet_.empty()) r.targetJointFloor_ = 0.0f;
  if (r.hull_.jointCount() != target.jointCount()) {
    Character bare;
    bare.skeletons.push_back(target);
    r.hull_ = makeBodyHull(bare, 0, target.restPose, targetUp);
  }
  return r;
}

Result<Retargeter> Retargeter::create(const ReferencePose& source, const ReferencePose& target, ChainMap map,
                                      const RetargetOptions& options, BodyHull targetHull) {
  if (target.ownRest.size() != target.skeleton.restPose.size())
    return makeError(ErrorCode::kInvalidData,
                     "expected the target's own rest pose beside its reference pose");
  Result<Retargeter> r =
      create(source.skeleton, source.analysis, target.skeleton, target.analysis, std::move(map), options);
  if (!r) return r;
  r->bakeTarget_.restPose = target.ownRest;
  if (targetHull.jointCount() == target.skeleton.jointCount()) r->hull_ = std::move(targetHull);
  r->sourceReference_ = source.info;
  r->targetReference_ = target.info;
  return r;
}

}  // namespace rigforge
