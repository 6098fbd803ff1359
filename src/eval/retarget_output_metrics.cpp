#include "rigforge/eval/retarget_output_metrics.hpp"

#include <string>

#include "motion_metrics.hpp"
#include "retarget_output_metrics_parts.hpp"
#include "rigforge/retarget/clip_bake.hpp"
#include "rigforge/retarget/rest_alignment.hpp"

namespace rigforge {

namespace {

Error onFile(Error error, const Character& character) {
  if (error.file.empty()) error.file = character.source.file;
  return error;
}

// Clip `index` of `character` (the `role` side), checked against its skeleton.
Result<const AnimationClip*> checkedClip(const Character& character, int index, const std::string& role) {
  if (index < 0 || index >= static_cast<int>(character.clips.size())) {
    return makeError(ErrorCode::kUsage,
                     "expected a " + role + " clip index below " + std::to_string(character.clips.size()) +
                         ", found " + std::to_string(index),
                     character.source.file);
  }
  const AnimationClip& clip = character.clips[static_cast<size_t>(index)];
  if (clip.skeleton < 0 || clip.skeleton >= static_cast<int>(character.skeletons.size())) {
    return makeError(ErrorCode::kInvalidData,
                     "expected the " + role + " clip '" + clip.name + "' on one of " +
                         std::to_string(character.skeletons.size()) + " skeletons, found skeleton " +
                         std::to_string(clip.skeleton),
                     character.source.file);
  }
  const Skeleton& skeleton = character.skeletons[static_cast<size_t>(clip.skeleton)];
  if (Status status = clip.validate(skeleton.jointCount()); !status) return onFile(status.error(), character);
  return &clip;
}

// The rest analysis of `clip`'s skeleton, which must have two legs (the feet measured).
Result<ArmatureAnalysis> analyzeSide(const Character& character, const AnimationClip& clip,
                                     const std::string& role) {
  Result<ArmatureAnalysis> analysis = analyzeArmature(character, clip.skeleton);
  if (!analysis) return onFile(analysis.error(), character);
  const LimbSet& limbs = analysis->limbs;
  const int legs = (limbs.find(LimbLabel::kLegL) >= 0 ? 1 : 0) + (limbs.find(LimbLabel::kLegR) >= 0 ? 1 : 0);
  if (legs < 2) {
    return makeError(ErrorCode::kInvalidData,
                     "expected two legs on the " + role + " skeleton '" + analysis->skeletonName +
                         "', found " + std::to_string(legs) + " in " + std::to_string(limbs.limbs.size()) +
                         " chains of " + std::to_string(analysis->parents.size()) + " joints",
                     character.source.file);
  }
  return analysis;
}

// The output clip's key times, or its range at the source's frame rate when the output's own is higher.
std::vector<float> measuredTimes(const AnimationClip& output, float sourceFps) {
  return retargetFrameTimes(output, output.estimatedFps() > 1.001f * sourceFps ? sourceFps : 0.0f);
}

}  // namespace

Result<RetargetOutputMetrics> measureRetargetOutput(const Character& source, int sourceClip,
                                                    const Character& output, int outputClip) {
  Result<const AnimationClip*> sourcePlayed = checkedClip(source, sourceClip, "source");
  if (!sourcePlayed) return sourcePlayed.error();
  if (output.clips.empty())
    return makeError(ErrorCode::kInvalidData, "expected an output with a clip, found none",
                     output.source.file);
  Result<const AnimationClip*> outputPlayed = checkedClip(output, outputClip, "output");
  if (!outputPlayed) return outputPlayed.error();
  Result<ArmatureAnalysis> sourceAnalysis = analyzeSide(source, **sourcePlayed, "source");
  if (!sourceAnalysis) return sourceAnalysis.error();
  Result<ArmatureAnalysis> outputAnalysis = analyzeSide(output, **outputPlayed, "output");
  if (!outputAnalysis) return outputAnalysis.error();
  Result<ClipFootContacts> contacts = clipFootContacts(source, sourceClip);
  if (!contacts) return onFile(contacts.error(), source);

  const AnimationClip& played = **outputPlayed;
  const Skeleton& outputSkeleton = output.skeletons[static_cast<size_t>(played.skeleton)];
  const Vec3 outputUp = snappedUp(outputAnalysis->frame);
  const float fps = (*sourcePlayed)->estimatedFps();
  const MeasureSetup setup{source.skeletons[static_cast<size_t>((*sourcePlayed)->skeleton)],
                           **sourcePlayed,
                           outputSkeleton,
                           played,
                           fps > 0.0f ? fps : 30.0f,
                           snappedUp(sourceAnalysis->frame),
                           outputUp,
                           alignBodyFrames(sourceAnalysis->frame, outputAnalysis->frame),
                           matchParts(*sourceAnalysis, *outputAnalysis),
                           makeBodyHull(output, played.skeleton, outputSkeleton.restPose, outputUp)};
  const float heightScale = outputAnalysis->frame.height / sourceAnalysis->frame.height;

  RetargetOutputMetrics metrics;
  metrics.times = measuredTimes(played, setup.sourceFps);
  metrics.frames = static_cast<int>(metrics.times.size());
  const SampledMotion motion = sampleMotion(setup, *contacts, metrics);
  metrics.floorHeight =
      setup.hull.fromSkin ? setup.hull.floor : heightScale * sourceFloor(motion, setup.parts.feet.size());
  measureFeet(setup, motion, heightScale, metrics);
  const Penetration penetration = floorPenetration(motion.bodyLowest, metrics.floorHeight);
  metrics.floorPenetrationMaxCm = 100.0 * penetration.max;
  metrics.floorPenetrationMeanCm = 100.0 * penetration.mean;
  metrics.boneLengthChangeMaxMm = 1000.0 * maxBoneLengthChange(outputSkeleton, motion.outputPositions,
                                                               rootMotionJoint(outputSkeleton, played));
  metrics.accelerationMean =
      meanAcceleration(motion.outputPositions, outputSkeleton.jointCount(), metrics.times);
  metrics.jerkMean = meanJerk(motion.outputPositions, outputSkeleton.jointCount(), metrics.times);
  return metrics;
}

}  // namespace rigforge
