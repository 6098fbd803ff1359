// loadGltf / parseGltf: parse with tinygltf (gltf_load), convert step by step (gltf_read_*), then
// validate the Character before handing it out.
#include <filesystem>

#include "gltf_load.hpp"
#include "gltf_read.hpp"
#include "rigforge/document/atomic_file.hpp"
#include "rigforge/io/gltf.hpp"
#include "rigforge/kinematics/character_transform.hpp"

namespace rigforge {

namespace {

Status applyForcedConversion(Character& character, const ImportOptions& options) {
  const float metresPerUnit = options.metresPerUnit.value_or(1.0f);
  const UpAxis up = options.up.value_or(UpAxis::kY);
  character.source.metresPerUnit = metresPerUnit;
  character.source.detectedUp = toString(up);
  if (options.metresPerUnit) character.source.detectedUnit = "forced";
  if (!options.convertToMetresYUp || (metresPerUnit == 1.0f && up == UpAxis::kY)) return {};
  return convertUnitsAndAxes(character, metresPerUnit, up);
}

}  // namespace

Result<Character> parseGltf(std::string_view bytes, const std::string& nameForErrors,
                            const std::string& baseDir, const ImportOptions& options) {
  Result<gltf::LoadedModel> loaded = gltf::loadGltfModel(bytes, nameForErrors, baseDir);
  if (!loaded) return loaded.error();
  Character character;
  character.name = std::filesystem::path(nameForErrors).stem().string();
  character.source.file = nameForErrors;
  character.source.format = loaded->binary ? "GLB" : "glTF";
  character.source.metresPerUnit = 1.0f;
  character.source.detectedUnit = "m";
  character.source.detectedUp = "+Y";
  character.source.warnings = loaded->warnings;
  try {
    gltf::ReadContext context{loaded->model, nameForErrors, character, {}, {}};
    for (Status (*step)(gltf::ReadContext&) : {gltf::readMaterials, gltf::readSkeleton, gltf::readMeshes,
                                               gltf::readSkinsAndInstances, gltf::readAnimations}) {
      if (Status status = step(context); !status) return status.error();
    }
  } catch (const std::exception& exception) {
    return makeError(ErrorCode::kInvalidData,
                     std::string("expected a readable glTF model, found: ") + exception.what(),
                     nameForErrors);
  }
  if (Status status = character.validate(); !status) {
    Error error = status.error();
    error.file = nameForErrors;
    return error;
  }
  if (Status status = applyForcedConversion(character, options); !status) return status.error();
  return character;
}

Result<Character> loadGltf(const std::string& path, const ImportOptions& options) {
  Result<std::string> text = readFileText(path);
  if (!text) return text.error();
  std::string baseDir = std::filesystem::path(path).parent_path().string();
  if (baseDir.empty()) baseDir = ".";
  return parseGltf(text.value(), path, baseDir, options);
}

}  // namespace rigforge
