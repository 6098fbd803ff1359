#pragma once

#include <optional>
#include <string>

#include "rigforge/armature/chain_map.hpp"
#include "rigforge/core/character.hpp"
#include "rigforge/core/progress.hpp"
#include "rigforge/core/result.hpp"
#include "rigforge/retarget/reference_pose.hpp"
#include "rigforge/retarget/retarget_options.hpp"
#include "rigforge/retarget/retarget_side.hpp"
#include "rigforge/retarget/retargeter.hpp"

namespace rigforge {

// Choices of retargetCharacter beyond the retargeter's own.
struct CharacterRetargetOptions {
  RetargetOptions retarget;
  ReferencePoseChoice sourcePose;  // how the source's reference pose is chosen (auto by default)
  std::optional<ChainMap> map;     // a chain map as loaded (not yet resolved); nullopt matches the skeletons
  std::string mapName;             // the map's file, for its errors
  ProgressCallback progress;       // "preparing" (the source's reference pose and analysis, the map) up to
                                   // 0.5, then the run's stages (Retargeter::run); false cancels (kCancelled)
};

// A retargeted character: the target with the new clip as its only clip, the retargeter that made it (its
// tables and reference poses, for metrics) and the run's per-frame record.
struct CharacterRetarget {
  Character character;
  Retargeter retargeter;
  RetargetRecord record;
};

// Puts clip `clipIndex` of `source` on `target`, whose side was prepared once (prepareRetargetSide with the
// role "target") so that many sources can share it: prepares the source side by `options.sourcePose`, pairs
// the chains (matchSkeletons on the two reference analyses, or `options.map` resolved against them), builds
// the Retargeter with the target's hull, runs it and keeps everything of `target` but its clips
// (withRetargetedClip). The CLI (`rigforge retarget`), the editor and the bindings retarget this way. A clip
// index out of range is a kUsage error; errors from each step pass through.
Result<CharacterRetarget> retargetCharacter(const Character& source, int clipIndex, const Character& target,
                                            const RetargetSide& targetSide,
                                            const CharacterRetargetOptions& options = {});
// The same for a source the caller is done with: clip `clipIndex` of `source` is emptied once imitated
// (Retargeter::run on an rvalue clip), so that a long source clip does not stay in memory through the bake.
// The file verbs (retargetFile: the CLI and batches) retarget this way.
Result<CharacterRetarget> retargetCharacter(Character&& source, int clipIndex, const Character& target,
                                            const RetargetSide& targetSide,
                                            const CharacterRetargetOptions& options = {});

}  // namespace rigforge
