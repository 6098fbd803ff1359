#include "assimp_bind_pose.hpp"

#include <algorithm>
#include <cmath>
#include <map>

#include "rigforge/kinematics/forward_kinematics.hpp"

namespace rigforge::assimp_detail {

namespace {

// Relative tolerance for two matrices (skin matrices, bind targets) to count as the same transform.
constexpr float kSameTransform = 1e-4f;

float scaleOf(const Mat4& a, const Mat4& b) {
  return std::max(1.0f, std::max(a.cwiseAbs().maxCoeff(), b.cwiseAbs().maxCoeff()));
}

bool same(const Mat4& a, const Mat4& b) {
  return (a - b).cwiseAbs().maxCoeff() <= kSameTransform * scaleOf(a, b);
}

bool invertible(const Mat4& m) {
  const float det = m.topLeftCorner<3, 3>().determinant();
  return std::isfinite(det) && std::abs(det) > 1e-12f;
}

// Applies the affine `change` to the vertex data of `primitive` (normals by the inverse transpose).
void transformPrimitive(Primitive& primitive, const Mat4& change) {
  const Mat3 linear = change.topLeftCorner<3, 3>();
  const Mat3 normalMatrix = linear.inverse().transpose();
  const float handedness = linear.determinant() < 0.0f ? -1.0f : 1.0f;
  for (Vec3& p : primitive.positions) p = (change * p.homogeneous()).head<3>();
  for (Vec3& n : primitive.normals) n = (normalMatrix * n).normalized();
  for (Vec4& t : primitive.tangents) {
    const Vec3 tangent = (linear * t.head<3>()).normalized();
    t = Vec4(tangent.x(), tangent.y(), tangent.z(), t.w() * handedness);
  }
}

// Adds to every clip, for joint `joint`, a one-key track holding `old` for each component it leaves empty.
int pinUnanimatedComponents(Character& character, int joint, const Transform& old) {
  int added = 0;
  for (AnimationClip& clip : character.clips) {
    const float start = clip.startTime();
    JointTracks& tracks = clip.tracksFor(joint);
    const auto pin = [&](auto& track, const auto& value) {
      if (!track.empty()) return;
      track.times = {start};
      track.values = {value};
      track.interpolation = Interpolation::kLinear;
      ++added;
    };
    pin(tracks.translation, old.translation);
    pin(tracks.rotation, old.rotation);
    pin(tracks.scale, old.scale);
  }
  return added;
}

// True when the rest-pose skin matrices model(joint)·IBM of `skin` all agree; `common` receives the first.
bool uniformSkin(const Skin& skin, const std::vector<Mat4>& model, Mat4& common) {
  common = model[skin.joints[0]] * skin.inverseBindMatrices[0];
  for (size_t i = 1; i < skin.joints.size(); ++i) {
    if (!same(model[skin.joints[i]] * skin.inverseBindMatrices[i], common)) return false;
  }
  return true;
}

// Sets the rest transforms of the joints of non-uniform skins to their bind pose node·IBM⁻¹ (Assimp's offset
// convention: mesh-node space to bone space) and pins what the clips do not animate. Returns the joints
// moved.
int restPoseFromBindPose(ImportContext& context, const std::vector<Mat4>& model) {
  Character& character = context.character;
  Skeleton& skeleton = character.skeletons[0];
  std::map<int, Mat4> bindTargets;  // joint → model matrix it must have at rest
  int conflicts = 0;
  int singular = 0;
  for (const MeshInstance& instance : character.instances) {
    if (instance.skin < 0 || instance.node < 0) continue;
    const Skin& skin = character.skins[instance.skin];
    Mat4 common;
    if (skin.joints.empty() || uniformSkin(skin, model, common)) continue;
    for (size_t i = 0; i < skin.joints.size(); ++i) {
      if (!invertible(skin.inverseBindMatrices[i])) {
        ++singular;
        continue;
      }
      const Mat4 target = model[instance.node] * skin.inverseBindMatrices[i].inverse();
      const auto [entry, inserted] = bindTargets.emplace(skin.joints[i], target);
      if (!inserted && !same(entry->second, target)) ++conflicts;
    }
  }
  if (conflicts > 0) {
    context.warn(
        std::to_string(conflicts) +
        " joints have different bind poses in different skins; the rest pose follows the first skin");
  }
  if (singular > 0) {
    context.warn(std::to_string(singular) +
                 " inverse bind matrices are singular; those joints keep their rest pose");
  }
  if (bindTargets.empty()) return 0;

  std::vector<Mat4> rebuilt(skeleton.jointCount());
  int moved = 0;
  int pinned = 0;
  for (int joint = 0; joint < skeleton.jointCount(); ++joint) {
    const int parent = skeleton.parents[joint];
    const Mat4 parentModel = parent == kNoParent ? Mat4::Identity() : rebuilt[parent];
    const auto target = bindTargets.find(joint);
    if (target == bindTargets.end() || !invertible(parentModel)) {
      rebuilt[joint] = parentModel * skeleton.restPose[joint].matrix();
      continue;
    }
    const Transform old = skeleton.restPose[joint];
    const Transform bind = Transform::fromMatrix(parentModel.inverse() * target->second);
    rebuilt[joint] = parentModel * bind.matrix();
    if (same(bind.matrix(), old.matrix())) continue;
    skeleton.restPose[joint] = bind;
    pinned += pinUnanimatedComponents(character, joint, old);
    ++moved;
  }
  if (moved > 0) {
    character.source.conversions.push_back(
        "Set the rest transforms of " + std::to_string(moved) +
        " joints to the skins' bind pose (from the inverse bind matrices); " + std::to_string(pinned) +
        " constant tracks keep the file's motion where clips left a component unanimated.");
  }
  return moved;
}

}  // namespace

void alignRestPoseWithBindPose(ImportContext& context) {
  Character& character = context.character;
  if (character.skins.empty()) return;
  Skeleton& skeleton = character.skeletons[0];
  const std::vector<Mat4> fileModel = computeModelMatrices(skeleton, Pose::rest(skeleton));
  const std::vector<Mat4> model = restPoseFromBindPose(context, fileModel) > 0
                                      ? computeModelMatrices(skeleton, Pose::rest(skeleton))
                                      : fileModel;
  int reexpressed = 0;
  int inconsistent = 0;
  for (const MeshInstance& instance : character.instances) {
    if (instance.skin < 0) continue;
    Skin& skin = character.skins[instance.skin];
    Mat4 common;
    if (skin.joints.empty()) continue;
    if (!uniformSkin(skin, model, common)) {
      ++inconsistent;
      continue;
    }
    if (same(common, Mat4::Identity()) || !invertible(common)) continue;
    const Mat4 undo = common.inverse();
    for (Primitive& primitive : character.meshes[instance.mesh].primitives)
      transformPrimitive(primitive, common);
    for (Mat4& inverseBind : skin.inverseBindMatrices) inverseBind = inverseBind * undo;
    ++reexpressed;
  }
  if (reexpressed > 0) {
    character.source.conversions.push_back(
        "Moved the vertices of " + std::to_string(reexpressed) +
        " skinned meshes into model space at the bind pose (the file's bone offsets start from the mesh "
        "node's space), so the rest-pose skin matrices are identities.");
  }
  if (inconsistent > 0) {
    context.warn(
        std::to_string(inconsistent) +
        " skins keep a rest pose that differs from their bind pose (joints shared by skins that disagree)");
  }
}

}  // namespace rigforge::assimp_detail
