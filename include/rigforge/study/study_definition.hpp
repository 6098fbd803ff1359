#pragma once

#include <cstdint>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "rigforge/core/result.hpp"
#include "rigforge/document/path_patterns.hpp"
#include "rigforge/retarget/reference_pose.hpp"
#include "rigforge/retarget/retarget_options.hpp"
#include "rigforge/rig/weights_options.hpp"

namespace rigforge {

// What a study compares: retargeting methods (motions × characters) or rigging methods (meshes).
enum class StudyKind { kRetarget, kRig };

const char* toString(StudyKind kind);

// One motion of a retarget study: a file and the clip in it.
struct StudyMotion {
  std::string path;  // resolved file path
  std::string clip;  // clip name; empty: the file's first clip
  std::string name;  // shown in the tables: the file's stem, with the clip when one is named
};

// One character of a retarget study: a rigged file the motions go onto, or a static mesh RigForge rigs first
// (natively, default options) once per run.
struct StudyCharacter {
  std::string path;
  std::string name;  // the file's stem
  bool rig = false;  // rig the mesh before retargeting onto it
};

// One mesh of a rig study and what its rig is compared with.
struct StudyMesh {
  enum class Source {
    kSynthetic,  // a synthetic humanoid of `seed` with its ground-truth skeleton and skin
    kOwnRig,     // a rigged file: its own skeleton and skin are the reference
    kStatic,     // a static mesh: no reference, shape checks and skin against nearest-bone weights
  };
  Source source = Source::kSynthetic;
  std::uint32_t seed = 1;  // kSynthetic
  std::string path;        // kOwnRig, kStatic
  std::string name;        // "seed 3", the file's name
};

// An external program as a method: its argument vector with placeholders, run without a shell. Retarget
// studies fill {source} (the motion file), {clip}, {target} (the character file) and {output} (the file it
// must write); rig studies fill {mesh} (an OBJ) and {output} (the rig it must write, `format`); both fill
// {workdir} (a fresh scratch folder) and {study} (the study file's folder).
struct StudyCommand {
  std::vector<std::string> arguments;
  double timeoutSeconds = 600.0;
  std::string outputExtension = "glb";  // retarget: the extension of {output} (glb, gltf, bvh, fbx…)
  std::string format = "rignet";        // rig: the rig file format {output} holds
};

// One named configuration: RigForge's own retargeter or rigger with a full set of options, or an external
// program.
struct StudyMethod {
  std::string name;
  std::optional<StudyCommand> command;  // set: an external method
  // Retarget studies, RigForge's own.
  RetargetOptions retarget;
  ReferencePoseChoice sourcePose;
  ReferencePoseChoice targetPose;
  // Rig studies, RigForge's own.
  WeightsMethod weights = WeightsMethod::kHeat;
  int influences = 4;
  nlohmann::json canonical;  // the method as parsed with every default filled in: the cache key's part
};

// A whole study as its file describes it, paths resolved.
struct StudyDefinition {
  std::string file;    // the study file
  std::string folder;  // what {study} stands for: the study file's folder
  std::string name;
  std::string description;
  StudyKind kind = StudyKind::kRetarget;
  std::vector<StudyMotion> motions;        // retarget
  std::vector<StudyCharacter> characters;  // retarget
  std::vector<StudyMesh> meshes;           // rig
  std::string rigMotion;                   // rig: the clip file the skins play ("" = {models}/BVH/01_01.bvh)
  int skinFrames = 24;                     // rig: frames of that clip the skins are compared on
  float voxelSize = 0.01f;                 // rig: marching-cubes spacing of the synthetic humanoids, metres
  std::vector<StudyMethod> methods;
  std::string primaryMetric;  // the error the report plots; "" = the kind's default
  std::string timeMetric;     // the cost axis; "" = the kind's default
  std::string sheetFrames;    // the contact sheets' frame selection ("" = about 12 frames)
};

// Where placeholders in a study file's paths point: {models} (Debian's assimp-testmodels, or
// $RIGFORGE_MODELS_DIR) and {study} (the study file's folder).
struct StudyPaths {
  std::string models = modelsFolder();
  std::string study;  // empty: the folder of the file being read
};

// Reads a study file (kind "study", version 1):
//   {"rigforge": "study", "version": 1, "name", "description", "kind": "retarget" | "rig",
//    "inputs": {"motions": ["{models}/BVH/01_0*.bvh", {"file", "clip"}],
//               "characters": ["{models}/X/BCN_Epileptic.X", {"rig": "{models}/BLEND/HUMAN.blend"}],
//               "meshes": [{"synthetic": {"seeds": [1, 2]}}, {"file", "reference": "own" | "none"}],
//               "rigMotion", "skinFrames", "voxelSize"},
//    "methods": [{"name", "retarget": {...RetargetOptions...}, "sourcePose", "targetPose"} |
//                {"name", "rig": {"weights", "influences"}} |
//                {"name", "command": [...], "timeoutSeconds", "output" | "format"}],
//    "report": {"primaryMetric", "timeMetric", "sheetFrames"}}
// Globs (* and ? in the file name) expand in name order; a glob matching nothing, a missing file, a duplicate
// method name or an unknown key is an error with the JSON path ("/methods/2/retarget/ik/solver: …").
Result<StudyDefinition> loadStudy(const std::string& path, const StudyPaths& paths = {});
// The same from text; `nameForErrors` names it in errors and its folder is {study}.
Result<StudyDefinition> parseStudy(std::string_view text, const std::string& nameForErrors,
                                   const StudyPaths& paths = {});

}  // namespace rigforge
