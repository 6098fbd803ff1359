#pragma once

// The file-to-file jobs of RigForge: rig a mesh, retarget a motion onto a character, convert a file. The
// verbs `rigforge rig`, `rigforge retarget` and `rigforge convert` run one at a time; a batch runs thousands.

#include <string>
#include <vector>

#include "rigforge/core/character.hpp"
#include "rigforge/core/result.hpp"
#include "rigforge/eval/retarget_metrics.hpp"
#include "rigforge/io/character_file.hpp"
#include "rigforge/kinematics/character_conversion.hpp"
#include "rigforge/retarget/character_retarget.hpp"
#include "rigforge/rig/auto_rigger.hpp"
#include "rigforge/rig/character_rigging.hpp"

namespace rigforge {

// Rig one static mesh and write the rigged character.
struct RigFileJob {
  std::string mesh;    // the static mesh or scan to rig (any format loadCharacter reads)
  std::string output;  // the rigged character, .glb or .gltf
  std::string report;  // where the rig report goes (JSON, as `rigforge rig --report`); empty: nowhere
  ImportOptions import;
  CharacterRigOptions options;
};

// Loads `job.mesh`, rigs it with `rigger` (rigCharacter) and writes the output and the report atomically.
// Errors name the file: loading, rigging (a mesh that does not look humanoid, unless options.rig.force),
// writing.
Result<CharacterRig> rigFile(const RigFileJob& job, AutoRigger& rigger);

// A character loaded and prepared once as the target of many retargets.
struct RetargetTarget {
  std::string path;  // the file it was loaded from
  Character character;
  RetargetSide side;
};

// Loads the character at `path` and prepares its main skeleton's side (prepareRetargetSide with the role
// "target", reference pose chosen by `pose` among its rest pose and its first clip's frames).
Result<RetargetTarget> loadRetargetTarget(const std::string& path, const ImportOptions& import,
                                          const ReferencePoseChoice& pose);

// Put one clip of a motion file on a prepared target and write the result.
struct RetargetFileJob {
  std::string source;  // the motion file (BVH, glTF, FBX, …)
  std::string clip;    // the source's clip by name; empty: its first clip
  std::string output;  // .glb, .gltf or .bvh
  ImportOptions import;
  CharacterRetargetOptions options;
  SaveOptions save;
};

// What a retarget job did.
struct RetargetFileOutcome {
  std::string clip;  // the source clip's name
  RetargetMetrics metrics;
  ReferencePoseInfo sourceReference;  // which pose each side was read in, and why
  ReferencePoseInfo targetReference;
  double seconds = 0.0;  // load + retarget + write, seconds
};

// Loads the source, picks its clip, retargets it onto `target` (retargetCharacter), measures the run
// (computeRetargetMetrics) and writes the target with the new clip atomically. Errors name the source: a file
// with no clip, a clip name it does not have (the message lists those it has), and every step's own.
Result<RetargetFileOutcome> retargetFile(const RetargetFileJob& job, const RetargetTarget& target);

// Convert one file to another format.
struct ConvertFileJob {
  std::string input;
  std::string output;  // .glb, .gltf or .bvh
  ImportOptions import;
  CharacterConversion conversion;
  SaveOptions save;
};

// What a convert job wrote.
struct ConvertFileOutcome {
  int clips = 0;                      // clips written
  std::vector<std::string> warnings;  // the importer's (units and axes it assumed, parts it skipped)
};

// Loads, converts (convertCharacter) and saves atomically; errors name the file.
Result<ConvertFileOutcome> convertFile(const ConvertFileJob& job);

}  // namespace rigforge
