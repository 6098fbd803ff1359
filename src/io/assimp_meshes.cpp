#include "assimp_meshes.hpp"

#include <assimp/scene.h>

#include <limits>
#include <map>

#include "assimp_primitive.hpp"
#include "assimp_skin.hpp"

namespace rigforge::assimp_detail {

namespace {

// The aiMeshes of one node that end up in one Mesh.
struct MeshGroup {
  std::vector<unsigned> meshes;  // indices into aiScene::mMeshes
  SkinBinding binding;           // empty for a rigid group
  bool skinned = false;
};

bool hasTriangles(const aiMesh& mesh) { return (mesh.mPrimitiveTypes & aiPrimitiveType_TRIANGLE) != 0; }

// Splits the triangle meshes of `node` into a rigid group and as few skinned groups as the bind matrices
// allow.
std::vector<MeshGroup> groupNodeMeshes(const ImportContext& context, const aiNode& node, int& droppedMeshes,
                                       InfluenceRepairs& repairs) {
  MeshGroup rigid;
  std::vector<MeshGroup> skinned;
  for (unsigned i = 0; i < node.mNumMeshes; ++i) {
    const unsigned index = node.mMeshes[i];
    if (index >= context.scene.mNumMeshes || context.scene.mMeshes[index] == nullptr) continue;
    const aiMesh& mesh = *context.scene.mMeshes[index];
    if (!hasTriangles(mesh) || mesh.mNumVertices == 0) {
      ++droppedMeshes;
      continue;
    }
    if (mesh.mNumBones == 0) {
      rigid.meshes.push_back(index);
      continue;
    }
    MeshGroup* target = nullptr;
    for (MeshGroup& group : skinned) {
      if (bonesAgree(context, mesh, group.binding)) {
        target = &group;
        break;
      }
    }
    if (target == nullptr) {
      skinned.emplace_back();
      target = &skinned.back();
      target->skinned = true;
    }
    target->meshes.push_back(index);
    addBones(context, mesh, target->binding, repairs);
  }
  std::vector<MeshGroup> groups;
  if (!rigid.meshes.empty()) groups.push_back(std::move(rigid));
  for (MeshGroup& group : skinned) groups.push_back(std::move(group));
  return groups;
}

std::string countText(int count, const char* what) { return std::to_string(count) + " " + what; }

void reportRepairs(ImportContext& context, int droppedMeshes, const GeometryRepairs& geometry,
                   const InfluenceRepairs& weights) {
  if (droppedMeshes > 0) {
    context.warn("dropped " + countText(droppedMeshes, "point or line meshes") +
                 ": only triangles are imported");
  }
  if (geometry.nonTriangleFaces > 0) {
    context.warn("dropped " + countText(geometry.nonTriangleFaces, "point or line faces") +
                 " inside triangle meshes");
  }
  if (geometry.invalidNormals > 0) {
    context.warn("replaced " + countText(geometry.invalidNormals, "zero or non-finite normals") + " by +Y");
  }
  if (geometry.invalidTangents > 0) {
    context.warn("replaced " + countText(geometry.invalidTangents, "degenerate tangents") +
                 " by a vector perpendicular to the normal");
  }
  if (geometry.invalidTexcoords > 0) {
    context.warn("set " + countText(geometry.invalidTexcoords, "non-finite texture coordinates") + " to 0");
  }
  if (geometry.clampedColors > 0) {
    context.warn("clamped " + countText(geometry.clampedColors, "vertex colours") + " to [0, 1]");
  }
  if (weights.droppedInfluenceVertices > 0) {
    context.warn("kept the " + std::to_string(kMaxInfluences) + " largest bone weights of " +
                 countText(weights.droppedInfluenceVertices, "vertices") +
                 " that had more, and renormalized");
  }
  if (weights.unnormalizedVertices > 0) {
    context.warn("normalized the bone weights of " + countText(weights.unnormalizedVertices, "vertices") +
                 " that did not sum to one");
  }
  if (weights.unweightedVertices > 0) {
    context.warn("bound " + countText(weights.unweightedVertices, "vertices") +
                 " that no bone weighs rigidly to their mesh node");
  }
  if (weights.missingBones > 0) {
    context.warn("ignored " + countText(weights.missingBones, "bones") +
                 " that name no node of the hierarchy");
  }
  if (weights.outOfRangeWeights > 0) {
    context.warn("ignored " + countText(weights.outOfRangeWeights, "bone weights") +
                 " naming vertices out of range");
  }
}

}  // namespace

Status buildMeshes(ImportContext& context) {
  Character& character = context.character;
  std::map<std::vector<unsigned>, int> sharedRigidMeshes;  // aiMesh indices of a rigid group → Mesh index
  GeometryRepairs geometry;
  InfluenceRepairs weights;
  int droppedMeshes = 0;

  for (int joint = 0; joint < static_cast<int>(context.nodes.nodeOfJoint.size()); ++joint) {
    const aiNode& node = *context.nodes.nodeOfJoint[joint];
    if (node.mNumMeshes == 0) continue;
    std::vector<MeshGroup> groups = groupNodeMeshes(context, node, droppedMeshes, weights);
    for (size_t g = 0; g < groups.size(); ++g) {
      MeshGroup& group = groups[g];
      MeshInstance instance;
      instance.skeleton = 0;
      instance.node = joint;
      if (!group.skinned) {
        const auto shared = sharedRigidMeshes.find(group.meshes);
        if (shared != sharedRigidMeshes.end()) {
          instance.mesh = shared->second;
          character.instances.push_back(instance);
          continue;
        }
      }
      Mesh mesh;
      const std::string& nodeName = character.skeletons[0].jointNames[joint];
      mesh.name = groups.size() == 1 ? nodeName : nodeName + "_" + std::to_string(g);
      for (unsigned index : group.meshes) {
        const aiMesh& source = *context.scene.mMeshes[index];
        Primitive primitive = convertPrimitive(source, geometry);
        if (group.skinned)
          primitive.influences = buildInfluences(context, source, joint, group.binding, weights);
        if (primitive.indices.empty()) continue;
        mesh.primitives.push_back(std::move(primitive));
      }
      if (mesh.primitives.empty()) continue;
      if (group.binding.joints.size() > std::numeric_limits<std::uint16_t>::max()) {
        return makeError(
            ErrorCode::kUnsupported,
            "expected at most 65535 bones per mesh, found " + std::to_string(group.binding.joints.size()),
            context.path, "node '" + nodeName + "'");
      }
      instance.mesh = static_cast<int>(character.meshes.size());
      character.meshes.push_back(std::move(mesh));
      if (group.skinned) {
        Skin skin;
        skin.name = character.meshes.back().name;
        skin.skeleton = 0;
        skin.joints = std::move(group.binding.joints);
        skin.inverseBindMatrices = std::move(group.binding.inverseBindMatrices);
        instance.skin = static_cast<int>(character.skins.size());
        character.skins.push_back(std::move(skin));
      } else {
        sharedRigidMeshes.emplace(group.meshes, instance.mesh);
      }
      character.instances.push_back(instance);
    }
  }
  reportRepairs(context, droppedMeshes, geometry, weights);
  return {};
}

}  // namespace rigforge::assimp_detail
