#include "rigforge/retarget/character_retarget.hpp"

#include <string>
#include <utility>

#include "rigforge/armature/chain_map_file.hpp"
#include "rigforge/armature/skeleton_matching.hpp"
#include "rigforge/retarget/clip_bake.hpp"

namespace rigforge {
namespace {

// retargetCharacter's body; `release`, when given, is the source's clip `clipIndex`, emptied once imitated.
Result<CharacterRetarget> retargetReleasing(const Character& source, int clipIndex, AnimationClip* release,
                                            const Character& target, const RetargetSide& targetSide,
                                            const CharacterRetargetOptions& options) {
  if (clipIndex < 0 || clipIndex >= static_cast<int>(source.clips.size())) {
    return makeError(ErrorCode::kUsage,
                     "expected a clip index below " + std::to_string(source.clips.size()) + ", found " +
                         std::to_string(clipIndex),
                     source.source.file);
  }
  if (!reportProgress(options.progress, 0.0f, "preparing")) return cancelledError("preparing");
  const AnimationClip& clip = source.clips[static_cast<size_t>(clipIndex)];
  Result<RetargetSide> sourceSide =
      prepareRetargetSide(source, clip.skeleton, &clip, options.sourcePose, "source");
  if (!sourceSide) return sourceSide.error();
  const ArmatureAnalysis& sourceAnalysis = sourceSide->reference.analysis;
  const ArmatureAnalysis& targetAnalysis = targetSide.reference.analysis;
  ChainMap map;
  if (!options.map) {
    map = matchSkeletons(sourceAnalysis, targetAnalysis);
  } else {
    map = *options.map;
    if (Status status = resolveChainMap(map, sourceAnalysis, targetAnalysis, options.mapName); !status)
      return status.error();
  }
  Result<Retargeter> retargeter = Retargeter::create(sourceSide->reference, targetSide.reference,
                                                     std::move(map), options.retarget, targetSide.hull);
  if (!retargeter) return retargeter.error();
  if (!reportProgress(options.progress, 0.5f, "preparing")) return cancelledError("preparing");
  const ProgressCallback runProgress = progressRange(options.progress, 0.5f, 1.0f);
  Result<RetargetResult> result = release != nullptr
                                      ? retargeter->run(std::move(*release), targetSide.skeleton, runProgress)
                                      : retargeter->run(clip, targetSide.skeleton, runProgress);
  if (!result) return result.error();
  Character character = withRetargetedClip(target, std::move(result->clip), false);
  return CharacterRetarget{std::move(character), std::move(*retargeter), std::move(result->record)};
}

}  // namespace

Result<CharacterRetarget> retargetCharacter(const Character& source, int clipIndex, const Character& target,
                                            const RetargetSide& targetSide,
                                            const CharacterRetargetOptions& options) {
  return retargetReleasing(source, clipIndex, nullptr, target, targetSide, options);
}

Result<CharacterRetarget> retargetCharacter(Character&& source, int clipIndex, const Character& target,
                                            const RetargetSide& targetSide,
                                            const CharacterRetargetOptions& options) {
  AnimationClip* release = clipIndex >= 0 && clipIndex < static_cast<int>(source.clips.size())
                               ? &source.clips[static_cast<size_t>(clipIndex)]
                               : nullptr;
  return retargetReleasing(source, clipIndex, release, target, targetSide, options);
}

}  // namespace rigforge
