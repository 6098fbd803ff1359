#pragma once

#include <vector>

#include "rigforge/armature/armature_analysis.hpp"
#include "rigforge/armature/chain_map.hpp"
#include "rigforge/core/animation.hpp"
#include "rigforge/core/progress.hpp"
#include "rigforge/core/result.hpp"
#include "rigforge/core/skeleton.hpp"
#include "rigforge/ik/solver_kind.hpp"
#include "rigforge/retarget/body_hull.hpp"
#include "rigforge/retarget/foot_contacts.hpp"
#include "rigforge/retarget/reference_pose.hpp"
#include "rigforge/retarget/rest_alignment.hpp"
#include "rigforge/retarget/retarget_options.hpp"

namespace rigforge {

class ClipSampler;

// One chain the IK cleanup drives, with what its effector target is made of (steps 4 and 5).
struct RetargetChain {
  int pair = -1;  // index into Retargeter::chainMap().pairs
  LimbLabel label = LimbLabel::kOther;
  std::vector<int> targetJoints;  // target skeleton joints, IK root → effector
  int sourceRoot = -1;            // source joint whose position is the source limb's root
  int sourceEffector = -1;        // source joint whose position is the source limb's end
  float sourceLength = 0.0f;      // rest length of the source limb from root to end, metres
  float targetLength = 0.0f;      // rest length of the target chain, metres
  SolverKind solver = SolverKind::kFabrik;
  int foot = -1;  // index into Retargeter::feet() for a leg, -1 otherwise
  int hand = -1;  // index into Retargeter::hands() for an arm, -1 otherwise
};

// A foot the contact step pins: its target ankle (the leg chain's effector) and the joints whose lowest one
// must stay above the floor.
struct RetargetFoot {
  int chain = -1;                 // index into Retargeter::chains()
  int sourceAnkle = -1;           // source joint whose contacts are detected
  int targetAnkle = -1;           // target joint that is pinned
  std::vector<int> targetJoints;  // the target ankle and every joint of its leg below it, and the leg tip
  std::vector<int> sourceJoints;  // the same on the source (for the floor height)
};

// A hand the contact step holds on the floor while the source's hand rests on it (falls, crawling, push-ups):
// its arm chain, the source and target wrists, and every joint of the hand (the wrist and its descendants).
struct RetargetHand {
  int chain = -1;                 // index into Retargeter::chains()
  int sourceWrist = -1;           // source joint whose contacts are detected
  int targetWrist = -1;           // target joint that is held
  std::vector<int> targetJoints;  // the target wrist and its descendants (fingers)
  std::vector<int> sourceJoints;  // the same on the source
};

// Everything one retarget run measured and produced besides the clip, per frame, for metrics and reports.
// Arrays are frame-major: entry [f · count + i].
struct RetargetRecord {
  int frames = 0;
  int joints = 0;            // target joints
  int chains = 0;            // IK chains
  std::vector<float> times;  // per frame, seconds
  // frames × joints, only with options.bake.recordPoses (80 B per joint and frame): the local poses after
  // steps 1–3 (joint-angle imitation) and what was baked (result.clip holds the latter either way).
  std::vector<Transform> imitatedLocal;
  std::vector<Transform> finalLocal;
  // frames × joints, only with options.bake.recordPoses (12 B per joint and frame): target model positions
  // of the baked poses.
  std::vector<Vec3> finalPositions;
  // Per frame: the mean and the largest angle between the imitated and the baked model rotations of the
  // target joints matched to a source joint (how far IK and smoothing turned them), radians.
  std::vector<float> rotationDivergenceMean;
  std::vector<float> rotationDivergenceMax;
  std::vector<Vec3> freeTargets;        // frames × chains: rescaled effector targets before pinning
  std::vector<Vec3> goals;              // frames × chains: the targets the IK solved for (pinned, clamped)
  std::vector<Vec3> effectors;          // frames × chains: effector positions of the baked poses
  std::vector<Vec3> sourceAnkles;       // frames × feet: source ankle positions mapped into target space
  std::vector<Vec3> ankles;             // frames × feet: target model positions of the baked ankles
  std::vector<FootContactTrack> feet;   // per foot, from the source
  std::vector<FootContactTrack> hands;  // per hand, from the source
  FootContactTrack body;  // the body resting on the floor (sitting, lying, kneeling), from the imitated poses
  std::vector<float> swivels;  // frames × chains: radians an arm or a leg turned to keep it above the floor
  std::vector<float> soleHeights;   // frames × feet: lowest body-hull point of each baked foot, along up
  std::vector<float> lowestPoints;  // per frame: lowest body-hull point of the whole baked body, along up
  std::vector<float> lifts;  // per frame: metres the body was raised off the floor (negative: lowered onto
                             // it while it rests there)
  Vec3 up = Vec3::UnitY();   // target model up
  float floorHeight = 0.0f;  // target floor along up (its soles at rest), metres
  double boneLengthChangeMax = 0.0;    // of the baked poses against the target's rest pose, metres (~0)
  double jointAccelerationMean = 0.0;  // jitter of the baked joints (AccelerationMean), metres per second²
  float targetHeight = 1.0f;           // target body height, metres
  double seconds = 0.0;                // wall time of the retarget (steps 1–8, not loading), seconds
};

struct RetargetResult {
  AnimationClip clip;  // the baked clip on the target skeleton
  RetargetRecord record;
};

// The retargeting pipeline: built once for a source skeleton, a target skeleton and the
// chain map between them (skeleton matching's output or a loaded, resolved chain-map file), then run on any
// number of source clips. Per frame: rest-pose alignment and joint-angle imitation (steps 1–2), root motion
// (3), target rescaling (4), IK cleanup per chain (5); per clip: foot contacts (6), smoothing (7) and baking
// (8). Each step is a unit of its own (see the headers beside this one); the Retargeter only composes them
// and owns the static tables. `run` is const and thread-safe: every run allocates its own context (poses,
// solvers, per-frame records) once, and the frame loops do not allocate. The result is deterministic.
class Retargeter {
 public:
  // Builds the tables. A pair drives the limb it names (sourceLimb/targetLimb) or, for a chain that is not a
  // limb (an edited map), the resolved joint lists. Fails on invalid skeletons, analyses that do not describe
  // them, or a pair naming a limb that does not exist or no joints at all.
  static Result<Retargeter> create(const Skeleton& source, const ArmatureAnalysis& sourceAnalysis,
                                   const Skeleton& target, const ArmatureAnalysis& targetAnalysis,
                                   ChainMap map, const RetargetOptions& options = {});

  // The same from each side's reference pose (chooseReferencePose): the tables come from the reference
  // skeletons and analyses, and the baked clip is keyed against the target's own rest pose. `map` must be
  // made on (or resolved against) the reference analyses.
  // `targetHull` (makeBodyHull on the target's reference pose) gives the floor and the points kept above it;
  // an empty one stands for the bare skeleton's.
  static Result<Retargeter> create(const ReferencePose& source, const ReferencePose& target, ChainMap map,
                                   const RetargetOptions& options = {}, BodyHull targetHull = {});

  // Retargets `clip` (a clip of the source skeleton) onto the target; the clip gets skeleton index
  // `targetSkeletonIndex` and the options' clip name (or the source clip's). `progress` hears "imitating",
  // "solving" and "baking" every 64 frames of their passes and "contacts" once (core/progress.hpp); it is an
  // argument rather than an option because one Retargeter serves many runs, possibly on several threads.
  Result<RetargetResult> run(const AnimationClip& clip, int targetSkeletonIndex = 0,
                             const ProgressCallback& progress = {}) const;
  // The same, but `clip` is emptied (its tracks released) as soon as every frame has been imitated, so that
  // its memory is gone before the bake's arrives: for a long clip the largest saving at the run's peak. The
  // result is the same as the copy's.
  Result<RetargetResult> run(AnimationClip&& clip, int targetSkeletonIndex = 0,
                             const ProgressCallback& progress = {}) const;

  const RetargetOptions& options() const { return options_; }
  const ChainMap& chainMap() const { return map_; }
  const std::vector<JointCorrespondence>& correspondences() const { return correspondences_; }
  const std::vector<RetargetChain>& chains() const { return chains_; }
  const std::vector<RetargetFoot>& feet() const { return feet_; }
  const std::vector<RetargetHand>& hands() const { return hands_; }
  const BodyHull& targetHull() const { return hull_; }
  const Skeleton& source() const { return source_; }
  const Skeleton& target() const { return target_; }
  Quat alignment() const { return alignment_; }       // source model → target model
  float rootScale() const { return rootScale_; }      // factor on root translations
  int targetPelvis() const { return targetPelvis_; }  // the joint carrying root motion
  const ReferencePoseInfo& sourceReference() const { return sourceReference_; }
  const ReferencePoseInfo& targetReference() const { return targetReference_; }

 private:
  // run's body; `release`, when given, is `clip` itself, emptied once imitated.
  Result<RetargetResult> runReleasing(const AnimationClip& clip, AnimationClip* release,
                                      int targetSkeletonIndex, const ProgressCallback& progress) const;
  // The scratch and per-clip state of one run (src/retarget/retargeter_run_context.hpp).
  struct RunContext;

  Retargeter() = default;

  // The passes of `run`, in order, each over the whole clip (see the comments in retargeter_run.cpp).
  Status startRun(const AnimationClip& clip, RunContext& context, RetargetRecord& record) const;
  Status imitateFrames(const AnimationClip& clip, RunContext& context, RetargetRecord& record) const;
  void mapFloor(RunContext& context, RetargetRecord& record) const;
  void pinFeet(RunContext& context, RetargetRecord& record) const;
  void lowerToReach(RunContext& context, RetargetRecord& record) const;
  void pinHands(RunContext& context, RetargetRecord& record) const;
  Status solveFrames(RunContext& context, RetargetRecord& record) const;
  void smoothCorrections(RunContext& context, RetargetRecord& record) const;
  Status recordBakedPoses(RunContext& context, RetargetRecord& record) const;

  // Helpers of the passes.
  void imitateFrame(size_t frame, ClipSampler& sampler, RunContext& context, RetargetRecord& record) const;
  void measureExtremities(size_t frame, RunContext& context, RetargetRecord& record) const;
  void solveFrame(size_t frame, RunContext& context, RetargetRecord& record) const;
  void guardLimb(size_t frame, size_t chain, RunContext& context, RetargetRecord& record) const;
  void raisePelvis(Vec3& pelvis, const Vec3& shift) const;
  float clearanceOf(int top, const std::vector<int>& joints, const RunContext& context) const;
  Quat parentModel(int joint, const RunContext& context) const;

  Skeleton source_;
  Skeleton target_;      // with the target's reference pose as rest pose
  Skeleton bakeTarget_;  // the target with its own rest pose, which the baked clip is keyed against
  ReferencePoseInfo sourceReference_;
  ReferencePoseInfo targetReference_;
  ArmatureAnalysis sourceAnalysis_;
  ArmatureAnalysis targetAnalysis_;
  ChainMap map_;
  RetargetOptions options_;
  Quat alignment_ = Quat::Identity();
  float rootScale_ = 1.0f;
  float sourceHeight_ = 1.0f;  // standing height of the source, metres (contact thresholds)
  float targetHeight_ = 1.0f;  // standing height of the target, metres
  int sourcePelvis_ = -1;
  int targetPelvis_ = -1;
  std::vector<Quat> sourceRestModel_;
  std::vector<Transform> targetRestWorld_;
  std::vector<Quat> targetRestModel_;
  std::vector<JointCorrespondence> correspondences_;
  std::vector<RetargetChain> chains_;
  std::vector<RetargetFoot> feet_;
  std::vector<RetargetHand> hands_;
  BodyHull hull_;                   // target body points and floor (bare skeleton's when none was given)
  std::vector<int> bodyJoints_;     // target joints the pelvis raises off the floor: all but arms and feet
  std::vector<int> restingJoints_;  // those of them a body rests on the floor with: torso, head, thighs
  float targetJointFloor_ = 0.0f;  // lowest target foot joint at rest along up: where the source's floor maps
};

}  // namespace rigforge
