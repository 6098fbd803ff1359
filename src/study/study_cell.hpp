#pragma once

// Running one cell of a study: RigForge's own retargeter, an external retargeting tool, or a rigging method.

#include <string>

#include "rigforge/core/character.hpp"
#include "rigforge/study/study_definition.hpp"
#include "rigforge/study/study_results.hpp"
#include "study_cells.hpp"

namespace rigforge::study {

// Everything one cell reads: the study, its plan and, for a retarget cell, the inputs loaded once per run
// (shared read-only by the cells running at once).
struct CellInputs {
  const StudyDefinition* study = nullptr;
  const CellPlan* plan = nullptr;
  const Character* source = nullptr;  // retarget: the motion's character
  int sourceClip = 0;                 // retarget: its clip index
  const Character* target = nullptr;  // retarget: the character the motion goes onto
  std::string folder;                 // the cell's folder (absolute), created by the caller
  std::string relativeFolder;         // the same relative to the report folder: "cells/<id>"
};

// The result skeleton every runner fills: id, names, method.
StudyCellResult startCell(const CellInputs& inputs);

// RigForge's retargeter with the method's options: output.glb, the record's and the output's metrics.
StudyCellResult runNativeRetargetCell(const CellInputs& inputs);
// The method's command on the motion and character files, its output loaded and measured like a native one;
// its stdout and stderr are kept in the cell folder.
StudyCellResult runExternalRetargetCell(const CellInputs& inputs);
// The rig evaluation's case for the mesh with the method's rigger, weights and influences; the rigged
// character kept as output.glb.
StudyCellResult runRigCell(const CellInputs& inputs);

}  // namespace rigforge::study
