#include <filesystem>

#include "rigforge/eval/rig_evaluation.hpp"
#include "study_cell.hpp"
#include "study_columns.hpp"

namespace rigforge::study {

StudyCellResult runRigCell(const CellInputs& inputs) {
  StudyCellResult cell = startCell(inputs);
  const StudyDefinition& study = *inputs.study;
  const StudyMethod& method = study.methods[static_cast<size_t>(inputs.plan->method)];
  const StudyMesh& mesh = study.meshes[static_cast<size_t>(inputs.plan->mesh)];
  RigEvaluationOptions options;
  options.weights = method.weights;
  options.influences = method.influences;
  options.voxelSize = study.voxelSize;
  options.motion = study.rigMotion;
  options.skinFrames = study.skinFrames;
  options.keepDir = inputs.folder;
  if (method.command) {
    ExternalRiggerConfig rigger;
    rigger.name = method.name;
    rigger.command = commandArguments(*method.command, study, {});
    rigger.scratchRoot = inputs.folder;
    rigger.timeoutSeconds = method.command->timeoutSeconds;
    rigger.format = method.command->format;
    options.rigger = std::move(rigger);
  }
  RigCaseResult rig;
  switch (mesh.source) {
    case StudyMesh::Source::kSynthetic:
      rig = evaluateSyntheticHumanoid(mesh.seed, options);
      break;
    case StudyMesh::Source::kOwnRig:
      rig = evaluateAgainstOwnRig(mesh.path, options);
      break;
    case StudyMesh::Source::kStatic:
      rig = evaluateStaticMesh(mesh.path, options);
      break;
  }
  cell.seconds = rig.seconds;
  addRigMetrics(rig, cell);
  if (!rig.kept.empty())
    cell.output = inputs.relativeFolder + "/" + std::filesystem::path(rig.kept).filename().string();
  cell.ok = rig.valid;
  if (!rig.valid) cell.error = rig.error.empty() ? "no valid rig came out" : rig.error;
  return cell;
}

}  // namespace rigforge::study
