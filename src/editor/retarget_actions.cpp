#include "rigforge/editor/retarget_actions.hpp"

#include <chrono>

#include "rigforge/armature/skeleton_matching.hpp"
#include "rigforge/editor/file_actions.hpp"
#include "rigforge/eval/retarget_metrics.hpp"
#include "rigforge/retarget/character_retarget.hpp"

namespace rigforge::editor {
namespace {

std::vector<PairingLimb> pairingLimbs(const RetargetSide& side) {
  std::vector<PairingLimb> limbs;
  const Skeleton& skeleton = side.reference.skeleton;
  for (const Limb& limb : side.reference.analysis.limbs.limbs) {
    limbs.push_back(PairingLimb{
        limb.label, ChainEnds{skeleton.jointNames[limb.root()], skeleton.jointNames[limb.effector()]}});
  }
  return limbs;
}

int pairingLimbIndex(const RetargetSide& side, const ChainEnds& ends) {
  const Skeleton& skeleton = side.reference.skeleton;
  const std::vector<Limb>& limbs = side.reference.analysis.limbs.limbs;
  for (size_t l = 0; l < limbs.size(); ++l) {
    if (skeleton.jointNames[limbs[l].root()] == ends.root &&
        skeleton.jointNames[limbs[l].effector()] == ends.effector) {
      return static_cast<int>(l);
    }
  }
  return -1;
}

}  // namespace

bool RetargetPairing::matches(const Document& document) const {
  const DocumentCharacter* primary = document.find(document.primary);
  return primary != nullptr && source == document.primary && target == document.secondary &&
         sourceClip == primary->clip;
}

Result<RetargetPairing> prepareRetargetPairing(const Document& document) {
  const DocumentCharacter* source = document.find(document.primary);
  const DocumentCharacter* target = document.find(document.secondary);
  if (source == nullptr || target == nullptr) {
    return makeError(ErrorCode::kUsage,
                     "expected a source (primary) and a target (secondary) character, found " +
                         std::string(source == nullptr ? "no source" : "no target"));
  }
  if (source->clip < 0) {
    return makeError(ErrorCode::kUsage, "expected the source to show a clip to retarget, found its rest pose",
                     source->path);
  }
  RetargetPairing pairing;
  pairing.source = source->id;
  pairing.target = target->id;
  pairing.sourceClip = source->clip;
  const AnimationClip& clip = source->character.clips[static_cast<size_t>(source->clip)];
  Result<RetargetSide> sourceSide =
      prepareRetargetSide(source->character, clip.skeleton, &clip, {}, "source");
  if (!sourceSide) return sourceSide.error();
  const int targetSkeleton = mainSkeletonIndex(target->character);
  const AnimationClip* targetClip = nullptr;
  for (const AnimationClip& each : target->character.clips) {
    if (each.skeleton == targetSkeleton) {
      targetClip = &each;
      break;
    }
  }
  Result<RetargetSide> targetSide = prepareRetargetSide(target->character, -1, targetClip, {}, "target");
  if (!targetSide) return targetSide.error();
  pairing.sourceSide = std::move(*sourceSide);
  pairing.targetSide = std::move(*targetSide);
  pairing.automatic =
      matchSkeletons(pairing.sourceSide.reference.analysis, pairing.targetSide.reference.analysis);
  pairing.sourceLimbs = pairingLimbs(pairing.sourceSide);
  pairing.targetLimbs = pairingLimbs(pairing.targetSide);
  return pairing;
}

float pairScore(const RetargetPairing& pairing, const ChainEnds& sourceEnds, const ChainEnds& targetEnds) {
  const int sourceLimb = pairingLimbIndex(pairing.sourceSide, sourceEnds);
  const int targetLimb = pairingLimbIndex(pairing.targetSide, targetEnds);
  if (sourceLimb < 0 || targetLimb < 0) return -1.0f;
  const MatchTerms terms = scoreChains(pairing.sourceSide.reference.analysis, sourceLimb,
                                       pairing.targetSide.reference.analysis, targetLimb);
  return totalScore(terms, MatchWeights{});
}

const ChainMap& effectiveChainMap(const Document& document, const RetargetPairing& pairing) {
  return document.retarget.map ? *document.retarget.map : pairing.automatic;
}

Result<RetargetRunInput> retargetRunInput(const Document& document, const RetargetPairing& pairing) {
  if (!pairing.matches(document)) {
    return makeError(ErrorCode::kUsage, "expected the retarget pairing of the current source and target");
  }
  RetargetRunInput input;
  input.source = *document.find(pairing.source);
  input.target = *document.find(pairing.target);
  input.pairing = pairing;
  input.setup = document.retarget;
  input.run = document.retargetRuns + 1;
  input.placement = placementBeside(document, input.target.character);
  return input;
}

Result<DocumentCharacter> runRetarget(const RetargetRunInput& input, const ProgressCallback& progress) {
  CharacterRetargetOptions options;
  options.retarget = input.setup.options();
  options.progress = progress;
  if (input.setup.map) {
    options.map = *input.setup.map;
    options.mapName = input.setup.mapOrigin;
  }
  const auto started = std::chrono::steady_clock::now();
  Result<CharacterRetarget> retargeted = retargetCharacter(
      input.source.character, input.source.clip, input.target.character, input.pairing.targetSide, options);
  if (!retargeted) return retargeted.error();
  RetargetProvenance provenance;
  provenance.source = input.source.id;
  provenance.target = input.target.id;
  provenance.label = input.setup.describe();
  provenance.metrics = computeRetargetMetrics(retargeted->retargeter, retargeted->record);
  provenance.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  DocumentCharacter result;
  result.character = std::move(retargeted->character);
  result.character.name =
      input.target.character.name + " <- " + input.source.character.name + " #" + std::to_string(input.run);
  result.clip = result.character.clips.empty() ? -1 : 0;
  result.placement = input.placement;
  result.retargeted = std::move(provenance);
  return result;
}

}  // namespace rigforge::editor
