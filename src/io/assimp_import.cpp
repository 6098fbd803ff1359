#include "rigforge/io/assimp_import.hpp"

#include <assimp/commonMetaData.h>
#include <assimp/config.h>
#include <assimp/postprocess.h>
#include <assimp/scene.h>

#include <assimp/Importer.hpp>
#include <exception>
#include <filesystem>
#include <regex>

#include "assimp_animation.hpp"
#include "assimp_bind_pose.hpp"
#include "assimp_context.hpp"
#include "assimp_materials.hpp"
#include "assimp_meshes.hpp"
#include "assimp_precheck.hpp"
#include "assimp_skeleton.hpp"
#include "assimp_units.hpp"

namespace rigforge {

namespace {

namespace fs = std::filesystem;
using assimp_detail::ImportContext;

// Post-processing, chosen to keep the file's own vertex data (a scan's vertex count and order survive):
// polygons are triangulated and meshes split by primitive type (so points and lines can be dropped with a
// warning), UVs flipped to glTF's top-left origin, and the result validated. No vertex joining, no weight
// limiting (RigForge keeps 8 and warns), no scaling. Normals are generated separately, only where missing.
constexpr unsigned kReadFlags =
    aiProcess_Triangulate | aiProcess_SortByPType | aiProcess_FlipUVs | aiProcess_ValidateDataStructure;

// Smooth normals (vertex count unchanged) for meshes without any; ignored by Assimp where normals exist.
constexpr unsigned kNormalFlags = aiProcess_GenSmoothNormals;

std::string formatName(const aiScene& scene, const std::string& path) {
  aiString format;
  if (scene.mMetaData != nullptr && scene.mMetaData->Get(AI_METADATA_SOURCE_FORMAT, format)) {
    std::string name = assimp_detail::toString(format);
    if (const size_t at = name.find(" Importer"); at != std::string::npos) name.erase(at);
    if (!name.empty()) return name;
  }
  return fs::path(path).extension().string();
}

// The place Assimp's message names, if any: "Line 45: …" (the DirectX reader, line 45), or a scene element
// its validation found wrong ("aiMesh::mFaces[0]::mIndices[2] is out of range").
std::string placeIn(const std::string& message) {
  static const std::regex kLine(R"(\b[Ll]ine:? ?(\d+))");
  static const std::regex kElement(R"(\bai\w+::\w+\[\d+\](::\w+\[\d+\])*)");
  std::smatch match;
  if (std::regex_search(message, match, kLine)) return match[1].str();
  if (std::regex_search(message, match, kElement)) return match[0].str();
  return {};
}

Error assimpFailure(const std::string& path, const std::string& message) {
  const std::string extension = fs::path(path).extension().string();
  const bool unknown = message.find("No suitable reader") != std::string::npos;
  return makeError(unknown ? ErrorCode::kUnsupported : ErrorCode::kParse,
                   (unknown ? std::string("expected a format Assimp reads, found none for this file")
                            : "expected a valid " + (extension.empty() ? std::string("model") : extension) +
                                  " file, found content Assimp rejects") +
                       " (Assimp: " + (message.empty() ? std::string("no message") : message) + ")",
                   path, placeIn(message));
}

Status checkReadable(const std::string& path) {
  std::error_code ec;
  if (!fs::exists(path, ec))
    return makeError(ErrorCode::kIo, "expected a readable file, found no such file", path);
  if (fs::is_directory(path, ec)) return makeError(ErrorCode::kIo, "expected a file, found a folder", path);
  const auto size = fs::file_size(path, ec);
  if (ec) return makeError(ErrorCode::kIo, "expected a readable file, found " + ec.message(), path);
  if (size == 0) return makeError(ErrorCode::kParse, "expected a model file, found an empty file", path);
  return {};
}

// A short account of the Assimp-side conversions for character.source.
std::string postProcessingNote(int meshesWithoutNormals) {
  std::string note =
      "Assimp post-processing: polygons triangulated, meshes split by primitive type, UV v "
      "flipped to glTF's top-left origin";
  if (meshesWithoutNormals > 0) {
    note +=
        ", smooth normals generated for " + std::to_string(meshesWithoutNormals) + " meshes that had none";
  }
  return note + ".";
}

Status withFile(Status status, const std::string& path) {
  if (status.ok() || !status.error().file.empty()) return status;
  Error error = status.error();
  error.file = path;
  return error;
}

Result<Character> readScene(const std::string& path, const ImportOptions& options) {
  if (Status status = checkReadable(path); !status) return status.error();
  if (Status status = assimp_detail::precheckForAssimp(path); !status) return status.error();
  Assimp::Importer importer;
  importer.SetPropertyInteger(AI_CONFIG_PP_SBP_REMOVE, 0);
  // One node per FBX model: pivot helper nodes ($AssimpFbx$) folded into their model.
  importer.SetPropertyBool(AI_CONFIG_IMPORT_FBX_PRESERVE_PIVOTS, false);
  const aiScene* scene = importer.ReadFile(path, kReadFlags);
  if (scene == nullptr || scene->mRootNode == nullptr) return assimpFailure(path, importer.GetErrorString());
  int meshesWithoutNormals = 0;
  for (unsigned m = 0; m < scene->mNumMeshes; ++m) {
    const aiMesh* mesh = scene->mMeshes[m];
    if (mesh != nullptr && mesh->mNormals == nullptr && (mesh->mPrimitiveTypes & aiPrimitiveType_TRIANGLE)) {
      ++meshesWithoutNormals;
    }
  }
  if (meshesWithoutNormals > 0) {
    scene = importer.ApplyPostProcessing(kNormalFlags);
    if (scene == nullptr) return assimpFailure(path, importer.GetErrorString());
  }

  Character character;
  character.name = fs::path(path).stem().string();
  character.source.file = path;
  character.source.format = formatName(*scene, path);
  ImportContext context{*scene, path, fs::path(path).parent_path().string(), character, {}};

  if (Status status = assimp_detail::buildSkeleton(context); !status) return status.error();
  assimp_detail::buildMaterials(context);
  if (Status status = assimp_detail::buildMeshes(context); !status) return status.error();
  assimp_detail::buildClips(context);
  if (character.meshes.empty() && character.clips.empty()) {
    const bool hadMeshes = scene->mNumMeshes > 0;
    return makeError(hadMeshes ? ErrorCode::kUnsupported : ErrorCode::kParse,
                     hadMeshes ? "expected triangle meshes or animations, found only points and lines"
                               : "expected meshes or animations, found neither",
                     path);
  }
  character.source.conversions.push_back(postProcessingNote(meshesWithoutNormals));
  assimp_detail::alignRestPoseWithBindPose(context);
  if (Status status = assimp_detail::applyUnitsAndAxes(context, options); !status) return status.error();
  if (Status status = withFile(character.validate(), path); !status) return status.error();
  return character;
}

}  // namespace

Result<Character> loadWithAssimp(const std::string& path, const ImportOptions& options) {
  try {
    return readScene(path, options);
  } catch (const std::exception& exception) {
    return makeError(ErrorCode::kParse, std::string("expected a readable model, found: ") + exception.what(),
                     path);
  } catch (...) {
    return makeError(ErrorCode::kParse, "expected a readable model, found an unknown failure", path);
  }
}

}  // namespace rigforge
