#pragma once

// The cells of a study, each with the key that names its folder and its cache entry.

#include <string>
#include <vector>

#include "rigforge/study/study_definition.hpp"

namespace rigforge::study {

// One (input, method) pair to run. Indices point into the study's lists; -1 where a list does not apply.
struct CellPlan {
  int motion = -1;     // StudyDefinition::motions (retarget)
  int character = -1;  // StudyDefinition::characters (retarget)
  int mesh = -1;       // StudyDefinition::meshes (rig)
  int method = 0;      // StudyDefinition::methods
  std::string id;      // 16 hex digits: FNV-1a 64 of the cell's key
  std::string input;   // "01_01 → HUMAN", "seed 3"
};

// Every cell, input-major (motion, then character; or mesh), methods in the study's order within an input.
// The key hashes RigForge's version, the study kind, the method as parsed (with defaults), every input file's
// bytes and clip, the settings the cell depends on and, for an external method, the bytes of every argument
// that names an existing file (its script): changing any of them makes a new cell. Fails only when an input
// file cannot be read.
Result<std::vector<CellPlan>> planCells(const StudyDefinition& study);

// The arguments of an external method with its placeholders filled: `values` maps "{source}" and the like to
// their text; {study} is always the study's folder.
std::vector<std::string> commandArguments(const StudyCommand& command, const StudyDefinition& study,
                                          const std::vector<std::pair<std::string, std::string>>& values);

}  // namespace rigforge::study
