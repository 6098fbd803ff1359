#include "assimp_units.hpp"

#include <assimp/metadata.h>
#include <assimp/scene.h>

#include <cmath>
#include <cstdio>
#include <optional>

#include "rigforge/kinematics/character_transform.hpp"
#include "rigforge/kinematics/forward_kinematics.hpp"
#include "unit_detection.hpp"

namespace rigforge::assimp_detail {

namespace {

// A numeric scene metadata entry, whatever its stored type.
std::optional<double> metadataNumber(const aiScene& scene, const char* key) {
  const aiMetadata* metadata = scene.mMetaData;
  if (metadata == nullptr) return std::nullopt;
  const aiMetadataEntry* entry = nullptr;
  for (unsigned i = 0; i < metadata->mNumProperties && entry == nullptr; ++i) {
    if (metadata->mKeys[i] == aiString(key)) entry = &metadata->mValues[i];
  }
  if (entry == nullptr || entry->mData == nullptr) return std::nullopt;
  switch (entry->mType) {
    case AI_INT32:
      return *static_cast<const int32_t*>(entry->mData);
    case AI_UINT64:
      return static_cast<double>(*static_cast<const uint64_t*>(entry->mData));
    case AI_FLOAT:
      return *static_cast<const float*>(entry->mData);
    case AI_DOUBLE:
      return *static_cast<const double*>(entry->mData);
    default:
      return std::nullopt;
  }
}

std::string formatNumber(double value) {
  char text[32];
  std::snprintf(text, sizeof text, "%.6g", value);
  return text;
}

// What the file itself says about its unit and up axis, beyond what Assimp already applied.
struct FileStatement {
  std::optional<float> metresPerUnit;
  std::optional<UpAxis> up;
  std::string reason;  // sentence fragments, empty when the file states nothing
};

FileStatement readFileStatement(ImportContext& context) {
  FileStatement statement;
  const aiScene& scene = context.scene;
  if (context.character.source.format.find("Collada") != std::string::npos) {
    statement.metresPerUnit = 1.0f;
    statement.up = UpAxis::kY;
    statement.reason = "Assimp's Collada loader applied the file's <unit> and <up_axis> (metres, +Y up)";
    return statement;
  }
  if (const auto centimetres = metadataNumber(scene, "UnitScaleFactor"); centimetres && *centimetres > 0.0) {
    statement.metresPerUnit = static_cast<float>(*centimetres * 0.01);
    statement.reason = "the file's UnitScaleFactor " + formatNumber(*centimetres) + " cm per unit";
  }
  const auto axis = metadataNumber(scene, "UpAxis");
  const auto sign = metadataNumber(scene, "UpAxisSign");
  if (axis) {
    const bool negative = sign && *sign < 0.0;
    std::optional<UpAxis> up;
    if (*axis == 1.0 && !negative) up = UpAxis::kY;
    if (*axis == 2.0) up = negative ? UpAxis::kNegZ : UpAxis::kZ;
    if (*axis == 0.0 && !negative) up = UpAxis::kX;
    if (up) {
      statement.up = up;
      statement.reason +=
          std::string(statement.reason.empty() ? "" : " and ") + "the file's UpAxis " + toString(*up);
    } else {
      context.warn("the file's UpAxis " + formatNumber(*axis) + " with sign " +
                   formatNumber(sign.value_or(1.0)) + " is not supported; the up axis was detected instead");
    }
  }
  return statement;
}

// Model-space rest positions to measure: skinned joints (when they span some distance), else mesh vertices
// (rigid ones placed by their nodes), else all joints. Sets `joints`.
std::vector<Vec3> measurementPoints(const Character& character, bool& joints) {
  const Skeleton& skeleton = character.skeletons[0];
  const std::vector<Mat4> model = computeModelMatrices(skeleton, Pose::rest(skeleton));
  std::vector<Vec3> points;
  for (const Skin& skin : character.skins) {
    for (int joint : skin.joints) points.push_back(model[joint].topRightCorner<3, 1>());
  }
  joints = true;
  // A skin of one joint, or of joints all at one place, has no height: measure the vertices instead.
  const auto spread = [&] {
    for (const Vec3& p : points) {
      if ((p - points.front()).norm() > 0.0f) return true;
    }
    return false;
  };
  if (!points.empty() && spread()) return points;
  points.clear();
  joints = false;
  for (const MeshInstance& instance : character.instances) {
    // Skinned vertices are already in model space at the rest pose (see assimp_bind_pose.hpp).
    const Mat4 placement =
        instance.skin < 0 && instance.node >= 0 ? model[instance.node] : Mat4(Mat4::Identity());
    for (const Primitive& primitive : character.meshes[instance.mesh].primitives) {
      for (const Vec3& p : primitive.positions) points.push_back((placement * p.homogeneous()).head<3>());
    }
  }
  if (!points.empty()) return points;
  joints = true;
  for (const Mat4& m : model) points.push_back(m.topRightCorner<3, 1>());
  return points;
}

std::string replaceAll(std::string text, const std::string& from, const std::string& to) {
  for (size_t at = text.find(from); at != std::string::npos; at = text.find(from, at + to.size())) {
    text.replace(at, from.size(), to);
  }
  return text;
}

}  // namespace

Status applyUnitsAndAxes(ImportContext& context, const ImportOptions& options) {
  Character& character = context.character;
  const FileStatement statement = readFileStatement(context);
  ImportOptions effective = options;
  if (!effective.metresPerUnit) effective.metresPerUnit = statement.metresPerUnit;
  if (!effective.up) effective.up = statement.up;

  bool pointsAreJoints = true;
  const std::vector<Vec3> points = measurementPoints(character, pointsAreJoints);
  const UnitDetection detection = detectUnitsAndUp(points, pointsAreJoints, effective);
  character.source.detectedUnit = detection.unit;
  character.source.detectedUp = toString(detection.up);
  character.source.metresPerUnit = detection.metresPerUnit;
  std::string reason = "Detected: " + detection.reason;
  if (!statement.reason.empty()) {
    // The detection saw the file's statement as an override; say where it really came from.
    if (!options.metresPerUnit && !options.up)
      reason = replaceAll(reason, "set by the import options", "stated by the file");
    reason += " Stated by the file: " + statement.reason + ".";
  }
  character.source.conversions.push_back(reason);
  if (!options.convertToMetresYUp) {
    character.source.warnings.push_back("Lengths and axes kept as in the file (" + detection.unit + ", " +
                                        toString(detection.up) + " up) because conversion was turned off.");
    return {};
  }
  if (Status status = convertUnitsAndAxes(character, detection.metresPerUnit, detection.up); !status) {
    Error error = status.error();
    error.file = context.path;
    return error;
  }
  return {};
}

}  // namespace rigforge::assimp_detail
