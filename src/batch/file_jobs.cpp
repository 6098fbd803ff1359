#include "rigforge/batch/file_jobs.hpp"

#include <chrono>
#include <utility>

#include "rigforge/armature/armature_analysis.hpp"
#include "rigforge/document/atomic_file.hpp"
#include "rigforge/rig/rig_report_json.hpp"

namespace rigforge {

Result<CharacterRig> rigFile(const RigFileJob& job, AutoRigger& rigger) {
  Result<Character> loaded = loadCharacter(job.mesh, job.import);
  if (!loaded) return loaded.error();
  Result<CharacterRig> rigged = rigCharacter(*loaded, rigger, job.options);
  if (!rigged) return rigged.error();
  if (Status status = saveCharacter(rigged->character, job.output); !status) return status.error();
  if (!job.report.empty()) {
    if (Status status = writeFileAtomically(job.report, toJson(*rigged).dump(2) + "\n"); !status)
      return status.error();
  }
  return rigged;
}

Result<RetargetTarget> loadRetargetTarget(const std::string& path, const ImportOptions& import,
                                          const ReferencePoseChoice& pose) {
  RetargetTarget target;
  target.path = path;
  Result<Character> loaded = loadCharacter(path, import);
  if (!loaded) return loaded.error();
  target.character = std::move(*loaded);
  const int skeleton = mainSkeletonIndex(target.character);
  Result<RetargetSide> side =
      prepareRetargetSide(target.character, skeleton, target.character.firstClipOn(skeleton), pose, "target");
  if (!side) return side.error();
  target.side = std::move(*side);
  return target;
}

Result<RetargetFileOutcome> retargetFile(const RetargetFileJob& job, const RetargetTarget& target) {
  const auto started = std::chrono::steady_clock::now();
  Result<Character> source = loadCharacter(job.source, job.import);
  if (!source) return source.error();
  if (source->clips.empty())
    return makeError(ErrorCode::kUsage, "expected a file with a clip, found none", job.source);
  int clipIndex = 0;
  if (!job.clip.empty()) {
    clipIndex = source->findClip(job.clip);
    if (clipIndex < 0) {
      std::string available;
      for (const AnimationClip& each : source->clips)
        available += (available.empty() ? "" : ", ") + each.name;
      return makeError(ErrorCode::kUsage,
                       "clip: expected one of [" + available + "], found '" + job.clip + "'", job.source);
    }
  }
  RetargetFileOutcome outcome;
  outcome.clip = source->clips[static_cast<size_t>(clipIndex)].name;
  Result<CharacterRetarget> retargeted =
      retargetCharacter(std::move(*source), clipIndex, target.character, target.side, job.options);
  if (!retargeted) return retargeted.error();
  outcome.sourceReference = retargeted->retargeter.sourceReference();
  outcome.targetReference = retargeted->retargeter.targetReference();
  outcome.metrics = computeRetargetMetrics(retargeted->retargeter, retargeted->record);
  if (Status status = saveCharacter(retargeted->character, job.output, job.save); !status)
    return status.error();
  outcome.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  return outcome;
}

Result<ConvertFileOutcome> convertFile(const ConvertFileJob& job) {
  Result<Character> loaded = loadCharacter(job.input, job.import);
  if (!loaded) return loaded.error();
  if (Status status = convertCharacter(*loaded, job.conversion, job.input); !status) return status.error();
  if (Status status = saveCharacter(*loaded, job.output, job.save); !status) return status.error();
  ConvertFileOutcome outcome;
  outcome.clips = static_cast<int>(loaded->clips.size());
  outcome.warnings = loaded->source.warnings;
  return outcome;
}

}  // namespace rigforge
