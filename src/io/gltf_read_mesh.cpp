// Turns glTF meshes into Meshes: attributes decoded and checked, strips and fans converted to triangle lists,
// skin influences merged into up to 8 per vertex and normalized.
#include <algorithm>
#include <cmath>

#include "gltf_accessors.hpp"
#include "gltf_read.hpp"
#include "gltf_tangents.hpp"

namespace rigforge::gltf {

namespace {

const char* modeName(int mode) {
  switch (mode) {
    case TINYGLTF_MODE_POINTS:
      return "POINTS";
    case TINYGLTF_MODE_LINE:
      return "LINES";
    case TINYGLTF_MODE_LINE_LOOP:
      return "LINE_LOOP";
    case TINYGLTF_MODE_LINE_STRIP:
      return "LINE_STRIP";
    default:
      return "an unknown mode";
  }
}

// Triangle list from the vertex order of a TRIANGLES, TRIANGLE_STRIP or TRIANGLE_FAN primitive, with glTF's
// winding rules for strips and fans.
std::vector<std::uint32_t> triangleList(const std::vector<std::uint32_t>& order, int mode) {
  if (mode == TINYGLTF_MODE_TRIANGLES) return order;
  std::vector<std::uint32_t> triangles;
  if (order.size() < 3) return triangles;
  triangles.reserve(3 * (order.size() - 2));
  for (size_t i = 0; i + 2 < order.size(); ++i) {
    if (mode == TINYGLTF_MODE_TRIANGLE_STRIP) {
      const bool odd = (i % 2) != 0;
      triangles.insert(triangles.end(), {order[i], order[i + (odd ? 2 : 1)], order[i + (odd ? 1 : 2)]});
    } else {
      triangles.insert(triangles.end(), {order[i + 1], order[i + 2], order[0]});
    }
  }
  return triangles;
}

Status countMismatch(const std::string& file, const std::string& where, size_t expected, size_t found) {
  return makeError(ErrorCode::kInvalidData,
                   "expected " + std::to_string(expected) + " elements (the POSITION count), found " +
                       std::to_string(found),
                   file, where);
}

template <typename Vector>
Status readAttribute(ReadContext& context, const tinygltf::Primitive& source, const std::string& where,
                     const char* name, std::initializer_list<int> types, size_t vertexCount,
                     std::vector<Vector>& out) {
  const auto it = source.attributes.find(name);
  if (it == source.attributes.end()) return {};
  const std::string usedAs = where + ".attributes." + name;
  Result<AccessorData<float>> data =
      readFloatAccessor(context.model, it->second, types, context.file, usedAs);
  if (!data) return data.error();
  if (data->count != vertexCount) return countMismatch(context.file, usedAs, vertexCount, data->count);
  out.resize(vertexCount);
  const int components = data->components;
  for (size_t v = 0; v < vertexCount; ++v) {
    Vector value = Vector::Zero();
    for (int c = 0; c < std::min<int>(components, static_cast<int>(Vector::RowsAtCompileTime)); ++c) {
      value[c] = data->element(v)[c];
    }
    out[v] = value;
  }
  return {};
}

// Unit normals and tangents with a ±1 handedness, as glTF requires; returns how many needed fixing.
int repairDirections(Primitive& primitive) {
  int repaired = 0;
  for (Vec3& normal : primitive.normals) {
    const float length = normal.norm();
    if (std::abs(length - 1.0f) > 1e-3f) ++repaired;
    normal = length > 1e-12f ? Vec3(normal / length) : Vec3::UnitZ();
  }
  for (Vec4& tangent : primitive.tangents) {
    const float length = tangent.head<3>().norm();
    const float sign = tangent.w() < 0.0f ? -1.0f : 1.0f;
    if (std::abs(length - 1.0f) > 1e-3f || tangent.w() != sign) ++repaired;
    tangent.head<3>() = length > 1e-12f ? Vec3(tangent.head<3>() / length) : Vec3::UnitX();
    tangent.w() = sign;
  }
  return repaired;
}

Status readInfluences(ReadContext& context, const tinygltf::Primitive& source, const std::string& where,
                      Primitive& primitive) {
  const size_t vertexCount = primitive.positions.size();
  const bool set0 = source.attributes.count("JOINTS_0") != 0 || source.attributes.count("WEIGHTS_0") != 0;
  if (!set0) return {};
  const bool set1 = source.attributes.count("JOINTS_1") != 0 || source.attributes.count("WEIGHTS_1") != 0;
  const int sets = set1 ? 2 : 1;
  VertexInfluences& influences = primitive.influences;
  influences.perVertex = 4 * sets;
  influences.joints.assign(vertexCount * static_cast<size_t>(influences.perVertex), 0);
  influences.weights.assign(vertexCount * static_cast<size_t>(influences.perVertex), 0.0f);
  for (int set = 0; set < sets; ++set) {
    const std::string jointsName = "JOINTS_" + std::to_string(set);
    const std::string weightsName = "WEIGHTS_" + std::to_string(set);
    const auto joints = source.attributes.find(jointsName);
    const auto weights = source.attributes.find(weightsName);
    if (joints == source.attributes.end() || weights == source.attributes.end()) {
      const bool missingJoints = joints == source.attributes.end();
      return makeError(ErrorCode::kInvalidData,
                       "expected " + (missingJoints ? jointsName : weightsName) + " alongside " +
                           (missingJoints ? weightsName : jointsName) + ", found none",
                       context.file, where + ".attributes");
    }
    const std::string jointsWhere = where + ".attributes." + jointsName;
    const std::string weightsWhere = where + ".attributes." + weightsName;
    Result<AccessorData<std::uint32_t>> jointData =
        readUintAccessor(context.model, joints->second, {TINYGLTF_TYPE_VEC4}, context.file, jointsWhere);
    if (!jointData) return jointData.error();
    if (jointData->count != vertexCount)
      return countMismatch(context.file, jointsWhere, vertexCount, jointData->count);
    Result<AccessorData<float>> weightData =
        readFloatAccessor(context.model, weights->second, {TINYGLTF_TYPE_VEC4}, context.file, weightsWhere);
    if (!weightData) return weightData.error();
    if (weightData->count != vertexCount) {
      return countMismatch(context.file, weightsWhere, vertexCount, weightData->count);
    }
    for (size_t v = 0; v < vertexCount; ++v) {
      for (int k = 0; k < 4; ++k) {
        const std::uint32_t joint = jointData->element(v)[k];
        const float weight = weightData->element(v)[k];
        if (joint > 0xFFFF) {
          return makeError(ErrorCode::kInvalidData,
                           "expected joint indices below 65536, found " + std::to_string(joint) +
                               " at vertex " + std::to_string(v),
                           context.file, jointsWhere);
        }
        if (weight < 0.0f) {
          return makeError(ErrorCode::kInvalidData,
                           "expected non-negative weights, found " + std::to_string(weight) + " at vertex " +
                               std::to_string(v),
                           context.file, weightsWhere);
        }
        const size_t slot = v * static_cast<size_t>(influences.perVertex) + static_cast<size_t>(4 * set + k);
        influences.joints[slot] = static_cast<std::uint16_t>(joint);
        influences.weights[slot] = weight;
      }
    }
  }
  int repaired = 0;
  float worst = 1.0f;
  for (size_t v = 0; v < vertexCount; ++v) {
    const size_t first = v * static_cast<size_t>(influences.perVertex);
    const float sum =
        normalizeInfluences(&influences.joints[first], &influences.weights[first], influences.perVertex);
    if (std::abs(sum - 1.0f) > 1e-3f) {
      if (repaired == 0 || std::abs(sum - 1.0f) > std::abs(worst - 1.0f)) worst = sum;
      ++repaired;
    }
  }
  if (repaired > 0) {
    context.warn(where + ": " + std::to_string(repaired) +
                 " vertex weight sum(s) differed from 1 by more than 1e-3 " +
                 "(furthest: " + std::to_string(worst) + "); weights were renormalized");
  }
  return {};
}

// Gives a primitive what its material needs and the file left out (glTF-Validator errors otherwise): a
// TEXCOORD_1 without TEXCOORD_0 becomes set 0, missing UV sets the textures read become zeros, and a tangent
// space is generated when an extension's normal texture needs one but the material has no normalTexture.
void repairForMaterial(ReadContext& context, const std::string& where, Primitive& primitive) {
  const size_t count = primitive.positions.size();
  if (primitive.texcoords0.empty() && !primitive.texcoords1.empty()) {
    context.warn(where + ": TEXCOORD_1 without TEXCOORD_0; used as TEXCOORD_0");
    primitive.texcoords0 = std::move(primitive.texcoords1);
    primitive.texcoords1.clear();
  }
  if (primitive.material < 0 || static_cast<size_t>(primitive.material) >= context.character.materials.size())
    return;
  const Material& material = context.character.materials[static_cast<size_t>(primitive.material)];
  int setsNeeded = 0;
  for (const TextureRef* ref :
       {&material.baseColorTexture, &material.metallicRoughnessTexture, &material.normalTexture,
        &material.occlusionTexture, &material.emissiveTexture}) {
    if (ref->present()) setsNeeded = std::max(setsNeeded, std::min(ref->texCoord, 1) + 1);
  }
  if (setsNeeded >= 1 && primitive.texcoords0.empty()) {
    context.warn(where + ": its material reads TEXCOORD_0, which the primitive lacks; filled with zeros");
    primitive.texcoords0.assign(count, Vec2::Zero());
  }
  if (setsNeeded >= 2 && primitive.texcoords1.empty()) {
    context.warn(where + ": its material reads TEXCOORD_1, which the primitive lacks; filled with zeros");
    primitive.texcoords1.assign(count, Vec2::Zero());
  }
  const bool extensionNormalMap = material.extensionsJson.find("NormalTexture\"") != std::string::npos;
  if (extensionNormalMap && !material.normalTexture.present() && primitive.tangents.empty() &&
      !primitive.normals.empty()) {
    context.warn(where +
                 ": its material needs a tangent space the file does not provide; tangents generated");
    generateTangents(primitive);
  }
}

Result<Primitive> readPrimitive(ReadContext& context, const tinygltf::Primitive& source,
                                const std::string& where) {
  const int mode = source.mode < 0 ? TINYGLTF_MODE_TRIANGLES : source.mode;
  if (mode != TINYGLTF_MODE_TRIANGLES && mode != TINYGLTF_MODE_TRIANGLE_STRIP &&
      mode != TINYGLTF_MODE_TRIANGLE_FAN) {
    return makeError(ErrorCode::kUnsupported,
                     "expected a triangle mode (4 TRIANGLES, 5 TRIANGLE_STRIP or 6 TRIANGLE_FAN), found " +
                         std::to_string(mode) + " (" + modeName(mode) + ")",
                     context.file, where + ".mode");
  }
  if (source.material >= 0 && static_cast<size_t>(source.material) >= context.model.materials.size()) {
    return makeError(ErrorCode::kInvalidData,
                     "expected a material index below " + std::to_string(context.model.materials.size()) +
                         ", found " + std::to_string(source.material),
                     context.file, where + ".material");
  }
  Primitive primitive;
  primitive.material = source.material;
  const auto position = source.attributes.find("POSITION");
  if (position == source.attributes.end()) {
    return makeError(ErrorCode::kInvalidData, "expected a POSITION attribute, found none", context.file,
                     where + ".attributes");
  }
  Result<AccessorData<float>> positions = readFloatAccessor(
      context.model, position->second, {TINYGLTF_TYPE_VEC3}, context.file, where + ".attributes.POSITION");
  if (!positions) return positions.error();
  const size_t vertexCount = positions->count;
  primitive.positions.resize(vertexCount);
  for (size_t v = 0; v < vertexCount; ++v)
    primitive.positions[v] = Eigen::Map<const Vec3>(positions->element(v));

  if (Status s = readAttribute(context, source, where, "NORMAL", {TINYGLTF_TYPE_VEC3}, vertexCount,
                               primitive.normals);
      !s) {
    return s.error();
  }
  if (Status s = readAttribute(context, source, where, "TANGENT", {TINYGLTF_TYPE_VEC4}, vertexCount,
                               primitive.tangents);
      !s) {
    return s.error();
  }
  if (Status s = readAttribute(context, source, where, "TEXCOORD_0", {TINYGLTF_TYPE_VEC2}, vertexCount,
                               primitive.texcoords0);
      !s) {
    return s.error();
  }
  if (Status s = readAttribute(context, source, where, "TEXCOORD_1", {TINYGLTF_TYPE_VEC2}, vertexCount,
                               primitive.texcoords1);
      !s) {
    return s.error();
  }
  if (Status s = readAttribute(context, source, where, "COLOR_0", {TINYGLTF_TYPE_VEC3, TINYGLTF_TYPE_VEC4},
                               vertexCount, primitive.colors0);
      !s) {
    return s.error();
  }
  if (const auto color = source.attributes.find("COLOR_0");
      color != source.attributes.end() &&
      context.model.accessors[static_cast<size_t>(color->second)].type == TINYGLTF_TYPE_VEC3) {
    for (Vec4& rgba : primitive.colors0) rgba.w() = 1.0f;
  }
  int clamped = 0;
  for (Vec4& rgba : primitive.colors0) {
    const Vec4 inRange = rgba.cwiseMax(0.0f).cwiseMin(1.0f);
    if (inRange != rgba) ++clamped;
    rgba = inRange;
  }
  if (clamped > 0)
    context.warn(where + ": " + std::to_string(clamped) + " vertex color(s) clamped to [0, 1]");
  if (const int repaired = repairDirections(primitive); repaired > 0) {
    context.warn(
        where + ": " + std::to_string(repaired) +
        " normal(s) or tangent(s) were not unit length (or had a tangent sign other than ±1); normalized");
  }
  if (Status s = readInfluences(context, source, where, primitive); !s) return s.error();
  for (const auto& [name, accessor] : source.attributes) {
    static const char* known[] = {"POSITION", "NORMAL",   "TANGENT",   "TEXCOORD_0", "TEXCOORD_1",
                                  "COLOR_0",  "JOINTS_0", "WEIGHTS_0", "JOINTS_1",   "WEIGHTS_1"};
    if (std::find(std::begin(known), std::end(known), name) == std::end(known)) {
      context.warn(where + ": dropped attribute " + name +
                   " (RigForge keeps POSITION, NORMAL, TANGENT, TEXCOORD_0/1, "
                   "COLOR_0 and JOINTS/WEIGHTS_0/1)");
    }
  }
  if (!source.targets.empty()) {
    context.warn(where + ": dropped " + std::to_string(source.targets.size()) + " morph target(s)");
  }

  std::vector<std::uint32_t> order;
  if (source.indices >= 0) {
    const std::string usedAs = where + ".indices";
    Result<AccessorData<std::uint32_t>> indices =
        readUintAccessor(context.model, source.indices, {TINYGLTF_TYPE_SCALAR}, context.file, usedAs);
    if (!indices) return indices.error();
    order = std::move(indices->values);
    for (size_t i = 0; i < order.size(); ++i) {
      if (order[i] >= vertexCount) {
        return makeError(ErrorCode::kInvalidData,
                         "expected vertex indices below " + std::to_string(vertexCount) +
                             " (the POSITION count), found " + std::to_string(order[i]) + " at index " +
                             std::to_string(i),
                         context.file, usedAs);
      }
    }
  } else {
    order.resize(vertexCount);
    for (size_t v = 0; v < vertexCount; ++v) order[v] = static_cast<std::uint32_t>(v);
  }
  primitive.indices = triangleList(order, mode);
  if (primitive.indices.size() % 3 != 0) {
    context.warn(where + ": expected a multiple of 3 triangle indices, found " +
                 std::to_string(primitive.indices.size()) + "; dropped the incomplete last triangle");
    primitive.indices.resize(primitive.indices.size() / 3 * 3);
  }
  repairForMaterial(context, where, primitive);
  return primitive;
}

}  // namespace

Status readMeshes(ReadContext& context) {
  const tinygltf::Model& model = context.model;
  for (size_t m = 0; m < model.meshes.size(); ++m) {
    Mesh mesh;
    mesh.name = model.meshes[m].name;
    for (size_t p = 0; p < model.meshes[m].primitives.size(); ++p) {
      const std::string where = jsonIndex("meshes", m) + "." + jsonIndex("primitives", p);
      Result<Primitive> primitive = readPrimitive(context, model.meshes[m].primitives[p], where);
      if (!primitive) return primitive.error();
      mesh.primitives.push_back(std::move(primitive.value()));
    }
    context.character.meshes.push_back(std::move(mesh));
  }
  return {};
}

}  // namespace rigforge::gltf
