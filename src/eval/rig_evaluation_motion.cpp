#include "rig_evaluation_motion.hpp"

#include "rigforge/kinematics/forward_kinematics.hpp"
#include "rigforge/kinematics/skinning.hpp"

namespace rigforge {

namespace {

Quat rotationOfModelMatrix(const Mat4& matrix) { return Transform::fromMatrix(matrix).rotation.normalized(); }

}  // namespace

std::vector<Mat4> bindModelMatrices(const Character& character, int skeleton) {
  const Skeleton& bones = character.skeletons[static_cast<size_t>(skeleton)];
  std::vector<Mat4> model = computeModelMatrices(bones, Pose::rest(bones));
  for (const Skin& skin : character.skins) {
    if (skin.skeleton != skeleton) continue;
    for (size_t i = 0; i < skin.joints.size() && i < skin.inverseBindMatrices.size(); ++i) {
      const int joint = skin.joints[i];
      if (joint >= 0 && joint < bones.jointCount())
        model[static_cast<size_t>(joint)] = skin.inverseBindMatrices[i].inverse();
    }
  }
  return model;
}

RotationTransfer makeRotationTransfer(const Skeleton& reference, std::span<const Mat4> referenceBindModel,
                                      const Skeleton& target, std::vector<JointPairing> pairs,
                                      const Quat& referenceToTarget) {
  RotationTransfer transfer;
  transfer.reference = &reference;
  transfer.target = &target;
  for (const Mat4& m : referenceBindModel) transfer.referenceBind.push_back(rotationOfModelMatrix(m));
  for (const Mat4& m : computeModelMatrices(target, Pose::rest(target)))
    transfer.targetRest.push_back(rotationOfModelMatrix(m));
  transfer.pairs = std::move(pairs);
  transfer.referenceToTarget = referenceToTarget.normalized();
  return transfer;
}

Pose RotationTransfer::apply(const Pose& referencePose) const {
  const std::vector<Mat4> referenceModel = computeModelMatrices(*reference, referencePose);
  std::vector<int> pairOf(static_cast<size_t>(target->jointCount()), -1);
  for (const JointPairing& pair : pairs) pairOf[static_cast<size_t>(pair.evaluated)] = pair.reference;
  Pose pose = Pose::rest(*target);
  std::vector<Quat> world(static_cast<size_t>(target->jointCount()));
  for (int j = 0; j < target->jointCount(); ++j) {
    const size_t index = static_cast<size_t>(j);
    const int parent = target->parents[index];
    const Quat parentWorld = parent == kNoParent ? Quat::Identity() : world[static_cast<size_t>(parent)];
    const int r = pairOf[index];
    if (r < 0) {
      world[index] = (parentWorld * pose.local[index].rotation).normalized();
      continue;
    }
    const Quat delta = rotationOfModelMatrix(referenceModel[static_cast<size_t>(r)]) *
                       referenceBind[static_cast<size_t>(r)].conjugate();
    world[index] =
        (referenceToTarget * delta * referenceToTarget.conjugate() * targetRest[index]).normalized();
    pose.local[index].rotation = (parentWorld.conjugate() * world[index]).normalized();
  }
  return pose;
}

Pose rotationsOnly(const Skeleton& skeleton, const Pose& pose) {
  Pose out = pose;
  for (int j = 0; j < skeleton.jointCount() && j < out.jointCount(); ++j) {
    out.local[static_cast<size_t>(j)].translation = skeleton.restPose[static_cast<size_t>(j)].translation;
    out.local[static_cast<size_t>(j)].scale = skeleton.restPose[static_cast<size_t>(j)].scale;
  }
  return out;
}

Result<std::vector<Vec3>> posedCharacterPositions(const Character& character, int skeleton,
                                                  const Pose& pose) {
  std::vector<std::vector<Mat4>> model(character.skeletons.size());
  for (size_t s = 0; s < character.skeletons.size(); ++s) {
    const Skeleton& bones = character.skeletons[s];
    model[s] = computeModelMatrices(bones, static_cast<int>(s) == skeleton ? pose : Pose::rest(bones));
  }
  std::vector<Vec3> out;
  std::vector<bool> placed(character.meshes.size(), false);
  Primitive skinned;
  const auto addMesh = [&](int meshIndex, const Mat4& transform, const Skin* skin) -> Status {
    for (const Primitive& primitive : character.meshes[static_cast<size_t>(meshIndex)].primitives) {
      if (skin != nullptr && !primitive.influences.empty()) {
        std::vector<Mat4> skinMatrices(skin->joints.size());
        computeSkinMatrices(*skin, model[static_cast<size_t>(skin->skeleton)], skinMatrices);
        if (Status status = skinPrimitive(primitive, skinMatrices, skinned); !status) return status;
        out.insert(out.end(), skinned.positions.begin(), skinned.positions.end());
        continue;
      }
      for (const Vec3& p : primitive.positions) out.push_back((transform * p.homogeneous()).head<3>());
    }
    return {};
  };
  for (const MeshInstance& instance : character.instances) {
    if (instance.mesh < 0 || static_cast<size_t>(instance.mesh) >= character.meshes.size()) continue;
    placed[static_cast<size_t>(instance.mesh)] = true;
    const bool hasSkin = instance.skin >= 0 && static_cast<size_t>(instance.skin) < character.skins.size();
    Mat4 transform = Mat4::Identity();
    if (!hasSkin && instance.node >= 0 && instance.skeleton >= 0 &&
        static_cast<size_t>(instance.skeleton) < model.size() &&
        static_cast<size_t>(instance.node) < model[static_cast<size_t>(instance.skeleton)].size())
      transform = model[static_cast<size_t>(instance.skeleton)][static_cast<size_t>(instance.node)];
    const Skin* skin = hasSkin ? &character.skins[static_cast<size_t>(instance.skin)] : nullptr;
    if (Status status = addMesh(instance.mesh, transform, skin); !status) return status.error();
  }
  for (size_t m = 0; m < character.meshes.size(); ++m) {
    if (placed[m]) continue;
    if (Status status = addMesh(static_cast<int>(m), Mat4::Identity(), nullptr); !status)
      return status.error();
  }
  return out;
}

}  // namespace rigforge
