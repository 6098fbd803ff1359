#include "rigforge/kinematics/rest_pose.hpp"

#include <cmath>
#include <string>
#include <vector>

#include "rigforge/kinematics/forward_kinematics.hpp"
#include "rigforge/kinematics/skinning.hpp"

namespace rigforge {

namespace {

// Largest shear (see Transform::fromMatrix) accepted silently when a bind matrix is decomposed into TRS.
constexpr float kShearWarning = 1e-3f;

bool invertible(const Mat4& matrix) {
  const float determinant = matrix.topLeftCorner<3, 3>().determinant();
  return matrix.allFinite() && std::isfinite(determinant) && std::abs(determinant) > 1e-12f;
}

Error invalid(const std::string& where, const std::string& what) {
  return makeError(ErrorCode::kInvalidData, what, {}, where);
}

}  // namespace

Status restPoseFromInverseBindMatrices(Character& character, int skinIndex) {
  if (skinIndex < 0 || static_cast<size_t>(skinIndex) >= character.skins.size()) {
    return makeError(ErrorCode::kUsage, "expected a skin index below " +
                                            std::to_string(character.skins.size()) + ", found " +
                                            std::to_string(skinIndex));
  }
  const Skin& skin = character.skins[skinIndex];
  const std::string where = "skins[" + std::to_string(skinIndex) + "]";
  if (skin.skeleton < 0 || static_cast<size_t>(skin.skeleton) >= character.skeletons.size()) {
    return invalid(where, "expected a valid skeleton index, found " + std::to_string(skin.skeleton));
  }
  if (skin.inverseBindMatrices.size() != skin.joints.size()) {
    return invalid(where, "expected one inverse bind matrix per joint, found " +
                              std::to_string(skin.inverseBindMatrices.size()) + " for " +
                              std::to_string(skin.joints.size()) + " joints");
  }
  Skeleton& skeleton = character.skeletons[skin.skeleton];
  const int jointCount = skeleton.jointCount();
  std::vector<int> slot(static_cast<size_t>(jointCount), -1);
  for (size_t i = 0; i < skin.joints.size(); ++i) {
    const int joint = skin.joints[i];
    if (joint < 0 || joint >= jointCount) {
      return invalid(
          where + ".joints[" + std::to_string(i) + "]",
          "expected a joint index below " + std::to_string(jointCount) + ", found " + std::to_string(joint));
    }
    slot[joint] = static_cast<int>(i);
  }
  // Root down: a skinned joint's model matrix is its bind matrix; any other joint keeps its local rest.
  std::vector<Mat4> model(static_cast<size_t>(jointCount), Mat4::Identity());
  std::vector<Transform> rest = skeleton.restPose;
  std::vector<std::string> warnings;
  for (int joint = 0; joint < jointCount; ++joint) {
    const int parent = skeleton.parents[joint];
    const Mat4 parentModel = parent == kNoParent ? Mat4::Identity() : model[parent];
    if (slot[joint] < 0) {
      model[joint] = parentModel * rest[joint].matrix();
      continue;
    }
    const Mat4& inverseBind = skin.inverseBindMatrices[slot[joint]];
    const std::string place = where + ".inverseBindMatrices[" + std::to_string(slot[joint]) + "]";
    if (!invertible(inverseBind)) {
      return invalid(place, "expected an invertible inverse bind matrix for joint '" +
                                skeleton.jointNames[joint] + "', found a singular or non-finite one");
    }
    if (!invertible(parentModel)) {
      return invalid(place, "expected an invertible bind matrix for the parent of joint '" +
                                skeleton.jointNames[joint] + "', found a singular one");
    }
    model[joint] = inverseBind.inverse();
    float shear = 0.0f;
    rest[joint] = Transform::fromMatrix(parentModel.inverse() * model[joint], &shear);
    if (!isFinite(rest[joint])) {
      return invalid(place, "expected a finite local rest transform for joint '" +
                                skeleton.jointNames[joint] + "', found a non-finite one");
    }
    if (shear > kShearWarning) {
      warnings.push_back("Rest pose of joint '" + skeleton.jointNames[joint] +
                         "' from its inverse bind matrix has shear " + std::to_string(shear) +
                         ", which TRS cannot represent; the closest TRS was kept.");
    }
  }
  skeleton.restPose = std::move(rest);
  for (std::string& warning : warnings) character.source.warnings.push_back(std::move(warning));
  return {};
}

Status applyPoseAsRestPose(Character& character, int skeletonIndex, const Pose& pose) {
  if (skeletonIndex < 0 || static_cast<size_t>(skeletonIndex) >= character.skeletons.size()) {
    return makeError(ErrorCode::kUsage, "expected a skeleton index below " +
                                            std::to_string(character.skeletons.size()) + ", found " +
                                            std::to_string(skeletonIndex));
  }
  Skeleton& skeleton = character.skeletons[skeletonIndex];
  if (pose.jointCount() != skeleton.jointCount()) {
    return makeError(ErrorCode::kUsage, "expected a pose of " + std::to_string(skeleton.jointCount()) +
                                            " joints, found " + std::to_string(pose.jointCount()));
  }
  for (int joint = 0; joint < pose.jointCount(); ++joint) {
    if (!isFinite(pose.local[joint])) {
      return makeError(ErrorCode::kUsage, "expected a finite pose, found a non-finite transform at joint '" +
                                              skeleton.jointNames[joint] + "'");
    }
  }
  if (Status status = character.validate(); !status) return status;
  const std::vector<Mat4> posedModel = computeModelMatrices(skeleton, pose);

  // Everything that can fail is checked before the character changes.
  std::vector<std::vector<Mat4>> newInverseBind(character.skins.size());
  for (size_t s = 0; s < character.skins.size(); ++s) {
    const Skin& skin = character.skins[s];
    if (skin.skeleton != skeletonIndex) continue;
    for (size_t i = 0; i < skin.joints.size(); ++i) {
      const Mat4& model = posedModel[skin.joints[i]];
      if (!invertible(model)) {
        return invalid("skins[" + std::to_string(s) + "]", "expected an invertible posed matrix for joint '" +
                                                               skeleton.jointNames[skin.joints[i]] +
                                                               "', found a singular one (zero scale?)");
      }
      newInverseBind[s].push_back(model.inverse());
    }
  }

  // Bake each mesh skinned on this skeleton once, with the first skin that deforms it.
  struct Baked {
    Primitive* primitive;
    Primitive skinned;
  };
  std::vector<Baked> bakedPrimitives;
  std::vector<bool> baked(character.meshes.size(), false);
  std::vector<Mat4> skinMatrices;
  for (const MeshInstance& instance : character.instances) {
    if (instance.skin < 0 || baked[instance.mesh]) continue;
    const Skin& skin = character.skins[instance.skin];
    if (skin.skeleton != skeletonIndex) continue;
    baked[instance.mesh] = true;
    skinMatrices.resize(skin.joints.size());
    computeSkinMatrices(skin, posedModel, skinMatrices);
    for (Primitive& primitive : character.meshes[instance.mesh].primitives) {
      if (primitive.influences.empty()) continue;
      Baked entry{&primitive, {}};
      if (Status status = skinPrimitive(primitive, skinMatrices, entry.skinned); !status) return status;
      bakedPrimitives.push_back(std::move(entry));
    }
  }
  for (Baked& entry : bakedPrimitives) {
    entry.primitive->positions = std::move(entry.skinned.positions);
    entry.primitive->normals = std::move(entry.skinned.normals);
    entry.primitive->tangents = std::move(entry.skinned.tangents);
  }
  for (size_t s = 0; s < character.skins.size(); ++s) {
    if (character.skins[s].skeleton == skeletonIndex)
      character.skins[s].inverseBindMatrices = newInverseBind[s];
  }
  skeleton.restPose = pose.local;
  for (Transform& rest : skeleton.restPose) rest.rotation.normalize();
  return {};
}

}  // namespace rigforge
