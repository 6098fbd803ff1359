#include "study_cells.hpp"

#include <cstdint>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

#include "rigforge/document/content_hash.hpp"
#include "rigforge/document/path_patterns.hpp"

namespace rigforge::study {
namespace {

using nlohmann::json;

// The hashes of the files an external method's arguments name (its script, a config).
json commandFileHashes(const StudyMethod& method, const StudyDefinition& study, FileHashes& hashes) {
  json files = json::object();
  if (!method.command) return files;
  for (const std::string& argument : commandArguments(*method.command, study, {})) {
    std::error_code ec;
    if (argument.find('{') != std::string::npos || !std::filesystem::is_regular_file(argument, ec)) continue;
    if (Result<std::string> hash = hashes.of(argument)) files[argument] = *hash;
  }
  return files;
}

}  // namespace

std::vector<std::string> commandArguments(const StudyCommand& command, const StudyDefinition& study,
                                          const std::vector<std::pair<std::string, std::string>>& values) {
  std::vector<std::string> arguments;
  for (std::string argument : command.arguments) {
    argument = substitutePlaceholder(argument, "{study}", study.folder);
    for (const auto& [key, value] : values) argument = substitutePlaceholder(argument, key, value);
    arguments.push_back(std::move(argument));
  }
  return arguments;
}

Result<std::vector<CellPlan>> planCells(const StudyDefinition& study) {
  FileHashes hashes;
  std::vector<CellPlan> cells;
  const json common = {
      {"rigforge", RIGFORGE_VERSION}, {"kind", toString(study.kind)}, {"sheetFrames", study.sheetFrames}};
  const auto add = [&](CellPlan cell, json key) {
    const StudyMethod& method = study.methods[static_cast<size_t>(cell.method)];
    key["common"] = common;
    key["method"] = method.canonical;
    key["commandFiles"] = commandFileHashes(method, study, hashes);
    cell.id = fnv1aHex(key.dump());
    cells.push_back(std::move(cell));
  };
  if (study.kind == StudyKind::kRetarget) {
    for (size_t m = 0; m < study.motions.size(); ++m) {
      const StudyMotion& motion = study.motions[m];
      Result<std::string> motionHash = hashes.of(motion.path);
      if (!motionHash) return motionHash.error();
      for (size_t c = 0; c < study.characters.size(); ++c) {
        const StudyCharacter& character = study.characters[c];
        Result<std::string> characterHash = hashes.of(character.path);
        if (!characterHash) return characterHash.error();
        for (size_t method = 0; method < study.methods.size(); ++method) {
          CellPlan cell;
          cell.motion = static_cast<int>(m);
          cell.character = static_cast<int>(c);
          cell.method = static_cast<int>(method);
          cell.input = motion.name + " \u2192 " + character.name;
          add(cell, {{"motion", *motionHash},
                     {"clip", motion.clip},
                     {"character", *characterHash},
                     {"rigCharacter", character.rig}});
        }
      }
    }
    return cells;
  }
  std::string rigMotionHash;
  if (!study.rigMotion.empty()) {
    Result<std::string> hash = hashes.of(study.rigMotion);
    if (!hash) return hash.error();
    rigMotionHash = *hash;
  }
  for (size_t m = 0; m < study.meshes.size(); ++m) {
    const StudyMesh& mesh = study.meshes[m];
    json key = {{"rigMotion", rigMotionHash},
                {"skinFrames", study.skinFrames},
                {"voxelSize", study.voxelSize},
                {"source", static_cast<int>(mesh.source)},
                {"seed", mesh.seed}};
    if (!mesh.path.empty()) {
      Result<std::string> hash = hashes.of(mesh.path);
      if (!hash) return hash.error();
      key["mesh"] = *hash;
    }
    for (size_t method = 0; method < study.methods.size(); ++method) {
      CellPlan cell;
      cell.mesh = static_cast<int>(m);
      cell.method = static_cast<int>(method);
      cell.input = mesh.name;
      add(cell, key);
    }
  }
  return cells;
}

}  // namespace rigforge::study
