#include <chrono>
#include <filesystem>

#include "rigforge/eval/retarget_metrics.hpp"
#include "rigforge/eval/retarget_output_metrics.hpp"
#include "rigforge/io/character_file.hpp"
#include "rigforge/retarget/character_retarget.hpp"
#include "rigforge/retarget/retarget_side.hpp"
#include "study_cell.hpp"
#include "study_columns.hpp"

namespace rigforge::study {
namespace {

// The mean effector error over the IK chains of each frame, cm.
StudyCurve effectorErrorCurve(const RetargetRecord& record) {
  std::vector<float> errors;
  const size_t chains = static_cast<size_t>(record.chains);
  for (size_t f = 0; f < record.times.size(); ++f) {
    double sum = 0.0;
    for (size_t c = 0; c < chains; ++c)
      sum += (record.effectors[f * chains + c] - record.goals[f * chains + c]).norm();
    errors.push_back(chains == 0 ? 0.0f : static_cast<float>(100.0 * sum / static_cast<double>(chains)));
  }
  return curveOf("effectorErrorCm", "IK effector error", "cm", record.times, errors);
}

}  // namespace

StudyCellResult startCell(const CellInputs& inputs) {
  const StudyDefinition& study = *inputs.study;
  const CellPlan& plan = *inputs.plan;
  StudyCellResult cell;
  cell.id = plan.id;
  cell.input = plan.input;
  cell.method = study.methods[static_cast<size_t>(plan.method)].name;
  if (plan.motion >= 0) cell.motion = study.motions[static_cast<size_t>(plan.motion)].name;
  if (plan.character >= 0) cell.character = study.characters[static_cast<size_t>(plan.character)].name;
  if (plan.mesh >= 0) cell.character = study.meshes[static_cast<size_t>(plan.mesh)].name;
  return cell;
}

StudyCellResult runNativeRetargetCell(const CellInputs& inputs) {
  const auto started = std::chrono::steady_clock::now();
  StudyCellResult cell = startCell(inputs);
  const StudyMethod& method = inputs.study->methods[static_cast<size_t>(inputs.plan->method)];
  const Character& target = *inputs.target;
  const auto fail = [&](const Error& error) {
    cell.error = error.toString();
    return cell;
  };
  const int targetSkeleton = mainSkeletonIndex(target);
  Result<RetargetSide> side = prepareRetargetSide(target, targetSkeleton, target.firstClipOn(targetSkeleton),
                                                  method.targetPose, "target");
  if (!side) return fail(side.error());
  CharacterRetargetOptions options;
  options.retarget = method.retarget;
  options.sourcePose = method.sourcePose;
  Result<CharacterRetarget> retargeted =
      retargetCharacter(*inputs.source, inputs.sourceClip, target, *side, options);
  if (!retargeted) return fail(retargeted.error());
  const std::string output = (std::filesystem::path(inputs.folder) / "output.glb").string();
  if (Status saved = saveCharacter(retargeted->character, output); !saved) return fail(saved.error());
  cell.output = inputs.relativeFolder + "/output.glb";
  Result<RetargetOutputMetrics> measured =
      measureRetargetOutput(*inputs.source, inputs.sourceClip, retargeted->character, 0);
  if (!measured) return fail(measured.error());
  addOutputMetrics(*measured, cell);
  const RetargetRecord& record = retargeted->record;
  addRecordMetrics(computeRetargetMetrics(retargeted->retargeter, record), record.chains, cell);
  if (record.chains > 0) cell.curves.push_back(effectorErrorCurve(record));
  cell.ok = true;
  cell.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  return cell;
}

}  // namespace rigforge::study
