#include <algorithm>
#include <limits>
#include <string>

#include "ik_cleanup.hpp"
#include "rigforge/armature/name_profile.hpp"
#include "rigforge/kinematics/forward_kinematics.hpp"
#include "rigforge/retarget/joint_indexing.hpp"
#include "rigforge/retarget/retargeter.hpp"
#include "root_motion.hpp"

namespace rigforge {

namespace {

bool isAncestorOrSelf(const Skeleton& skeleton, int ancestor, int joint) {
  for (int j = joint; j != kNoParent; j = skeleton.parents[static_cast<size_t>(j)]) {
    if (j == ancestor) return true;
  }
  return false;
}

// `joint`, or its lowest ancestor that `other` hangs from too; kNoParent when they are in different trees.
int commonAncestor(const Skeleton& skeleton, int joint, int other) {
  while (joint != kNoParent && !isAncestorOrSelf(skeleton, joint, other))
    joint = skeleton.parents[static_cast<size_t>(joint)];
  return joint;
}

// The joint that carries root motion: the lowest joint both legs and the upper body (every spine, neck and
// arm limb that does not carry the legs) hang from, so that moving it moves the whole body. Usually that is
// the joint both legs hang from (a root above the hips, as Maya files have, only places the body); a split
// pelvis hangs the legs from one child and the spine from another (3ds Max's Biped: B_Root_Pelvis_L over
// B_LowerPelvis with the legs and B_Root_Pelvis_T with the spine), and then it is the joint above both.
// Without two legs: the first joint of the lowest spine limb, else of the first limb.
int pelvisJoint(const Skeleton& skeleton, const LimbSet& limbs) {
  const int legL = limbs.find(LimbLabel::kLegL);
  const int legR = limbs.find(LimbLabel::kLegR);
  if (legL >= 0 && legR >= 0) {
    const int parentL = skeleton.parents[static_cast<size_t>(limbs.limbs[static_cast<size_t>(legL)].root())];
    const int parentR = skeleton.parents[static_cast<size_t>(limbs.limbs[static_cast<size_t>(legR)].root())];
    int pelvis =
        parentL == kNoParent || parentR == kNoParent ? kNoParent : commonAncestor(skeleton, parentL, parentR);
    for (const Limb& limb : limbs.limbs) {
      const LimbKind kind = kindOf(limb.label);
      if (pelvis == kNoParent || limb.joints.empty() || isAncestorOrSelf(skeleton, limb.root(), pelvis) ||
          (kind != LimbKind::kSpine && kind != LimbKind::kNeck && kind != LimbKind::kArm))
        continue;
      if (const int above = commonAncestor(skeleton, pelvis, limb.root()); above != kNoParent) pelvis = above;
    }
    if (pelvis != kNoParent) return pelvis;
  }
  for (const Limb& limb : limbs.limbs) {
    if (limb.label == LimbLabel::kSpine && !limb.joints.empty()) return limb.root();
  }
  return limbs.limbs.empty() || limbs.limbs.front().joints.empty() ? 0 : limbs.limbs.front().root();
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

// The limbs each pair of a chain map drives, one per pair on each side: the analysis' limbs, or limbs made of
// the pair's resolved joint lists (a chain that is not a limb, from an edited map).
struct ChainLimbs {
  std::vector<Limb> source;
  std::vector<Limb> target;
};

Result<Limb> chainLimb(const ChainPair& pair, size_t p, const LimbSet& limbs, int index,
                       const std::vector<int>& joints, int jointCount, const char* side) {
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
}

Result<ChainLimbs> resolveChainLimbs(const ChainMap& map, const Skeleton& source, const LimbSet& sourceLimbs,
                                     const Skeleton& target, const LimbSet& targetLimbs) {
  ChainLimbs chains;
  for (size_t p = 0; p < map.pairs.size(); ++p) {
    const ChainPair& pair = map.pairs[p];
    Result<Limb> sourceChain =
        chainLimb(pair, p, sourceLimbs, pair.sourceLimb, pair.sourceJoints, source.jointCount(), "source");
    if (!sourceChain) return sourceChain.error();
    Result<Limb> targetChain =
        chainLimb(pair, p, targetLimbs, pair.targetLimb, pair.targetJoints, target.jointCount(), "target");
    if (!targetChain) return targetChain.error();
    if (targetChain->label == LimbLabel::kOther) targetChain->label = pair.label;
    chains.source.push_back(std::move(*sourceChain));
    chains.target.push_back(std::move(*targetChain));
  }
  return chains;
}

// One side of the setup: a skeleton, its analysis and the joint carrying its root motion.
struct SetupSide {
  const Skeleton& skeleton;
  const ArmatureAnalysis& analysis;
  int pelvis = -1;
};

// Steps 1-2 and the chains of step 5: which source sample every target joint imitates (`correspondences`,
// rest corrections not yet applied), the two-bone core of every arm and leg, and the spine above the pelvis.
struct JointMapping {
  std::vector<JointCorrespondence> correspondences;  // per target joint
  std::vector<RetargetChain> spineChains;
  std::vector<RetargetChain> limbChains;
};

JointMapping mapJoints(const SetupSide& source, const SetupSide& target, const ChainLimbs& chains,
                       const RetargetOptions& options) {
  JointMapping mapping;
  mapping.correspondences.assign(static_cast<size_t>(target.skeleton.jointCount()), {});
  const std::span<const Vec3> sourceRest = source.analysis.restPositions;
  const std::span<const Vec3> targetRest = target.analysis.restPositions;
  const std::vector<std::optional<CanonicalJoint>> sourceNames = canonicalJointNames(source.analysis);
  const std::vector<std::optional<CanonicalJoint>> targetNames = canonicalJointNames(target.analysis);
  for (size_t p = 0; p < chains.source.size(); ++p) {
    const Limb& sourceLimb = chains.source[p];
    const Limb& targetLimb = chains.target[p];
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
        mapChainJoints({&sourceLimb, sourceRest, &source.analysis.frame},
                       {&targetLimb, targetRest, &target.analysis.frame}, options.indexing, anchors);
    for (int i = 0; i < targetLimb.jointCount(); ++i) {
      const int joint = targetLimb.joints[static_cast<size_t>(i)];
      if (isAncestorOrSelf(target.skeleton, joint, target.pelvis)) continue;
      mapping.correspondences[static_cast<size_t>(joint)].source = samples[static_cast<size_t>(i)];
    }
    RetargetChain chain;
    chain.pair = static_cast<int>(p);
    chain.label = targetLimb.label;
    std::vector<int> sourceJoints;
    if (sourceCore && targetCore) {
      for (int i = (*targetCore)[0]; i <= (*targetCore)[2]; ++i)
        chain.targetJoints.push_back(targetLimb.joints[static_cast<size_t>(i)]);
      for (int i = (*sourceCore)[0]; i <= (*sourceCore)[2]; ++i)
        sourceJoints.push_back(sourceLimb.joints[static_cast<size_t>(i)]);
    } else if (kind == LimbKind::kSpine && options.ik.spine) {
      for (int joint : targetLimb.joints) {
        if (!isAncestorOrSelf(target.skeleton, joint, target.pelvis)) chain.targetJoints.push_back(joint);
      }
      for (int joint : sourceLimb.joints) {
        if (!isAncestorOrSelf(source.skeleton, joint, source.pelvis)) sourceJoints.push_back(joint);
      }
      if (chain.targetJoints.size() < 2 || sourceJoints.size() < 2) continue;
    } else {
      continue;
    }
    chain.sourceRoot = sourceJoints.front();
    chain.sourceEffector = sourceJoints.back();
    chain.sourceLength = pathLength(sourceRest, sourceJoints);
    (sourceCore && targetCore ? mapping.limbChains : mapping.spineChains).push_back(std::move(chain));
  }
  return mapping;
}

// Finishes the step-5 chains (target length, solver) and makes a foot of every leg chain: its ankle and the
// joints below it on each side.
std::vector<RetargetFoot> findFeet(std::vector<RetargetChain>& chains, const ChainLimbs& limbs,
                                   std::span<const Vec3> targetRest, const RetargetOptions& options) {
  std::vector<RetargetFoot> feet;
  const auto below = [](const Limb& limb, int ankle, std::vector<int>& out) {
    const auto at = std::find(limb.joints.begin(), limb.joints.end(), ankle);
    out.assign(at, limb.joints.end());
    if (limb.tip >= 0) out.push_back(limb.tip);
  };
  for (size_t c = 0; c < chains.size(); ++c) {
    RetargetChain& chain = chains[c];
    chain.targetLength = pathLength(targetRest, chain.targetJoints);
    chain.solver =
        cleanupSolverKind(kindOf(chain.label), static_cast<int>(chain.targetJoints.size()), options.ik);
    if (kindOf(chain.label) != LimbKind::kLeg) continue;
    RetargetFoot foot;
    foot.chain = static_cast<int>(c);
    foot.sourceAnkle = chain.sourceEffector;
    foot.targetAnkle = chain.targetJoints.back();
    below(limbs.target[static_cast<size_t>(chain.pair)], foot.targetAnkle, foot.targetJoints);
    below(limbs.source[static_cast<size_t>(chain.pair)], foot.sourceAnkle, foot.sourceJoints);
    chain.foot = static_cast<int>(feet.size());
    feet.push_back(std::move(foot));
  }
  return feet;
}

std::vector<int> withDescendants(const Skeleton& skeleton, int top) {
  std::vector<int> joints;
  for (int j = 0; j < skeleton.jointCount(); ++j) {
    if (isAncestorOrSelf(skeleton, top, j)) joints.push_back(j);
  }
  return joints;
}

// A hand for every arm chain: its wrist with its descendants on each side.
std::vector<RetargetHand> findHands(std::vector<RetargetChain>& chains, const Skeleton& source,
                                    const Skeleton& target) {
  std::vector<RetargetHand> hands;
  for (size_t c = 0; c < chains.size(); ++c) {
    if (kindOf(chains[c].label) != LimbKind::kArm) continue;
    RetargetHand hand;
    hand.chain = static_cast<int>(c);
    hand.sourceWrist = chains[c].sourceEffector;
    hand.targetWrist = chains[c].targetJoints.back();
    hand.targetJoints = withDescendants(target, hand.targetWrist);
    hand.sourceJoints = withDescendants(source, hand.sourceWrist);
    chains[c].hand = static_cast<int>(hands.size());
    hands.push_back(std::move(hand));
  }
  return hands;
}

// The joints that the pelvis raises off the floor (`lift`) and that tell when the body rests on it (`rest`),
// among the pelvis and the joints below it (what the pelvis moves). The arms are guarded by their own IK
// (LimbFloorGuard) and hands and feet have their own contacts: `lift` is every such joint but an arm's and a
// foot's (a leg's effector and below); `rest` leaves out the legs below their roots too (a standing shin
// reaches down to the ankle), keeping the torso, the head and the thighs: what a body sits, lies or kneels
// on.
struct BodyJointSets {
  std::vector<int> lift;
  std::vector<int> rest;
};

BodyJointSets bodyJoints(const std::vector<RetargetChain>& chains, const Skeleton& target, int pelvis) {
  const size_t n = static_cast<size_t>(target.jointCount());
  std::vector<bool> left(n, true), lowerLeg(n, false);
  for (int joint : withDescendants(target, pelvis)) left[static_cast<size_t>(joint)] = false;
  for (const RetargetChain& chain : chains) {
    const LimbKind kind = kindOf(chain.label);
    if (kind == LimbKind::kArm) {
      for (int joint : withDescendants(target, chain.targetJoints.front()))
        left[static_cast<size_t>(joint)] = true;
    } else if (kind == LimbKind::kLeg) {
      for (int joint : withDescendants(target, chain.targetJoints.back()))
        left[static_cast<size_t>(joint)] = true;
      for (size_t i = 1; i < chain.targetJoints.size(); ++i)
        lowerLeg[static_cast<size_t>(chain.targetJoints[i])] = true;
    }
  }
  BodyJointSets sets;
  for (size_t j = 0; j < n; ++j) {
    if (left[j]) continue;
    sets.lift.push_back(static_cast<int>(j));
    if (!lowerLeg[j]) sets.rest.push_back(static_cast<int>(j));
  }
  return sets;
}

// The lowest target foot joint at rest along `up` (0 without feet).
float jointFloor(const std::vector<RetargetFoot>& feet, std::span<const Vec3> targetRest, const Vec3& up) {
  if (feet.empty()) return 0.0f;
  float floor = std::numeric_limits<float>::max();
  for (const RetargetFoot& foot : feet) {
    for (int joint : foot.targetJoints)
      floor = std::min(floor, targetRest[static_cast<size_t>(joint)].dot(up));
  }
  return floor;
}

}  // namespace

Result<Retargeter> Retargeter::create(const Skeleton& source, const ArmatureAnalysis& sourceAnalysis,
                                      const Skeleton& target, const ArmatureAnalysis& targetAnalysis,
                                      ChainMap map, const RetargetOptions& options) {
  if (Status status = checkAnalysis(source, sourceAnalysis, "source"); !status) return status.error();
  if (Status status = checkAnalysis(target, targetAnalysis, "target"); !status) return status.error();
  const LimbSet& sourceLimbs = sourceAnalysis.limbs;
  const LimbSet& targetLimbs = targetAnalysis.limbs;
  Result<ChainLimbs> chains = resolveChainLimbs(map, source, sourceLimbs, target, targetLimbs);
  if (!chains) return chains.error();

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

  JointMapping mapping = mapJoints({source, sourceAnalysis, r.sourcePelvis_},
                                   {target, targetAnalysis, r.targetPelvis_}, *chains, options);
  r.correspondences_ = std::move(mapping.correspondences);
  computeRestCorrections(target.parents, restBoneDirections(targetLimbs, targetRest),
                         restBoneDirections(sourceLimbs, sourceRest), r.alignment_, options.restAlignment,
                         r.correspondences_);
  // Spine chains first: solving them moves the roots of the arms. The chains exist with the IK cleanup off
  // too: their legs are the feet that put the body on the target's floor, and their goals are reported.
  r.chains_ = std::move(mapping.spineChains);
  r.chains_.insert(r.chains_.end(), mapping.limbChains.begin(), mapping.limbChains.end());
  r.feet_ = findFeet(r.chains_, *chains, targetRest, options);
  r.hands_ = findHands(r.chains_, source, target);
  BodyJointSets body = bodyJoints(r.chains_, target, r.targetPelvis_);
  r.bodyJoints_ = std::move(body.lift);
  r.restingJoints_ = std::move(body.rest);
  const Vec3 targetUp = snappedUp(targetAnalysis.frame);
  r.targetJointFloor_ = jointFloor(r.feet_, targetRest, targetUp);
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
