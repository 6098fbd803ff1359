// Exports materials, textures, samplers and encoded images; kept extension JSON goes back into the file and
// its extension names into extensionsUsed.
#include "gltf_json_value.hpp"
#include "gltf_write.hpp"
#include "image_png.hpp"

namespace rigforge::gltf {

namespace {

Status extensionsFrom(WriteContext& context, const std::string& json, const std::string& where,
                      tinygltf::ExtensionMap& extensions) {
  if (!jsonTextToExtensions(json, extensions)) {
    return makeError(ErrorCode::kInvalidData, "expected a JSON object of extensions, found '" + json + "'",
                     {}, where);
  }
  for (const auto& [name, value] : extensions) context.extensionsUsed.insert(name);
  return {};
}

template <typename Info>
Status textureInfo(WriteContext& context, const TextureRef& ref, const std::string& where, Info& info) {
  if (!ref.present()) return {};
  info.index = ref.texture;
  info.texCoord = ref.texCoord;
  return extensionsFrom(context, ref.extensionsJson, where, info.extensions);
}

Status writeMaterial(WriteContext& context, const Material& material, const std::string& where,
                     tinygltf::Material& out) {
  out.name = material.name;
  tinygltf::PbrMetallicRoughness& pbr = out.pbrMetallicRoughness;
  pbr.baseColorFactor.assign(material.baseColorFactor.data(), material.baseColorFactor.data() + 4);
  pbr.metallicFactor = material.metallicFactor;
  pbr.roughnessFactor = material.roughnessFactor;
  out.emissiveFactor.assign(material.emissiveFactor.data(), material.emissiveFactor.data() + 3);
  out.alphaMode = material.alphaMode;
  out.alphaCutoff = material.alphaCutoff;
  out.doubleSided = material.doubleSided;
  if (Status s = textureInfo(context, material.baseColorTexture, where, pbr.baseColorTexture); !s) return s;
  if (Status s = textureInfo(context, material.metallicRoughnessTexture, where, pbr.metallicRoughnessTexture);
      !s) {
    return s;
  }
  if (Status s = textureInfo(context, material.normalTexture, where, out.normalTexture); !s) return s;
  out.normalTexture.scale = material.normalTexture.scale;
  if (Status s = textureInfo(context, material.occlusionTexture, where, out.occlusionTexture); !s) return s;
  out.occlusionTexture.strength = material.occlusionTexture.scale;
  if (Status s = textureInfo(context, material.emissiveTexture, where, out.emissiveTexture); !s) return s;
  if (Status s = extensionsFrom(context, material.extensionsJson, where + ".extensions", out.extensions); !s)
    return s;
  if (!jsonTextToValue(material.extrasJson, out.extras)) {
    return makeError(ErrorCode::kInvalidData, "expected JSON extras, found '" + material.extrasJson + "'", {},
                     where + ".extras");
  }
  return {};
}

}  // namespace

std::string base64(const std::vector<std::uint8_t>& bytes) {
  static const char* alphabet = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string text;
  text.reserve((bytes.size() + 2) / 3 * 4);
  for (size_t i = 0; i < bytes.size(); i += 3) {
    const std::uint32_t a = bytes[i];
    const std::uint32_t b = i + 1 < bytes.size() ? bytes[i + 1] : 0;
    const std::uint32_t c = i + 2 < bytes.size() ? bytes[i + 2] : 0;
    const std::uint32_t triple = (a << 16) | (b << 8) | c;
    text += alphabet[(triple >> 18) & 63];
    text += alphabet[(triple >> 12) & 63];
    text += i + 1 < bytes.size() ? alphabet[(triple >> 6) & 63] : '=';
    text += i + 2 < bytes.size() ? alphabet[triple & 63] : '=';
  }
  return text;
}

Status writeMaterials(WriteContext& context) {
  const Character& character = context.character;
  for (size_t m = 0; m < character.materials.size(); ++m) {
    tinygltf::Material material;
    if (Status s =
            writeMaterial(context, character.materials[m], "materials[" + std::to_string(m) + "]", material);
        !s) {
      return s;
    }
    context.model.materials.push_back(std::move(material));
  }
  for (const Sampler& sampler : character.samplers) {
    tinygltf::Sampler out;
    out.name = sampler.name;
    out.magFilter = sampler.magFilter;
    out.minFilter = sampler.minFilter;
    out.wrapS = sampler.wrapS;
    out.wrapT = sampler.wrapT;
    context.model.samplers.push_back(std::move(out));
  }
  for (const Texture& texture : character.textures) {
    tinygltf::Texture out;
    out.name = texture.name;
    out.source = texture.image;
    out.sampler = texture.sampler;
    context.model.textures.push_back(std::move(out));
  }
  for (size_t i = 0; i < character.images.size(); ++i) {
    const Image& image = character.images[i];
    tinygltf::Image out;
    out.name = image.name;
    out.mimeType = image.mimeType;
    const std::vector<std::uint8_t>* bytes = &image.bytes;
    std::vector<std::uint8_t> png;
    const std::string signature = gltfMimeTypeFromSignature(image.bytes);
    if (!signature.empty()) out.mimeType = signature;
    if (!image.bytes.empty() && signature.empty()) {
      Result<std::vector<std::uint8_t>> reencoded =
          reencodeAsPng(image.bytes, "images[" + std::to_string(i) + "]");
      if (!reencoded) return reencoded.error();
      png = std::move(*reencoded);
      bytes = &png;
      out.mimeType = "image/png";
    }
    if (bytes->empty()) {
      if (image.uri.empty()) {
        return makeError(ErrorCode::kInvalidData,
                         "expected encoded image bytes or an external uri, found neither", {},
                         "images[" + std::to_string(i) + "]");
      }
      out.uri = image.uri;
    } else if (!context.binary) {
      out.uri = "data:" + out.mimeType + ";base64," + base64(*bytes);
    } else {
      out.bufferView = context.buffer.addView(bytes->data(), bytes->size(), 0);
      if (out.mimeType.empty()) out.mimeType = "image/png";
    }
    context.model.images.push_back(std::move(out));
  }
  return {};
}

}  // namespace rigforge::gltf
