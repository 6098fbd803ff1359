// saveGltf / gltfToText: build a tinygltf model (nodes from skeletons, meshes, skins and the skins of
// bare skeletons, animations, materials), serialize it to memory with tinygltf, then write the bytes
// atomically.
#include <algorithm>
#include <nlohmann/json.hpp>
#include <sstream>

#include "gltf_skeleton_skin.hpp"
#include "gltf_write.hpp"
#include "rigforge/document/atomic_file.hpp"
#include "rigforge/io/gltf.hpp"

namespace rigforge {

namespace {

using gltf::WriteContext;

// First glTF node index of each skeleton's joints (nodes are the joints of all skeletons, in order).
std::vector<int> nodeOffsets(const Character& character) {
  std::vector<int> offsets;
  int next = 0;
  for (const Skeleton& skeleton : character.skeletons) {
    offsets.push_back(next);
    next += skeleton.jointCount();
  }
  return offsets;
}

void writeNodes(WriteContext& context, const std::vector<int>& offsets, tinygltf::Scene& scene) {
  for (size_t s = 0; s < context.character.skeletons.size(); ++s) {
    const Skeleton& skeleton = context.character.skeletons[s];
    for (int joint = 0; joint < skeleton.jointCount(); ++joint) {
      tinygltf::Node node;
      node.name = skeleton.jointNames[static_cast<size_t>(joint)];
      const Transform& rest = skeleton.restPose[static_cast<size_t>(joint)];
      if (!rest.translation.isZero(0.0f))
        node.translation.assign(rest.translation.data(), rest.translation.data() + 3);
      const Quat rotation = rest.rotation.normalized();
      if (rotation.coeffs() != Quat::Identity().coeffs()) {
        node.rotation = {rotation.x(), rotation.y(), rotation.z(), rotation.w()};
      }
      if (rest.scale != Vec3::Ones()) node.scale.assign(rest.scale.data(), rest.scale.data() + 3);
      const int parent = skeleton.parents[static_cast<size_t>(joint)];
      if (parent == kNoParent) {
        scene.nodes.push_back(offsets[s] + joint);
      }
      context.model.nodes.push_back(std::move(node));
      if (parent != kNoParent)
        context.model.nodes[static_cast<size_t>(offsets[s] + parent)].children.push_back(offsets[s] + joint);
    }
  }
}

// Writes one primitive; false when it has nothing drawable (glTF forbids empty accessors).
bool writePrimitive(WriteContext& context, const Primitive& primitive, tinygltf::Primitive& out) {
  if (primitive.positions.empty() || primitive.indices.empty()) return false;
  gltf::BufferBuilder& buffer = context.buffer;
  const size_t count = primitive.positions.size();
  out.mode = TINYGLTF_MODE_TRIANGLES;
  out.material = primitive.material;
  out.attributes["POSITION"] = buffer.addFloats(primitive.positions.data()->data(), count, TINYGLTF_TYPE_VEC3,
                                                TINYGLTF_TARGET_ARRAY_BUFFER, true);
  if (!primitive.normals.empty()) {
    out.attributes["NORMAL"] = buffer.addFloats(primitive.normals.data()->data(), count, TINYGLTF_TYPE_VEC3,
                                                TINYGLTF_TARGET_ARRAY_BUFFER, false);
  }
  if (!primitive.tangents.empty()) {
    out.attributes["TANGENT"] = buffer.addFloats(primitive.tangents.data()->data(), count, TINYGLTF_TYPE_VEC4,
                                                 TINYGLTF_TARGET_ARRAY_BUFFER, false);
  }
  if (!primitive.texcoords0.empty()) {
    out.attributes["TEXCOORD_0"] = buffer.addFloats(primitive.texcoords0.data()->data(), count,
                                                    TINYGLTF_TYPE_VEC2, TINYGLTF_TARGET_ARRAY_BUFFER, false);
  }
  if (!primitive.texcoords1.empty()) {
    out.attributes["TEXCOORD_1"] = buffer.addFloats(primitive.texcoords1.data()->data(), count,
                                                    TINYGLTF_TYPE_VEC2, TINYGLTF_TARGET_ARRAY_BUFFER, false);
  }
  if (!primitive.colors0.empty()) {
    std::vector<Vec4> colors(primitive.colors0.size());
    for (size_t v = 0; v < colors.size(); ++v) colors[v] = primitive.colors0[v].cwiseMax(0.0f).cwiseMin(1.0f);
    out.attributes["COLOR_0"] = buffer.addFloats(colors.data()->data(), count, TINYGLTF_TYPE_VEC4,
                                                 TINYGLTF_TARGET_ARRAY_BUFFER, false);
  }
  const VertexInfluences& influences = primitive.influences;
  if (!influences.empty()) {
    const int sets = influences.perVertex / 4;
    for (int set = 0; set < sets; ++set) {
      std::vector<std::uint16_t> joints(count * 4);
      std::vector<float> weights(count * 4);
      for (size_t v = 0; v < count; ++v) {
        for (int k = 0; k < 4; ++k) {
          const size_t slot =
              v * static_cast<size_t>(influences.perVertex) + static_cast<size_t>(4 * set + k);
          const float weight = influences.weights[slot];
          joints[v * 4 + static_cast<size_t>(k)] = weight > 0.0f ? influences.joints[slot] : 0;
          weights[v * 4 + static_cast<size_t>(k)] = weight;
        }
      }
      out.attributes["JOINTS_" + std::to_string(set)] = buffer.addJoints(joints);
      out.attributes["WEIGHTS_" + std::to_string(set)] =
          buffer.addFloats(weights.data(), count, TINYGLTF_TYPE_VEC4, TINYGLTF_TARGET_ARRAY_BUFFER, false);
    }
  }
  out.indices = buffer.addIndices(primitive.indices, count);
  return true;
}

// Writes the meshes and returns the glTF index of each (-1 for a mesh with nothing drawable).
std::vector<int> writeMeshes(WriteContext& context) {
  std::vector<int> indices;
  for (const Mesh& mesh : context.character.meshes) {
    tinygltf::Mesh out;
    out.name = mesh.name;
    for (const Primitive& primitive : mesh.primitives) {
      tinygltf::Primitive written;
      if (writePrimitive(context, primitive, written)) out.primitives.push_back(std::move(written));
    }
    if (out.primitives.empty()) {
      indices.push_back(-1);
      continue;
    }
    context.model.meshes.push_back(std::move(out));
    indices.push_back(static_cast<int>(context.model.meshes.size()) - 1);
  }
  return indices;
}

int writeSkin(WriteContext& context, const std::vector<int>& offsets, const Skin& skin) {
  tinygltf::Skin out;
  out.name = skin.name;
  for (int joint : skin.joints) out.joints.push_back(offsets[static_cast<size_t>(skin.skeleton)] + joint);
  std::vector<float> matrices;
  matrices.reserve(16 * skin.inverseBindMatrices.size());
  for (const Mat4& matrix : skin.inverseBindMatrices) {
    // Inverse bind matrices are affine; glTF requires the bottom row to be exactly 0 0 0 1, which float
    // products (e.g. Assimp's FBX offsets) miss by an ulp.
    Mat4 affine = matrix;
    affine.row(3) << 0.0f, 0.0f, 0.0f, 1.0f;
    matrices.insert(matrices.end(), affine.data(), affine.data() + 16);
  }
  out.inverseBindMatrices = context.buffer.addFloats(matrices.data(), skin.inverseBindMatrices.size(),
                                                     TINYGLTF_TYPE_MAT4, 0, false);
  context.model.skins.push_back(std::move(out));
  return static_cast<int>(context.model.skins.size()) - 1;
}

// Writes the character's skins and returns the glTF index of each (-1 for a skin without joints), then the
// skins of bare skeletons, which no mesh uses: they make viewers import a skeleton alone as an armature.
std::vector<int> writeSkins(WriteContext& context, const std::vector<int>& offsets) {
  std::vector<int> indices;
  for (const Skin& skin : context.character.skins) {
    indices.push_back(skin.joints.empty() ? -1 : writeSkin(context, offsets, skin));
  }
  for (const Skin& skin : gltf::bareSkeletonSkins(context.character)) writeSkin(context, offsets, skin);
  return indices;
}

void writeInstances(WriteContext& context, const std::vector<int>& offsets, const std::vector<int>& meshes,
                    const std::vector<int>& skins, tinygltf::Scene& scene) {
  for (const MeshInstance& instance : context.character.instances) {
    const int mesh = meshes[static_cast<size_t>(instance.mesh)];
    if (mesh < 0) continue;
    int node = instance.node >= 0 ? offsets[static_cast<size_t>(instance.skeleton)] + instance.node : -1;
    if (node < 0 || context.model.nodes[static_cast<size_t>(node)].mesh >= 0) {
      // A node holds one mesh: further meshes (and meshes placed at the origin) get a node of their own.
      tinygltf::Node holder;
      holder.name = context.model.meshes[static_cast<size_t>(mesh)].name + "_instance_" +
                    std::to_string(context.model.nodes.size());
      context.model.nodes.push_back(std::move(holder));
      const int added = static_cast<int>(context.model.nodes.size()) - 1;
      if (node < 0) {
        scene.nodes.push_back(added);
      } else {
        context.model.nodes[static_cast<size_t>(node)].children.push_back(added);
      }
      node = added;
    }
    tinygltf::Node& target = context.model.nodes[static_cast<size_t>(node)];
    target.mesh = mesh;
    const bool skinned =
        std::all_of(context.character.meshes[static_cast<size_t>(instance.mesh)].primitives.begin(),
                    context.character.meshes[static_cast<size_t>(instance.mesh)].primitives.end(),
                    [](const Primitive& p) { return !p.influences.empty() || p.indices.empty(); });
    if (instance.skin >= 0 && skinned) target.skin = skins[static_cast<size_t>(instance.skin)];
  }
}

template <typename Value>
void writeTrack(WriteContext& context, const Track<Value>& track, float timeOffset, int node,
                const char* path, tinygltf::Animation& animation) {
  if (track.empty()) return;
  std::vector<float> times(track.times.size());
  for (size_t k = 0; k < times.size(); ++k) times[k] = track.times[k] - timeOffset;
  tinygltf::AnimationSampler sampler;
  sampler.interpolation = toString(track.interpolation);
  sampler.input = context.buffer.addFloats(times.data(), times.size(), TINYGLTF_TYPE_SCALAR, 0, true);
  if constexpr (std::is_same_v<Value, Quat>) {
    std::vector<float> values;
    values.reserve(4 * track.values.size());
    for (size_t v = 0; v < track.values.size(); ++v) {
      const bool isKeyValue = track.interpolation != Interpolation::kCubicSpline || v % 3 == 1;
      const Quat q = isKeyValue ? track.values[v].normalized() : track.values[v];
      values.insert(values.end(), {q.x(), q.y(), q.z(), q.w()});
    }
    sampler.output =
        context.buffer.addFloats(values.data(), track.values.size(), TINYGLTF_TYPE_VEC4, 0, false);
  } else {
    sampler.output = context.buffer.addFloats(track.values.data()->data(), track.values.size(),
                                              TINYGLTF_TYPE_VEC3, 0, false);
  }
  animation.samplers.push_back(std::move(sampler));
  tinygltf::AnimationChannel channel;
  channel.sampler = static_cast<int>(animation.samplers.size()) - 1;
  channel.target_node = node;
  channel.target_path = path;
  animation.channels.push_back(std::move(channel));
}

void writeAnimations(WriteContext& context, const std::vector<int>& offsets) {
  for (const AnimationClip& clip : context.character.clips) {
    tinygltf::Animation animation;
    animation.name = clip.name;
    // glTF key times are never negative: a clip starting before 0 is shifted to start at 0.
    const float timeOffset = std::min(clip.startTime(), 0.0f);
    for (const JointTracks& tracks : clip.tracks) {
      const int node = offsets[static_cast<size_t>(clip.skeleton)] + tracks.joint;
      writeTrack(context, tracks.translation, timeOffset, node, "translation", animation);
      writeTrack(context, tracks.rotation, timeOffset, node, "rotation", animation);
      writeTrack(context, tracks.scale, timeOffset, node, "scale", animation);
    }
    if (!animation.channels.empty()) context.model.animations.push_back(std::move(animation));
  }
}

void appendU32(std::string& out, std::uint32_t value) {
  out.append(reinterpret_cast<const char*>(&value), sizeof(value));
}

// GLB 2.0 container: 12-byte header, JSON chunk padded with spaces, BIN chunk padded with zeros.
std::string assembleGlb(std::string json, gltf::BufferBuilder& buffer) {
  json.resize((json.size() + 3) & ~size_t{3}, ' ');
  const size_t binaryLength = buffer.byteLength();  // already a multiple of 4
  const size_t total = 12 + 8 + json.size() + (binaryLength == 0 ? 0 : 8 + binaryLength);
  std::string out;
  out.reserve(total);
  out += "glTF";
  appendU32(out, 2);
  appendU32(out, static_cast<std::uint32_t>(total));
  appendU32(out, static_cast<std::uint32_t>(json.size()));
  out += "JSON";
  out += json;
  if (binaryLength > 0) {
    appendU32(out, static_cast<std::uint32_t>(binaryLength));
    out.append("BIN\0", 4);
    buffer.moveInto(out);
  }
  return out;
}

bool keepImageUri(const std::string*, const std::string*, const tinygltf::Image* image, bool,
                  std::string* outUri, void*) {
  *outUri = image->uri;
  return true;
}

}  // namespace

Result<std::string> gltfToText(const Character& character, const GltfWriteOptions& options) {
  if (Status status = character.validate(); !status) return status.error();
  try {
    tinygltf::Model model;
    model.asset.version = "2.0";
    model.asset.generator = "RigForge";
    gltf::BufferBuilder buffer(model);
    WriteContext context{character, model, buffer, options.binary, {}};
    tinygltf::Scene scene;
    if (!character.skeletons.empty()) scene.name = character.skeletons.front().name;
    const std::vector<int> offsets = nodeOffsets(character);
    writeNodes(context, offsets, scene);
    if (Status status = gltf::writeMaterials(context); !status) return status.error();
    const std::vector<int> meshes = writeMeshes(context);
    const std::vector<int> skins = writeSkins(context, offsets);
    writeInstances(context, offsets, meshes, skins, scene);
    writeAnimations(context, offsets);
    if (!scene.nodes.empty()) {
      model.scenes.push_back(std::move(scene));
      model.defaultScene = 0;
    }
    model.extensionsUsed.assign(context.extensionsUsed.begin(), context.extensionsUsed.end());

    // tinygltf serializes the JSON; the buffer and what tinygltf 2.7 leaves out (sampler names) are added
    // here, and the GLB container is assembled from the result and the buffer's blocks.
    tinygltf::TinyGLTF writer;
    writer.SetImageWriter(keepImageUri, nullptr);
    std::ostringstream stream;
    if (!writer.WriteGltfSceneToStream(&model, stream, false, false)) {
      return makeError(ErrorCode::kIo, "expected tinygltf to serialize the model, found a failure");
    }
    nlohmann::json document = nlohmann::json::parse(stream.str());
    for (size_t s = 0; s < character.samplers.size(); ++s) {
      if (!character.samplers[s].name.empty()) document["samplers"][s]["name"] = character.samplers[s].name;
    }
    if (buffer.byteLength() > 0) {
      nlohmann::json entry = {{"byteLength", buffer.byteLength()}};
      if (!options.binary)
        entry["uri"] = "data:application/octet-stream;base64," + gltf::base64(buffer.takeBytes());
      document["buffers"] = nlohmann::json::array({entry});
    }
    if (!options.binary) return document.dump(2);
    return assembleGlb(document.dump(), buffer);
  } catch (const std::exception& exception) {
    return makeError(ErrorCode::kIo,
                     std::string("expected tinygltf to serialize the model, found: ") + exception.what());
  }
}

Status saveGltf(const Character& character, const std::string& path, const GltfWriteOptions& options) {
  Result<std::string> bytes = gltfToText(character, options);
  if (!bytes) {
    Error error = bytes.error();
    error.file = path;
    return error;
  }
  return writeFileAtomically(path, bytes.value());
}

}  // namespace rigforge
