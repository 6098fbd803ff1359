// Turns glTF nodes into skeleton 0, and skins and mesh nodes into Skins and MeshInstances.
#include <cmath>
#include <unordered_set>

#include "gltf_accessors.hpp"
#include "gltf_read.hpp"
#include "gltf_skeleton_skin.hpp"
#include "rigforge/core/coordinate_limit.hpp"

namespace rigforge::gltf {

namespace {

// Largest deviation of a decomposed matrix from its TRS below which it counts as shear-free (float noise).
constexpr float kShearTolerance = 1e-4f;

Result<std::vector<int>> parentsOf(const ReadContext& context) {
  const std::vector<tinygltf::Node>& nodes = context.model.nodes;
  std::vector<int> parents(nodes.size(), kNoParent);
  for (size_t n = 0; n < nodes.size(); ++n) {
    for (size_t k = 0; k < nodes[n].children.size(); ++k) {
      const int child = nodes[n].children[k];
      const std::string where = jsonIndex("nodes", n) + "." + jsonIndex("children", k);
      if (child < 0 || static_cast<size_t>(child) >= nodes.size()) {
        return makeError(ErrorCode::kInvalidData,
                         "expected a node index below " + std::to_string(nodes.size()) + ", found " +
                             std::to_string(child),
                         context.file, where);
      }
      if (static_cast<size_t>(child) == n || parents[static_cast<size_t>(child)] != kNoParent) {
        return makeError(
            ErrorCode::kInvalidData,
            "expected node " + std::to_string(child) + " to have one parent, found it also a child of node " +
                std::to_string(static_cast<size_t>(child) == n ? static_cast<int>(n)
                                                               : parents[static_cast<size_t>(child)]),
            context.file, where);
      }
      parents[static_cast<size_t>(child)] = static_cast<int>(n);
    }
  }
  // With one parent per node, a cycle is a chain of ancestors that never reaches a root.
  for (size_t n = 0; n < nodes.size(); ++n) {
    size_t steps = 0;
    for (int up = parents[n]; up != kNoParent; up = parents[static_cast<size_t>(up)]) {
      if (++steps > nodes.size()) {
        return makeError(ErrorCode::kInvalidData,
                         "expected a node hierarchy without cycles, found node " + std::to_string(n) +
                             " among its own ancestors",
                         context.file, jsonIndex("nodes", n) + ".children");
      }
    }
  }
  return parents;
}

Status readVector(const std::vector<double>& numbers, size_t expected, const std::string& file,
                  const std::string& where, float* out) {
  if (numbers.empty()) return {};
  if (numbers.size() != expected) {
    return makeError(
        ErrorCode::kInvalidData,
        "expected " + std::to_string(expected) + " numbers, found " + std::to_string(numbers.size()), file,
        where);
  }
  for (size_t i = 0; i < expected; ++i) {
    out[i] = static_cast<float>(numbers[i]);
    if (!std::isfinite(out[i]) || std::abs(out[i]) > kMaxCoordinate) {
      return makeError(ErrorCode::kInvalidData,
                       "expected finite numbers within ±1e15, found " + std::to_string(numbers[i]), file,
                       where);
    }
  }
  return {};
}

Result<Transform> restTransform(ReadContext& context, size_t n) {
  const tinygltf::Node& node = context.model.nodes[n];
  const std::string where = jsonIndex("nodes", n);
  if (!node.matrix.empty()) {
    Mat4 matrix;
    if (Status s = readVector(node.matrix, 16, context.file, where + ".matrix", matrix.data()); !s)
      return s.error();
    if (!matrix.row(3).isApprox(Eigen::RowVector4f(0, 0, 0, 1), 1e-6f)) {
      context.warn(
          where +
          ": expected an affine matrix (last row 0 0 0 1), found a projective one; used its affine part");
    }
    float shear = 0.0f;
    Transform transform = Transform::fromMatrix(matrix, &shear);
    const float size = std::max(1.0f, matrix.topLeftCorner<3, 3>().cwiseAbs().maxCoeff());
    if (shear > kShearTolerance * size) {
      context.warn(where + " ('" + node.name + "'): matrix has shear (deviation " + std::to_string(shear) +
                   ") that TRS cannot hold; decomposed into the nearest translation, rotation and scale");
    }
    return transform;
  }
  Transform transform;
  if (Status s =
          readVector(node.translation, 3, context.file, where + ".translation", transform.translation.data());
      !s) {
    return s.error();
  }
  if (Status s = readVector(node.scale, 3, context.file, where + ".scale", transform.scale.data()); !s)
    return s.error();
  float xyzw[4] = {0, 0, 0, 1};
  if (Status s = readVector(node.rotation, 4, context.file, where + ".rotation", xyzw); !s) return s.error();
  Quat rotation(xyzw[3], xyzw[0], xyzw[1], xyzw[2]);
  const float norm = rotation.norm();
  if (!(norm > 1e-6f)) {
    return makeError(ErrorCode::kInvalidData, "expected a unit quaternion, found one of length 0",
                     context.file, where + ".rotation");
  }
  if (std::abs(norm - 1.0f) > 1e-3f) {
    context.warn(where + ".rotation: expected a unit quaternion, found length " + std::to_string(norm) +
                 "; normalized");
  }
  transform.rotation = rotation.normalized();
  return transform;
}

// Node names made non-empty and unique, first come first served in node order.
std::vector<std::string> uniqueNames(ReadContext& context) {
  const std::vector<tinygltf::Node>& nodes = context.model.nodes;
  std::unordered_set<std::string> taken;
  for (const tinygltf::Node& node : nodes) taken.insert(node.name);
  std::unordered_set<std::string> used;
  std::vector<std::string> names(nodes.size());
  int unnamed = 0;
  for (size_t n = 0; n < nodes.size(); ++n) {
    std::string base = nodes[n].name;
    if (base.empty()) {
      base = "node_" + std::to_string(n);
      ++unnamed;
    } else if (used.count(base) == 0) {
      names[n] = base;
      used.insert(base);
      continue;
    }
    std::string candidate = base;
    for (int k = 1; used.count(candidate) != 0 || (candidate != nodes[n].name && taken.count(candidate) != 0);
         ++k) {
      candidate = base + "_" + std::to_string(k);
    }
    if (!nodes[n].name.empty()) {
      context.warn(jsonIndex("nodes", n) + ": duplicate node name '" + nodes[n].name + "' renamed to '" +
                   candidate + "'");
    }
    names[n] = candidate;
    used.insert(candidate);
  }
  if (unnamed > 0) {
    context.warn(std::to_string(unnamed) + " node(s) without a name were named node_<index>");
  }
  return names;
}

}  // namespace

Status readSkeleton(ReadContext& context) {
  const std::vector<tinygltf::Node>& nodes = context.model.nodes;
  if (nodes.empty()) return {};
  Result<std::vector<int>> parents = parentsOf(context);
  if (!parents) return parents.error();
  const std::vector<std::string> names = uniqueNames(context);

  Skeleton skeleton;
  const int scene = context.model.defaultScene >= 0 ? context.model.defaultScene : 0;
  if (static_cast<size_t>(scene) < context.model.scenes.size())
    skeleton.name = context.model.scenes[scene].name;
  context.nodeToJoint.assign(nodes.size(), -1);
  // Emits each node after its ancestors, otherwise in file order, so an already ordered file keeps its order.
  std::vector<size_t> chain;
  for (size_t n = 0; n < nodes.size(); ++n) {
    chain.clear();
    for (int up = static_cast<int>(n); up != kNoParent && context.nodeToJoint[static_cast<size_t>(up)] < 0;
         up = (*parents)[static_cast<size_t>(up)]) {
      chain.push_back(static_cast<size_t>(up));
    }
    for (auto it = chain.rbegin(); it != chain.rend(); ++it) {
      Result<Transform> rest = restTransform(context, *it);
      if (!rest) return rest.error();
      const int parentNode = (*parents)[*it];
      const int parentJoint =
          parentNode == kNoParent ? kNoParent : context.nodeToJoint[static_cast<size_t>(parentNode)];
      context.nodeToJoint[*it] = skeleton.addJoint(names[*it], parentJoint, *rest);
      context.jointToNode.push_back(static_cast<int>(*it));
    }
  }
  int cameras = 0;
  int morphWeights = 0;
  int lights = 0;
  for (const tinygltf::Node& node : nodes) {
    cameras += node.camera >= 0 ? 1 : 0;
    morphWeights += node.weights.empty() ? 0 : 1;
    lights += node.extensions.count("KHR_lights_punctual") != 0 ? 1 : 0;
  }
  if (cameras > 0 || !context.model.cameras.empty()) {
    context.warn("dropped " + std::to_string(context.model.cameras.size()) +
                 " camera(s): RigForge does not keep cameras (their nodes are kept as joints)");
  }
  if (lights > 0 || !context.model.lights.empty()) {
    context.warn(
        "dropped " + std::to_string(context.model.lights.size()) +
        " light(s) (KHR_lights_punctual): RigForge does not keep lights (their nodes are kept as joints)");
  }
  if (morphWeights > 0) {
    context.warn("dropped the morph target weights of " + std::to_string(morphWeights) + " node(s)");
  }
  context.character.skeletons.push_back(std::move(skeleton));
  return {};
}

Status readSkinsAndInstances(ReadContext& context) {
  const tinygltf::Model& model = context.model;
  Character& character = context.character;
  for (size_t s = 0; s < model.skins.size(); ++s) {
    const tinygltf::Skin& source = model.skins[s];
    const std::string where = jsonIndex("skins", s);
    Skin skin;
    skin.name = source.name;
    if (source.joints.empty()) {
      return makeError(ErrorCode::kInvalidData, "expected at least one joint, found none", context.file,
                       where + ".joints");
    }
    for (size_t k = 0; k < source.joints.size(); ++k) {
      const int node = source.joints[k];
      if (node < 0 || static_cast<size_t>(node) >= model.nodes.size()) {
        return makeError(ErrorCode::kInvalidData,
                         "expected a node index below " + std::to_string(model.nodes.size()) + ", found " +
                             std::to_string(node),
                         context.file, where + "." + jsonIndex("joints", k));
      }
      skin.joints.push_back(context.nodeToJoint[static_cast<size_t>(node)]);
    }
    if (source.inverseBindMatrices >= 0) {
      Result<AccessorData<float>> matrices =
          readFloatAccessor(model, source.inverseBindMatrices, {TINYGLTF_TYPE_MAT4}, context.file,
                            where + ".inverseBindMatrices");
      if (!matrices) return matrices.error();
      if (matrices->count < skin.joints.size()) {
        return makeError(ErrorCode::kInvalidData,
                         "expected " + std::to_string(skin.joints.size()) + " inverse bind matrices, found " +
                             std::to_string(matrices->count),
                         context.file, where + ".inverseBindMatrices");
      }
      for (size_t k = 0; k < skin.joints.size(); ++k) {
        skin.inverseBindMatrices.push_back(Eigen::Map<const Mat4>(matrices->element(k)));
      }
    } else {
      skin.inverseBindMatrices.assign(skin.joints.size(), Mat4::Identity());
    }
    character.skins.push_back(std::move(skin));
  }

  for (int node : context.jointToNode) {
    const tinygltf::Node& source = model.nodes[static_cast<size_t>(node)];
    const std::string where = jsonIndex("nodes", static_cast<size_t>(node));
    if (source.mesh < 0) continue;
    if (static_cast<size_t>(source.mesh) >= character.meshes.size()) {
      return makeError(ErrorCode::kInvalidData,
                       "expected a mesh index below " + std::to_string(character.meshes.size()) + ", found " +
                           std::to_string(source.mesh),
                       context.file, where + ".mesh");
    }
    if (source.skin >= 0 && static_cast<size_t>(source.skin) >= character.skins.size()) {
      return makeError(ErrorCode::kInvalidData,
                       "expected a skin index below " + std::to_string(character.skins.size()) + ", found " +
                           std::to_string(source.skin),
                       context.file, where + ".skin");
    }
    MeshInstance instance;
    instance.mesh = source.mesh;
    instance.skeleton = 0;
    instance.node = context.nodeToJoint[static_cast<size_t>(node)];
    instance.skin = source.skin;
    if (instance.skin >= 0) {
      const size_t jointCount = character.skins[static_cast<size_t>(instance.skin)].joints.size();
      const Mesh& mesh = character.meshes[static_cast<size_t>(instance.mesh)];
      for (size_t p = 0; p < mesh.primitives.size(); ++p) {
        const VertexInfluences& influences = mesh.primitives[p].influences;
        for (size_t i = 0; i < influences.weights.size(); ++i) {
          if (influences.weights[i] > 0.0f && influences.joints[i] >= jointCount) {
            const int set = static_cast<int>(i % static_cast<size_t>(influences.perVertex)) / 4;
            return makeError(ErrorCode::kInvalidData,
                             "expected joint indices below the " + std::to_string(jointCount) +
                                 " joints of " + jsonIndex("skins", static_cast<size_t>(instance.skin)) +
                                 ", found " + std::to_string(influences.joints[i]) + " at vertex " +
                                 std::to_string(i / static_cast<size_t>(influences.perVertex)),
                             context.file,
                             jsonIndex("meshes", static_cast<size_t>(instance.mesh)) + "." +
                                 jsonIndex("primitives", p) + ".attributes.JOINTS_" + std::to_string(set));
          }
        }
      }
    }
    character.instances.push_back(instance);
  }
  // The skins RigForge writes for a skeleton without a mesh belong to the skeleton: it reads back bare.
  if (hasOnlyBareSkeletonSkins(character)) character.skins.clear();
  return {};
}

}  // namespace rigforge::gltf
