#include "rigforge/rig/weights_skin.hpp"

#include <cmath>
#include <string>

#include "rigforge/kinematics/forward_kinematics.hpp"

namespace rigforge {

Result<Skin> makeRestPoseSkin(const Skeleton& skeleton, int skeletonIndex, std::span<const int> joints,
                              std::string name) {
  if (Status status = skeleton.validate(); !status) return status.error();
  const std::vector<Mat4> model = computeModelMatrices(skeleton, Pose::rest(skeleton));
  Skin skin;
  skin.name = std::move(name);
  skin.skeleton = skeletonIndex;
  std::vector<bool> seen(skeleton.jointCount(), false);
  for (std::size_t i = 0; i < joints.size(); ++i) {
    const int joint = joints[i];
    if (joint < 0 || joint >= skeleton.jointCount() || seen[joint]) {
      return makeError(ErrorCode::kUsage,
                       "skin joints[" + std::to_string(i) + "]: expected a distinct joint in [0, " +
                           std::to_string(skeleton.jointCount()) + "), found " + std::to_string(joint));
    }
    seen[joint] = true;
    const float determinant = model[joint].block<3, 3>(0, 0).determinant();
    if (!std::isfinite(determinant) || std::abs(determinant) < 1e-12f) {
      return makeError(ErrorCode::kInvalidData,
                       "joint '" + skeleton.jointNames[joint] +
                           "': expected an invertible rest matrix, found determinant " +
                           std::to_string(determinant));
    }
    Mat4 inverse = model[joint].inverse();
    inverse.row(3) << 0.0f, 0.0f, 0.0f, 1.0f;
    skin.joints.push_back(joint);
    skin.inverseBindMatrices.push_back(inverse);
  }
  return skin;
}

Status remapInfluencesToSkin(VertexInfluences& influences, const Skin& skin) {
  int largest = 0;
  for (int joint : skin.joints) largest = std::max(largest, joint);
  std::vector<int> slot(largest + 1, -1);
  for (std::size_t i = 0; i < skin.joints.size(); ++i) slot[skin.joints[i]] = static_cast<int>(i);
  std::vector<std::uint16_t> joints = influences.joints;
  for (std::size_t i = 0; i < joints.size(); ++i) {
    if (influences.weights[i] == 0.0f) {
      joints[i] = 0;
      continue;
    }
    const int joint = joints[i];
    if (joint > largest || slot[joint] < 0) {
      return makeError(ErrorCode::kInvalidData, "influence " + std::to_string(i) +
                                                    ": expected a joint of skin '" + skin.name +
                                                    "', found skeleton joint " + std::to_string(joint));
    }
    joints[i] = static_cast<std::uint16_t>(slot[joint]);
  }
  influences.joints = std::move(joints);
  return {};
}

Result<VertexInfluences> transferInfluences(const VertexInfluences& welded,
                                            std::span<const std::uint32_t> originalToWelded) {
  VertexInfluences out;
  out.perVertex = welded.perVertex;
  const int n = welded.perVertex;
  out.joints.resize(originalToWelded.size() * n);
  out.weights.resize(originalToWelded.size() * n);
  for (std::size_t i = 0; i < originalToWelded.size(); ++i) {
    const std::uint32_t source = originalToWelded[i];
    if (source >= static_cast<std::uint32_t>(welded.vertexCount())) {
      return makeError(ErrorCode::kInvalidData,
                       "original vertex " + std::to_string(i) + ": expected a welded vertex below " +
                           std::to_string(welded.vertexCount()) + ", found " + std::to_string(source));
    }
    std::copy_n(welded.joints.begin() + static_cast<std::size_t>(source) * n, n, out.joints.begin() + i * n);
    std::copy_n(welded.weights.begin() + static_cast<std::size_t>(source) * n, n,
                out.weights.begin() + i * n);
  }
  return out;
}

Status attachSkin(Character& character, int instance, Skin skin, std::vector<VertexInfluences> perPrimitive) {
  if (instance < 0 || instance >= static_cast<int>(character.instances.size())) {
    return makeError(ErrorCode::kUsage, "expected a mesh instance below " +
                                            std::to_string(character.instances.size()) + ", found " +
                                            std::to_string(instance));
  }
  MeshInstance& placed = character.instances[instance];
  if (placed.mesh < 0 || placed.mesh >= static_cast<int>(character.meshes.size())) {
    return makeError(ErrorCode::kInvalidData, "instances[" + std::to_string(instance) +
                                                  "].mesh: expected a mesh index, found " +
                                                  std::to_string(placed.mesh));
  }
  Mesh& mesh = character.meshes[placed.mesh];
  if (perPrimitive.size() != mesh.primitives.size()) {
    return makeError(ErrorCode::kInvalidData, "mesh '" + mesh.name + "': expected influences for " +
                                                  std::to_string(mesh.primitives.size()) +
                                                  " primitives, found " +
                                                  std::to_string(perPrimitive.size()));
  }
  if (skin.joints.size() != skin.inverseBindMatrices.size()) {
    return makeError(ErrorCode::kInvalidData, "skin '" + skin.name +
                                                  "': expected one inverse bind matrix per joint, found " +
                                                  std::to_string(skin.inverseBindMatrices.size()) + " for " +
                                                  std::to_string(skin.joints.size()));
  }
  for (std::size_t p = 0; p < perPrimitive.size(); ++p) {
    const VertexInfluences& influences = perPrimitive[p];
    const std::string where = "mesh '" + mesh.name + "' primitive " + std::to_string(p);
    if (influences.vertexCount() != mesh.primitives[p].vertexCount() ||
        (influences.perVertex != 4 && influences.perVertex != 8)) {
      return makeError(ErrorCode::kInvalidData, where + ": expected 4 or 8 influences for each of " +
                                                    std::to_string(mesh.primitives[p].vertexCount()) +
                                                    " vertices, found " +
                                                    std::to_string(influences.weights.size()) + " weights");
    }
    for (std::uint16_t joint : influences.joints) {
      if (joint >= skin.joints.size()) {
        return makeError(ErrorCode::kInvalidData, where + ": expected joints below " +
                                                      std::to_string(skin.joints.size()) + ", found " +
                                                      std::to_string(joint));
      }
    }
  }
  if (placed.skin >= 0 && placed.skin < static_cast<int>(character.skins.size())) {
    character.skins[placed.skin] = std::move(skin);
  } else {
    character.skins.push_back(std::move(skin));
    placed.skin = static_cast<int>(character.skins.size()) - 1;
  }
  for (std::size_t p = 0; p < perPrimitive.size(); ++p)
    mesh.primitives[p].influences = std::move(perPrimitive[p]);
  return {};
}

}  // namespace rigforge
