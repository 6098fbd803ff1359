#include "rigforge/rig/weights_character.hpp"

#include <algorithm>
#include <cstring>
#include <map>
#include <set>
#include <string>
#include <tuple>

#include "rigforge/kinematics/forward_kinematics.hpp"
#include "rigforge/kinematics/rest_pose.hpp"
#include "rigforge/rig/weights.hpp"
#include "rigforge/rig/weights_skin.hpp"

namespace rigforge {

namespace {

// The meshes of one skeleton gathered into one model-space mesh, welded by exact position.
struct GatheredMesh {
  std::vector<int> instances;                   // instances weighted together
  std::vector<Vec3> positions;                  // welded, model space at the rest pose
  std::vector<std::uint32_t> indices;           // into positions
  std::vector<std::uint32_t> originalToWelded;  // per primitive vertex, in instance then primitive order
  int originalVertices = 0;
};

std::tuple<std::uint32_t, std::uint32_t, std::uint32_t> positionKey(const Vec3& p) {
  std::uint32_t bits[3];
  for (int axis = 0; axis < 3; ++axis) {
    const float value = p[axis] == 0.0f ? 0.0f : p[axis];  // −0 and +0 weld together
    std::memcpy(&bits[axis], &value, sizeof(float));
  }
  return {bits[0], bits[1], bits[2]};
}

// Moves a rigid primitive hanging from a joint into model space (positions, normals, tangents).
void bakeIntoModelSpace(Primitive& primitive, const Mat4& model) {
  const Mat3 linear = model.block<3, 3>(0, 0);
  const Mat3 normalMatrix = linear.inverse().transpose();
  for (Vec3& p : primitive.positions) p = linear * p + model.block<3, 1>(0, 3);
  for (Vec3& n : primitive.normals) {
    const Vec3 turned = normalMatrix * n;
    if (turned.norm() > 0.0f) n = turned.normalized();
  }
  for (Vec4& t : primitive.tangents) {
    const Vec3 turned = linear * t.head<3>();
    if (turned.norm() > 0.0f) t.head<3>() = turned.normalized();
  }
}

GatheredMesh gather(Character& character, const std::vector<int>& instances, const std::vector<Mat4>& model) {
  GatheredMesh gathered;
  gathered.instances = instances;
  std::map<std::tuple<std::uint32_t, std::uint32_t, std::uint32_t>, std::uint32_t> welded;
  for (int i : instances) {
    MeshInstance& instance = character.instances[i];
    const bool rigidOnJoint = instance.skin < 0 && instance.node >= 0;
    for (Primitive& primitive : character.meshes[instance.mesh].primitives) {
      if (rigidOnJoint) bakeIntoModelSpace(primitive, model[instance.node]);
      std::vector<std::uint32_t> local(primitive.positions.size());
      for (std::size_t v = 0; v < primitive.positions.size(); ++v) {
        const auto [it, inserted] = welded.emplace(positionKey(primitive.positions[v]),
                                                   static_cast<std::uint32_t>(gathered.positions.size()));
        if (inserted) gathered.positions.push_back(primitive.positions[v]);
        local[v] = it->second;
        gathered.originalToWelded.push_back(it->second);
      }
      for (std::uint32_t index : primitive.indices) gathered.indices.push_back(local[index]);
      gathered.originalVertices += primitive.vertexCount();
    }
    if (rigidOnJoint) instance.node = -1;
  }
  return gathered;
}

// The largest distance between a skin's bind-time joint positions and the rest pose's (metres).
float bindPoseDeparture(const Skin& skin, const std::vector<Mat4>& model, std::string& worstJoint,
                        const Skeleton& skeleton) {
  float worst = 0.0f;
  for (std::size_t i = 0; i < skin.joints.size(); ++i) {
    const Mat4 bind = skin.inverseBindMatrices[i].inverse();
    const float d = (bind.block<3, 1>(0, 3) - model[skin.joints[i]].block<3, 1>(0, 3)).norm();
    if (d > worst) {
      worst = d;
      worstJoint = skeleton.jointNames[skin.joints[i]];
    }
  }
  return worst;
}

void removeUnusedSkins(Character& character) {
  std::vector<int> newIndex(character.skins.size(), -1);
  std::vector<Skin> kept;
  for (const MeshInstance& instance : character.instances) {
    if (instance.skin >= 0 && newIndex[instance.skin] < 0) newIndex[instance.skin] = 0;
  }
  for (std::size_t s = 0; s < character.skins.size(); ++s) {
    if (newIndex[s] < 0) continue;
    newIndex[s] = static_cast<int>(kept.size());
    kept.push_back(std::move(character.skins[s]));
  }
  for (MeshInstance& instance : character.instances) {
    if (instance.skin >= 0) instance.skin = newIndex[instance.skin];
  }
  character.skins = std::move(kept);
}

Status weighSkeleton(Character& character, int s, const CharacterWeightsOptions& options,
                     CharacterWeightsReport& report) {
  const Skeleton& skeleton = character.skeletons[s];
  std::map<int, int> meshUses;
  for (const MeshInstance& instance : character.instances) ++meshUses[instance.mesh];
  std::vector<int> instances;
  std::set<int> deform;
  for (int i = 0; i < static_cast<int>(character.instances.size()); ++i) {
    const MeshInstance& instance = character.instances[i];
    if (instance.skeleton != s || character.meshes[instance.mesh].vertexCount() == 0) continue;
    if (meshUses[instance.mesh] > 1) {
      report.warnings.push_back("mesh '" + character.meshes[instance.mesh].name +
                                "' is placed more than once; it keeps its old skin");
      continue;
    }
    instances.push_back(i);
    if (instance.skin >= 0)
      deform.insert(character.skins[instance.skin].joints.begin(),
                    character.skins[instance.skin].joints.end());
  }
  if (instances.empty()) return {};
  const std::vector<Mat4> model = computeModelMatrices(skeleton, Pose::rest(skeleton));
  std::set<int> checkedSkins;
  for (int i : instances) {
    const int skin = character.instances[i].skin;
    if (skin < 0 || !checkedSkins.insert(skin).second) continue;
    std::string joint;
    const float departure = bindPoseDeparture(character.skins[skin], model, joint, skeleton);
    if (departure > 1e-3f) {
      report.warnings.push_back("skin '" + character.skins[skin].name +
                                "': its bind pose differs from the rest pose by " +
                                std::to_string(departure) + " m at joint '" + joint +
                                "'; the new weights use the rest pose (--joints bind uses the bind pose)");
    }
  }

  GatheredMesh gathered = gather(character, instances, model);
  WeightsOptions weightsOptions = options.weights;
  weightsOptions.joints.assign(deform.begin(), deform.end());
  if (weightsOptions.joints.empty()) {
    for (int joint = 0; joint < skeleton.jointCount(); ++joint) weightsOptions.joints.push_back(joint);
  }
  Result<SkinWeights> weights =
      computeSkinWeights({gathered.positions, gathered.indices}, skeleton, weightsOptions);
  if (!weights) return weights.error();
  Result<Skin> skin = makeRestPoseSkin(skeleton, s, weightsOptions.joints,
                                       skeleton.name.empty() ? "skin" : skeleton.name + "_skin");
  if (!skin) return skin.error();
  if (Status status = remapInfluencesToSkin(weights->influences, *skin); !status) return status;

  int newSkin = -1;
  std::size_t offset = 0;
  for (int i : instances) {
    Mesh& mesh = character.meshes[character.instances[i].mesh];
    std::vector<VertexInfluences> perPrimitive;
    for (const Primitive& primitive : mesh.primitives) {
      const std::span<const std::uint32_t> map(gathered.originalToWelded.data() + offset,
                                               primitive.positions.size());
      offset += primitive.positions.size();
      Result<VertexInfluences> transferred = transferInfluences(weights->influences, map);
      if (!transferred) return transferred.error();
      perPrimitive.push_back(std::move(*transferred));
    }
    character.instances[i].skin = newSkin;
    if (Status status = attachSkin(character, i, *skin, std::move(perPrimitive)); !status) return status;
    newSkin = character.instances[i].skin;
  }
  SkeletonWeightsReport entry;
  entry.skeleton = s;
  entry.meshes = static_cast<int>(instances.size());
  entry.vertices = static_cast<int>(gathered.positions.size());
  entry.originalVertices = gathered.originalVertices;
  entry.bones = static_cast<int>(skin->joints.size());
  entry.weights = std::move(weights->report);
  report.skeletons.push_back(std::move(entry));
  return {};
}

}  // namespace

Result<CharacterWeightsReport> recomputeCharacterWeights(Character& character,
                                                         const CharacterWeightsOptions& options) {
  if (Status status = character.validate(); !status) return status.error();
  Character work = character;
  if (options.jointSource == WeightsJointSource::kBind) {
    for (int s = 0; s < static_cast<int>(work.skins.size()); ++s) {
      if (Status status = restPoseFromInverseBindMatrices(work, s); !status) return status.error();
    }
  }
  CharacterWeightsReport report;
  CharacterWeightsOptions skeletonOptions = options;  // its weights' progress: one share per skeleton
  const float skeletons = static_cast<float>(work.skeletons.size());
  for (int s = 0; s < static_cast<int>(work.skeletons.size()); ++s) {
    skeletonOptions.weights.progress = progressRange(
        options.weights.progress, static_cast<float>(s) / skeletons, static_cast<float>(s + 1) / skeletons);
    if (Status status = weighSkeleton(work, s, skeletonOptions, report); !status) return status.error();
  }
  if (report.skeletons.empty()) {
    return makeError(ErrorCode::kUsage, "expected a skeleton with a mesh placed on it, found none",
                     character.source.file);
  }
  removeUnusedSkins(work);
  if (Status status = work.validate(); !status) return status.error();
  character = std::move(work);
  return report;
}

}  // namespace rigforge
