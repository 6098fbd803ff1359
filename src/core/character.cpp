#include "rigforge/core/character.hpp"

#include <cmath>

#include "rigforge/core/coordinate_limit.hpp"

namespace rigforge {

int Character::findClip(const std::string& clipName) const {
  for (int clip = 0; clip < static_cast<int>(clips.size()); ++clip) {
    if (clips[clip].name == clipName) return clip;
  }
  return -1;
}

const AnimationClip* Character::firstClipOn(int skeleton) const {
  for (const AnimationClip& clip : clips) {
    if (clip.skeleton == skeleton) return &clip;
  }
  return nullptr;
}

namespace {

Error invalid(const std::string& where, const std::string& what) {
  return makeError(ErrorCode::kInvalidData, what, {}, where);
}

std::string indexText(const char* kind, size_t index) {
  return std::string(kind) + "[" + std::to_string(index) + "]";
}

bool inRange(int index, size_t size) { return index >= 0 && static_cast<size_t>(index) < size; }

Status validatePrimitive(const Primitive& primitive, const std::string& where, size_t materialCount,
                         size_t skinJointCount) {
  const size_t vertices = primitive.positions.size();
  const auto checkCount = [&](size_t count, const char* attribute) -> Status {
    if (count != 0 && count != vertices) {
      return invalid(where, std::string("expected ") + std::to_string(vertices) + " " + attribute +
                                ", found " + std::to_string(count));
    }
    return {};
  };
  if (Status s = checkCount(primitive.normals.size(), "normals"); !s) return s;
  if (Status s = checkCount(primitive.tangents.size(), "tangents"); !s) return s;
  if (Status s = checkCount(primitive.texcoords0.size(), "texcoords0"); !s) return s;
  if (Status s = checkCount(primitive.texcoords1.size(), "texcoords1"); !s) return s;
  if (Status s = checkCount(primitive.colors0.size(), "colors0"); !s) return s;
  for (size_t v = 0; v < vertices; ++v) {
    if (!primitive.positions[v].allFinite())
      return invalid(where, "expected finite positions, vertex " + std::to_string(v));
    if (primitive.positions[v].cwiseAbs().maxCoeff() > kMaxCoordinate)
      return invalid(where, "expected positions within ±1e15, vertex " + std::to_string(v));
  }
  if (primitive.indices.size() % 3 != 0) {
    return invalid(where, "expected a multiple of 3 triangle indices, found " +
                              std::to_string(primitive.indices.size()));
  }
  for (size_t i = 0; i < primitive.indices.size(); ++i) {
    if (primitive.indices[i] >= vertices) {
      return invalid(where, "expected vertex indices below " + std::to_string(vertices) + ", index " +
                                std::to_string(i) + " is " + std::to_string(primitive.indices[i]));
    }
  }
  if (primitive.material != -1 && !inRange(primitive.material, materialCount)) {
    return invalid(where, "expected a material index below " + std::to_string(materialCount));
  }
  const VertexInfluences& influences = primitive.influences;
  if (!influences.empty()) {
    if (influences.perVertex != 4 && influences.perVertex != 8) {
      return invalid(where,
                     "expected 4 or 8 influences per vertex, found " + std::to_string(influences.perVertex));
    }
    const size_t expected = vertices * static_cast<size_t>(influences.perVertex);
    if (influences.joints.size() != expected || influences.weights.size() != expected) {
      return invalid(where, "expected " + std::to_string(expected) + " joint influences");
    }
    for (size_t i = 0; i < expected; ++i) {
      if (influences.weights[i] > 0.0f && influences.joints[i] >= skinJointCount) {
        return invalid(where, "expected influence joints below the skin's " + std::to_string(skinJointCount) +
                                  " joints, vertex " + std::to_string(i / influences.perVertex));
      }
      if (!std::isfinite(influences.weights[i]) || influences.weights[i] < 0.0f) {
        return invalid(where, "expected finite non-negative weights, vertex " +
                                  std::to_string(i / influences.perVertex));
      }
    }
  }
  return {};
}

}  // namespace

Status Character::validate() const {
  for (size_t s = 0; s < skeletons.size(); ++s) {
    if (Status status = skeletons[s].validate(); !status) return status;
  }
  for (size_t i = 0; i < skins.size(); ++i) {
    const Skin& skin = skins[i];
    const std::string where = indexText("skins", i);
    if (!inRange(skin.skeleton, skeletons.size())) return invalid(where, "expected a valid skeleton index");
    if (skin.inverseBindMatrices.size() != skin.joints.size()) {
      return invalid(where, "expected one inverse bind matrix per joint");
    }
    for (int joint : skin.joints) {
      if (!inRange(joint, skeletons[skin.skeleton].parents.size()))
        return invalid(where, "expected valid joint indices");
    }
    for (const Mat4& matrix : skin.inverseBindMatrices) {
      if (!matrix.allFinite()) return invalid(where, "expected finite inverse bind matrices");
      if ((matrix.row(3) - Eigen::RowVector4f(0, 0, 0, 1)).cwiseAbs().maxCoeff() > 1e-4f) {
        return invalid(where, "expected affine inverse bind matrices (bottom row 0 0 0 1)");
      }
    }
  }
  for (size_t i = 0; i < instances.size(); ++i) {
    const MeshInstance& instance = instances[i];
    const std::string where = indexText("instances", i);
    if (!inRange(instance.mesh, meshes.size())) return invalid(where, "expected a valid mesh index");
    if (!inRange(instance.skeleton, skeletons.size()) && !(skeletons.empty() && instance.node == -1)) {
      return invalid(where, "expected a valid skeleton index");
    }
    if (instance.node != -1 && !inRange(instance.node, skeletons[instance.skeleton].parents.size())) {
      return invalid(where, "expected a valid node index");
    }
    if (instance.skin != -1 && !inRange(instance.skin, skins.size()))
      return invalid(where, "expected a valid skin index");
  }
  for (size_t m = 0; m < meshes.size(); ++m) {
    size_t skinJoints = 0;
    for (const MeshInstance& instance : instances) {
      if (instance.mesh == static_cast<int>(m) && instance.skin != -1) {
        skinJoints = std::max(skinJoints, skins[instance.skin].joints.size());
      }
    }
    for (size_t p = 0; p < meshes[m].primitives.size(); ++p) {
      const std::string where = indexText("meshes", m) + "." + indexText("primitives", p);
      if (Status s = validatePrimitive(meshes[m].primitives[p], where, materials.size(), skinJoints); !s)
        return s;
    }
  }
  for (size_t c = 0; c < clips.size(); ++c) {
    if (!inRange(clips[c].skeleton, skeletons.size())) {
      return invalid(indexText("clips", c), "expected a valid skeleton index");
    }
    if (Status s = clips[c].validate(skeletons[clips[c].skeleton].jointCount()); !s) return s;
  }
  for (size_t t = 0; t < textures.size(); ++t) {
    if (textures[t].image != -1 && !inRange(textures[t].image, images.size())) {
      return invalid(indexText("textures", t), "expected a valid image index");
    }
    if (textures[t].sampler != -1 && !inRange(textures[t].sampler, samplers.size())) {
      return invalid(indexText("textures", t), "expected a valid sampler index");
    }
  }
  for (size_t m = 0; m < materials.size(); ++m) {
    const Material& material = materials[m];
    for (const TextureRef* ref :
         {&material.baseColorTexture, &material.metallicRoughnessTexture, &material.normalTexture,
          &material.occlusionTexture, &material.emissiveTexture}) {
      if (ref->texture != -1 && !inRange(ref->texture, textures.size())) {
        return invalid(indexText("materials", m), "expected a valid texture index");
      }
    }
  }
  return {};
}

}  // namespace rigforge
