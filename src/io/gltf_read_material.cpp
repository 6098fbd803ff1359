// Turns glTF materials, textures, samplers and images into their Character counterparts. Images stay encoded;
// extensions and extras are kept as JSON text.
#include "gltf_accessors.hpp"
#include "gltf_json_value.hpp"
#include "gltf_read.hpp"

namespace rigforge::gltf {

namespace {

// The MIME type of encoded image bytes from their signature, or "" when unknown.
std::string sniffMimeType(const std::vector<std::uint8_t>& bytes) {
  const auto startsWith = [&](std::initializer_list<std::uint8_t> signature, size_t offset = 0) {
    if (bytes.size() < offset + signature.size()) return false;
    return std::equal(signature.begin(), signature.end(), bytes.begin() + static_cast<long>(offset));
  };
  if (startsWith({0x89, 'P', 'N', 'G'})) return "image/png";
  if (startsWith({0xFF, 0xD8, 0xFF})) return "image/jpeg";
  if (startsWith({0xAB, 'K', 'T', 'X', ' ', '2', '0'})) return "image/ktx2";
  if (startsWith({'R', 'I', 'F', 'F'}) && startsWith({'W', 'E', 'B', 'P'}, 8)) return "image/webp";
  if (startsWith({'G', 'I', 'F', '8'})) return "image/gif";
  if (startsWith({'B', 'M'})) return "image/bmp";
  return {};
}

template <typename Info>
Result<TextureRef> textureRef(const ReadContext& context, const Info& info, float scale,
                              const std::string& where) {
  TextureRef ref;
  if (info.index < 0) return ref;
  if (static_cast<size_t>(info.index) >= context.model.textures.size()) {
    return makeError(ErrorCode::kInvalidData,
                     "expected a texture index below " + std::to_string(context.model.textures.size()) +
                         ", found " + std::to_string(info.index),
                     context.file, where + ".index");
  }
  ref.texture = info.index;
  ref.texCoord = info.texCoord;
  ref.scale = scale;
  ref.extensionsJson = extensionsToJsonText(info.extensions);
  return ref;
}

Result<Material> readMaterial(const ReadContext& context, const tinygltf::Material& source,
                              const std::string& where) {
  Material material;
  material.name = source.name;
  const tinygltf::PbrMetallicRoughness& pbr = source.pbrMetallicRoughness;
  if (pbr.baseColorFactor.size() == 4) {
    material.baseColorFactor =
        Vec4(static_cast<float>(pbr.baseColorFactor[0]), static_cast<float>(pbr.baseColorFactor[1]),
             static_cast<float>(pbr.baseColorFactor[2]), static_cast<float>(pbr.baseColorFactor[3]));
  }
  if (source.emissiveFactor.size() == 3) {
    material.emissiveFactor =
        Vec3(static_cast<float>(source.emissiveFactor[0]), static_cast<float>(source.emissiveFactor[1]),
             static_cast<float>(source.emissiveFactor[2]));
  }
  material.metallicFactor = static_cast<float>(pbr.metallicFactor);
  material.roughnessFactor = static_cast<float>(pbr.roughnessFactor);
  material.alphaMode = source.alphaMode.empty() ? "OPAQUE" : source.alphaMode;
  material.alphaCutoff = static_cast<float>(source.alphaCutoff);
  material.doubleSided = source.doubleSided;
  if (!material.baseColorFactor.allFinite() || !material.emissiveFactor.allFinite() ||
      !std::isfinite(material.metallicFactor) || !std::isfinite(material.roughnessFactor) ||
      !std::isfinite(material.alphaCutoff)) {
    return makeError(ErrorCode::kInvalidData, "expected finite material factors", context.file, where);
  }
  struct Slot {
    TextureRef* ref;
    Result<TextureRef> value;
  };
  const std::string pbrWhere = where + ".pbrMetallicRoughness";
  Slot slots[] = {
      {&material.baseColorTexture,
       textureRef(context, pbr.baseColorTexture, 1.0f, pbrWhere + ".baseColorTexture")},
      {&material.metallicRoughnessTexture,
       textureRef(context, pbr.metallicRoughnessTexture, 1.0f, pbrWhere + ".metallicRoughnessTexture")},
      {&material.normalTexture,
       textureRef(context, source.normalTexture, static_cast<float>(source.normalTexture.scale),
                  where + ".normalTexture")},
      {&material.occlusionTexture,
       textureRef(context, source.occlusionTexture, static_cast<float>(source.occlusionTexture.strength),
                  where + ".occlusionTexture")},
      {&material.emissiveTexture,
       textureRef(context, source.emissiveTexture, 1.0f, where + ".emissiveTexture")},
  };
  for (Slot& slot : slots) {
    if (!slot.value) return slot.value.error();
    *slot.ref = std::move(slot.value.value());
  }
  material.extensionsJson = extensionsToJsonText(source.extensions);
  material.extrasJson = valueToJsonText(source.extras);
  return material;
}

}  // namespace

Status readMaterials(ReadContext& context) {
  const tinygltf::Model& model = context.model;
  Character& character = context.character;
  for (size_t m = 0; m < model.materials.size(); ++m) {
    Result<Material> material = readMaterial(context, model.materials[m], jsonIndex("materials", m));
    if (!material) return material.error();
    character.materials.push_back(std::move(material.value()));
  }
  for (size_t t = 0; t < model.textures.size(); ++t) {
    const tinygltf::Texture& source = model.textures[t];
    const std::string where = jsonIndex("textures", t);
    if (source.source >= 0 && static_cast<size_t>(source.source) >= model.images.size()) {
      return makeError(ErrorCode::kInvalidData,
                       "expected an image index below " + std::to_string(model.images.size()) + ", found " +
                           std::to_string(source.source),
                       context.file, where + ".source");
    }
    if (source.sampler >= 0 && static_cast<size_t>(source.sampler) >= model.samplers.size()) {
      return makeError(ErrorCode::kInvalidData,
                       "expected a sampler index below " + std::to_string(model.samplers.size()) +
                           ", found " + std::to_string(source.sampler),
                       context.file, where + ".sampler");
    }
    character.textures.push_back(Texture{source.name, source.source, source.sampler});
  }
  for (const tinygltf::Sampler& source : model.samplers) {
    character.samplers.push_back(
        Sampler{source.name, source.magFilter, source.minFilter, source.wrapS, source.wrapT});
  }
  for (size_t i = 0; i < model.images.size(); ++i) {
    const tinygltf::Image& source = model.images[i];
    const std::string where = jsonIndex("images", i);
    Image image;
    image.name = source.name;
    image.uri = source.uri.rfind("data:", 0) == 0 ? std::string() : source.uri;
    if (source.bufferView >= 0) {
      Result<std::vector<std::uint8_t>> bytes =
          readBufferViewBytes(model, source.bufferView, context.file, where + ".bufferView");
      if (!bytes) return bytes.error();
      image.bytes = std::move(bytes.value());
    } else {
      image.bytes.assign(source.image.begin(), source.image.end());
    }
    image.mimeType = source.mimeType.empty() ? sniffMimeType(image.bytes) : source.mimeType;
    if (image.bytes.empty()) {
      context.warn(where + ": image '" + source.uri +
                   "' could not be read; kept as an external reference only");
    }
    character.images.push_back(std::move(image));
  }
  return {};
}

}  // namespace rigforge::gltf
