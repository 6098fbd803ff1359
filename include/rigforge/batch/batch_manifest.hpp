#pragma once

// A batch manifest: the jobs of a whole batch (rig meshes, retarget motions onto characters, convert files),
// written as groups whose inputs are files, globs or the outputs of groups listed before them.

#include <nlohmann/json.hpp>
#include <string>
#include <string_view>
#include <vector>

#include "rigforge/batch/file_jobs.hpp"
#include "rigforge/core/result.hpp"
#include "rigforge/document/path_patterns.hpp"

namespace rigforge {

enum class BatchJobKind { kRig, kRetarget, kConvert };
const char* toString(BatchJobKind kind);

// One input list entry as written: a path or glob ("{models}/BVH/01_0*.bvh"), or every output of an earlier
// group ({"outputsOf": "scans"}); a motion may name its clip ({"file", "clip"}).
struct BatchInput {
  std::string written;    // the path or glob as written; empty when `outputsOf` is set
  std::string outputsOf;  // an earlier group's name
  std::string clip;       // motions only: the clip; empty: the file's first clip
  std::string location;   // its JSON path, for errors ("/jobs/1/retarget/motions/0")
};

// One group of jobs: a kind, its inputs, its options and where each output goes.
struct BatchGroup {
  std::string name;  // unique within the manifest
  BatchJobKind kind = BatchJobKind::kRig;
  std::vector<BatchInput> inputs;      // meshes (rig), motions (retarget) or files (convert)
  std::vector<BatchInput> characters;  // retarget only: the targets
  // Output path template, relative to the manifest's folder: {mesh} (rig), {motion}, {clip}, {character}
  // (retarget), {input} (convert) are the inputs' file stems (and clip name), {group} the group's name.
  std::string output;
  std::string location;  // JSON path of the group ("/jobs/1")

  // rig
  CharacterRigOptions rig;
  std::string rigger = "native";  // or an external rigger of `riggerConfig`
  std::string riggerConfig;       // config file listing external riggers; empty: none
  bool rigReport = false;         // write the rig report beside each output (<output stem>.rig.json)
  // retarget
  CharacterRetargetOptions retarget;  // the chain map (`map`) loaded once, when the manifest names one
  ReferencePoseChoice targetPose;
  // every kind: how its files are read (the verbs' --unit, --up, --keep-units), the characters of a retarget
  // included
  ImportOptions import;
  // retarget and convert
  SaveOptions save;
  CharacterConversion conversion;  // convert only

  // The options with every default, as the job hash sees them; with the bytes of the files they name (the
  // chain map, the riggers' config), so editing one re-runs the group.
  nlohmann::json canonical;
  std::vector<std::string> optionFiles;  // files whose bytes the hash includes (map, config)
};

// Where placeholders in a manifest's paths point: {models} (Debian's assimp-testmodels, or
// $RIGFORGE_MODELS_DIR) and {manifest} (the manifest's folder).
struct BatchPaths {
  std::string models = modelsFolder();
  std::string manifest;  // empty: the folder of the file being read
};

// A parsed manifest.
struct BatchManifest {
  std::string file;    // the manifest's path as given
  std::string folder;  // {manifest}: relative inputs and outputs start here
  std::string name;    // default: the file's stem
  std::string state;   // the batch's own folder (logs, Slurm scripts); default "<folder>/<stem>.batch"
  BatchPaths paths;
  std::vector<BatchGroup> groups;
};

// Reads a manifest (kind "batch", version 1):
//   {"rigforge": "batch", "version": 1, "name", "state",
//    "jobs": [
//      {"name", "rig": {"meshes": [...], "output": "out/{mesh}.glb", "weights": "heat" | "voxel" | "nearest",
//                       "influences": 4 | 8, "profile": "mixamo" | "vrm" | "unity" | "unreal",
//                       "up": "auto" | "y" | "z" | "-z" | "x", "force", "normalize", "report",
//                       "rigger": "native", "config": FILE}},
//      {"name", "retarget": {"motions": [PATH | GLOB | {"file", "clip"} | {"outputsOf"}],
//                            "characters": [PATH | GLOB | {"outputsOf": GROUP}],
//                            "output": "out/{character}/{motion}.glb", "options": {...RetargetOptions...},
//                            "sourcePose", "targetPose": "auto" | "rest" | "first" | FRAME, "map": FILE,
//                            "fps"}},
//      {"name", "convert": {"inputs": [...], "output": "out/{input}.bvh", "clip", "scale", "fps",
//                           "rotationOrder"}}]}
// and in any group's object "import": {"unit": "cm" | metres per unit, "up": "y" | "z" | "-z" | "x",
// "keepUnits": false}, how its files are read (default: detected).
// Every key is checked with its JSON path ("/jobs/1/retarget/options/ik/solver: …"); unknown keys, a
// duplicate group name and an `outputsOf` naming no earlier group are errors. Files are not looked at here
// (planBatch expands the inputs), except the chain map and the riggers' config, read once.
Result<BatchManifest> parseBatchManifest(std::string_view text, const std::string& nameForErrors,
                                         const BatchPaths& paths = {});
Result<BatchManifest> loadBatchManifest(const std::string& path, const BatchPaths& paths = {});

}  // namespace rigforge
