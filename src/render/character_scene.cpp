#include "rigforge/render/character_scene.hpp"

#include <algorithm>
#include <cmath>

#include "heat_map.hpp"
#include "rigforge/kinematics/clip_sampler.hpp"
#include "rigforge/kinematics/forward_kinematics.hpp"
#include "rigforge/kinematics/skinning.hpp"

namespace rigforge {

namespace {

// Linear RGBA (glTF material factors) to display values.
Vec4 toDisplay(const Vec4& linear) {
  const auto encode = [](float value) { return std::pow(std::clamp(value, 0.0f, 1.0f), 1.0f / 2.2f); };
  return Vec4(encode(linear.x()), encode(linear.y()), encode(linear.z()), 1.0f);
}

std::string jointList(const Character& character) {
  std::string list;
  int shown = 0;
  for (const Skeleton& skeleton : character.skeletons) {
    for (const std::string& name : skeleton.jointNames) {
      if (shown == 6) return list + ", …";
      list += (shown++ == 0 ? "" : ", ") + name;
    }
  }
  return list.empty() ? "none" : list;
}

// Per-vertex weight of joint `joint` of skeleton `skeletonIndex` in one primitive placed by `instance`.
std::vector<float> weightsOf(const Character& character, const MeshInstance& instance,
                             const Primitive& primitive, int skeletonIndex, int joint) {
  std::vector<float> field(primitive.positions.size(), 0.0f);
  if (instance.skeleton != skeletonIndex) return field;
  if (instance.skin >= 0 && !primitive.influences.empty()) {
    const Skin& skin = character.skins[instance.skin];
    if (skin.skeleton != skeletonIndex) return field;
    const int per = primitive.influences.perVertex;
    for (size_t v = 0; v < field.size(); ++v) {
      for (int k = 0; k < per; ++k) {
        const size_t slot = v * per + k;
        const int skinJoint = primitive.influences.joints[slot];
        if (skinJoint < static_cast<int>(skin.joints.size()) && skin.joints[skinJoint] == joint) {
          field[v] += primitive.influences.weights[slot];
        }
      }
    }
  } else if (instance.node == joint) {
    std::fill(field.begin(), field.end(), 1.0f);
  }
  return field;
}

// Per joint of skeleton `skeletonIndex`: 1 for a joint that no skin uses and that has no skinned ancestor (a
// helper above the deforming hierarchy); all 0 when no skin uses the skeleton.
std::vector<std::uint8_t> jointsAboveTheSkin(const Character& character, int skeletonIndex) {
  const Skeleton& skeleton = character.skeletons[skeletonIndex];
  std::vector<std::uint8_t> skinned(skeleton.jointCount(), 0);
  bool anySkin = false;
  for (const Skin& skin : character.skins) {
    if (skin.skeleton != skeletonIndex) continue;
    anySkin = true;
    for (int joint : skin.joints) skinned[joint] = 1;
  }
  std::vector<std::uint8_t> hidden(skeleton.jointCount(), 0);
  if (!anySkin) return hidden;
  std::vector<std::uint8_t> belowSkinned(skeleton.jointCount(), 0);
  for (int joint = 0; joint < skeleton.jointCount(); ++joint) {
    const int parent = skeleton.parents[joint];
    belowSkinned[joint] = skinned[joint] || (parent != kNoParent && belowSkinned[parent]);
    hidden[joint] = belowSkinned[joint] ? 0 : 1;
  }
  return hidden;
}

// Per material, its base-colour texture decoded (shared by the materials that use the same texture), or null
// for a material without one or whose image does not decode (it then shows its colour factor).
std::vector<std::shared_ptr<const RgbaImage>> decodeBaseColorTextures(const Character& character) {
  std::vector<std::shared_ptr<const RgbaImage>> byTexture(character.textures.size());
  std::vector<std::shared_ptr<const RgbaImage>> byMaterial(character.materials.size());
  for (size_t m = 0; m < character.materials.size(); ++m) {
    const TextureRef& ref = character.materials[m].baseColorTexture;
    if (!ref.present() || ref.texture >= static_cast<int>(character.textures.size())) continue;
    std::shared_ptr<const RgbaImage>& decoded = byTexture[static_cast<size_t>(ref.texture)];
    const int image = character.textures[static_cast<size_t>(ref.texture)].image;
    if (!decoded && image >= 0 && image < static_cast<int>(character.images.size())) {
      const Image& encoded = character.images[static_cast<size_t>(image)];
      if (Result<RgbaImage> pixels = decodeImage(encoded.bytes, encoded.name); pixels && !pixels->empty()) {
        decoded = std::make_shared<const RgbaImage>(std::move(*pixels));
      }
    }
    byMaterial[m] = decoded;
  }
  return byMaterial;
}

}  // namespace

Result<std::unique_ptr<CharacterPoser>> CharacterPoser::create(const Character& character,
                                                               const CharacterSceneOptions& options) {
  if (Status valid = character.validate(); !valid) {
    Error error = valid.error();
    if (error.file.empty()) error.file = character.source.file;
    return error;
  }
  if (options.clip < -1 || options.clip >= static_cast<int>(character.clips.size())) {
    return makeError(ErrorCode::kUsage,
                     "expected a clip index below " + std::to_string(character.clips.size()) + ", found " +
                         std::to_string(options.clip),
                     character.source.file);
  }
  std::unique_ptr<CharacterPoser> poser(new CharacterPoser);
  poser->character_ = &character;
  poser->options_ = options;
  std::vector<bool> placed(character.meshes.size(), false);
  for (const MeshInstance& instance : character.instances) placed[instance.mesh] = true;
  for (int mesh = 0; mesh < static_cast<int>(character.meshes.size()); ++mesh) {
    if (!placed[mesh]) poser->unplacedMeshes_.push_back(mesh);
  }
  for (int s = 0; s < static_cast<int>(character.skeletons.size()); ++s) {
    poser->hiddenJoints_.push_back(jointsAboveTheSkin(character, s));
  }
  poser->materialTextures_ = decodeBaseColorTextures(character);
  if (options.weightsJoint.empty()) return poser;

  int skeletonIndex = -1;
  int joint = -1;
  for (int s = 0; s < static_cast<int>(character.skeletons.size()) && joint < 0; ++s) {
    joint = character.skeletons[s].findJoint(options.weightsJoint);
    skeletonIndex = s;
  }
  if (joint < 0) {
    return makeError(ErrorCode::kUsage,
                     "expected a joint named \"" + options.weightsJoint +
                         "\", found none of that name (joints: " + jointList(character) + ")",
                     character.source.file, "--weights");
  }
  if (character.meshes.empty()) {
    return makeError(
        ErrorCode::kUsage,
        "expected a mesh to show the weights of \"" + options.weightsJoint + "\" on, found a bare skeleton",
        character.source.file, "--weights");
  }
  for (const MeshInstance& instance : character.instances) {
    std::vector<std::vector<float>>& perPrimitive = poser->weightField_.emplace_back();
    for (const Primitive& primitive : character.meshes[instance.mesh].primitives) {
      perPrimitive.push_back(weightsOf(character, instance, primitive, skeletonIndex, joint));
    }
  }
  for (int mesh : poser->unplacedMeshes_) {
    std::vector<std::vector<float>>& perPrimitive = poser->weightField_.emplace_back();
    for (const Primitive& primitive : character.meshes[mesh].primitives) {
      perPrimitive.emplace_back(primitive.positions.size(), 0.0f);
    }
  }
  return poser;
}

int CharacterPoser::meshCount() const {
  if (!options_.showMeshes) return 0;
  const Character& character = *character_;
  size_t count = 0;
  for (const MeshInstance& instance : character.instances)
    count += character.meshes[instance.mesh].primitives.size();
  for (int mesh : unplacedMeshes_) count += character.meshes[mesh].primitives.size();
  return static_cast<int>(count);
}

int CharacterPoser::skeletonCount() const {
  return options_.showSkeletons ? static_cast<int>(character_->skeletons.size()) : 0;
}

Scene CharacterPoser::pose(float timeSeconds) {
  Scene scene;
  scene.meshes.resize(static_cast<size_t>(meshCount()));
  scene.skeletons.resize(static_cast<size_t>(skeletonCount()));
  poseInto(timeSeconds, scene.meshes, scene.skeletons);
  return scene;
}

void CharacterPoser::poseInto(float timeSeconds, std::span<SceneMesh> meshes,
                              std::span<SceneSkeleton> skeletons) {
  const Character& character = *character_;
  model_.resize(character.skeletons.size());
  for (size_t s = 0; s < character.skeletons.size(); ++s) {
    const Skeleton& skeleton = character.skeletons[s];
    const bool animated =
        options_.clip >= 0 && character.clips[options_.clip].skeleton == static_cast<int>(s);
    const Pose pose =
        animated ? samplePose(skeleton, character.clips[options_.clip], timeSeconds) : Pose::rest(skeleton);
    model_[s] = computeModelMatrices(skeleton, pose);
  }

  for (size_t s = 0; s < skeletons.size() && s < character.skeletons.size(); ++s) {
    SceneSkeleton& drawn = skeletons[s];
    drawn.parents = character.skeletons[s].parents;
    drawn.hidden = hiddenJoints_[s];
    drawn.boneColor = options_.boneColor;
    drawn.thickness = options_.boneThickness > 0.0f ? options_.boneThickness
                      : character.meshes.empty()    ? 1.0f
                                                    : 0.4f;
    drawn.jointPositions.resize(model_[s].size());
    for (size_t j = 0; j < model_[s].size(); ++j)
      drawn.jointPositions[j] = model_[s][j].topRightCorner<3, 1>();
  }
  if (meshes.empty()) return;

  size_t slot = 0;
  const auto addPrimitive = [&](const Primitive& primitive, const MeshInstance* instance,
                                const std::vector<float>* weights) {
    SceneMesh& drawn = meshes[slot++];
    // A mesh this poser filled before keeps its triangles and colours: only the vertices move.
    const bool fresh = drawn.positions.size() != primitive.positions.size() ||
                       drawn.colors.size() != primitive.positions.size();
    drawn.positions.resize(primitive.positions.size());
    const bool hasNormals = primitive.normals.size() == primitive.positions.size();
    if (hasNormals) drawn.normals.resize(primitive.normals.size());
    bool skinned = false;
    if (instance != nullptr && instance->skin >= 0 && !primitive.influences.empty()) {
      const Skin& skin = character.skins[instance->skin];
      skinMatrices_.resize(skin.joints.size());
      computeSkinMatrices(skin, model_[skin.skeleton], skinMatrices_);
      SkinningJob job;
      job.influencesPerVertex = primitive.influences.perVertex;
      job.joints = primitive.influences.joints;
      job.weights = primitive.influences.weights;
      job.skinMatrices = skinMatrices_;
      job.inPositions = primitive.positions;
      job.outPositions = drawn.positions;
      if (hasNormals) {
        job.inNormals = primitive.normals;
        job.outNormals = drawn.normals;
      }
      if (job.validate()) {
        job.run();
        skinned = true;
      }
    }
    if (!skinned) {
      const bool hung = instance != nullptr && instance->node >= 0;
      const Mat4 placement = hung ? model_[instance->skeleton][instance->node] : Mat4::Identity();
      const Mat3 linear = placement.topLeftCorner<3, 3>();
      const Mat3 normalMatrix = linear.inverse().transpose();
      for (size_t v = 0; v < primitive.positions.size(); ++v) {
        drawn.positions[v] = linear * primitive.positions[v] + placement.topRightCorner<3, 1>();
        if (hasNormals) drawn.normals[v] = (normalMatrix * primitive.normals[v]).normalized();
      }
    }
    if (fresh) {
      drawn.indices.clear();
      if (primitive.indices.empty()) {
        for (std::uint32_t v = 0; v + 2 < drawn.positions.size(); ++v) drawn.indices.push_back(v);
        drawn.indices.resize(drawn.indices.size() - drawn.indices.size() % 3);
      } else {
        drawn.indices = primitive.indices;
      }
      drawn.colors.resize(drawn.positions.size());
      // A textured material's texture, unless the heat map replaces the colours.
      const std::shared_ptr<const RgbaImage>* texture =
          weights == nullptr && primitive.material >= 0 &&
                  primitive.material < static_cast<int>(materialTextures_.size()) &&
                  materialTextures_[static_cast<size_t>(primitive.material)]
              ? &materialTextures_[static_cast<size_t>(primitive.material)]
              : nullptr;
      const std::vector<Vec2>& uvs =
          texture != nullptr &&
                  character.materials[static_cast<size_t>(primitive.material)].baseColorTexture.texCoord == 1
              ? primitive.texcoords1
              : primitive.texcoords0;
      if (texture != nullptr && uvs.size() == primitive.positions.size()) {
        drawn.texcoords = uvs;
        drawn.baseColorTexture = *texture;
      } else {
        drawn.texcoords.clear();
        drawn.baseColorTexture.reset();
      }
      if (weights != nullptr) {
        for (size_t v = 0; v < drawn.colors.size(); ++v) drawn.colors[v] = heatColor((*weights)[v]);
      } else {
        const Vec4 base = primitive.material >= 0 ? character.materials[primitive.material].baseColorFactor
                                                  : Vec4(0.8f, 0.8f, 0.8f, 1.0f);
        std::fill(drawn.colors.begin(), drawn.colors.end(), toDisplay(base));
      }
    }
    if (!hasNormals) drawn.normals = computeVertexNormals(drawn.positions, drawn.indices);
  };

  const bool heat = !weightField_.empty();
  for (size_t i = 0; i < character.instances.size() && slot < meshes.size(); ++i) {
    const MeshInstance& instance = character.instances[i];
    const Mesh& mesh = character.meshes[instance.mesh];
    for (size_t p = 0; p < mesh.primitives.size() && slot < meshes.size(); ++p) {
      addPrimitive(mesh.primitives[p], &instance, heat ? &weightField_[i][p] : nullptr);
    }
  }
  for (size_t u = 0; u < unplacedMeshes_.size() && slot < meshes.size(); ++u) {
    const Mesh& mesh = character.meshes[unplacedMeshes_[u]];
    for (size_t p = 0; p < mesh.primitives.size() && slot < meshes.size(); ++p) {
      addPrimitive(mesh.primitives[p], nullptr,
                   heat ? &weightField_[character.instances.size() + u][p] : nullptr);
    }
  }
}

}  // namespace rigforge
