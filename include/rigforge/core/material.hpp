#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "rigforge/core/math.hpp"

namespace rigforge {

// A reference from a material to a texture and the UV set it reads.
struct TextureRef {
  int texture = -1;   // index into Character::textures, -1 for none
  int texCoord = 0;   // which TEXCOORD_n set the texture uses
  float scale = 1.0f; // normal-map scale or occlusion strength, 1 for other slots
  std::string extensionsJson;  // the textureInfo's "extensions" object as JSON text (e.g. KHR_texture_transform)

  bool present() const { return texture >= 0; }
};

// glTF 2.0 metallic-roughness material, with everything else the source file had kept verbatim as JSON so a
// round trip loses nothing (extensions such as KHR_materials_clearcoat, extras).
struct Material {
  std::string name;
  Vec4 baseColorFactor = Vec4::Ones();      // linear RGBA
  TextureRef baseColorTexture;
  float metallicFactor = 1.0f;
  float roughnessFactor = 1.0f;
  TextureRef metallicRoughnessTexture;
  TextureRef normalTexture;                 // scale = normal scale
  TextureRef occlusionTexture;              // scale = occlusion strength
  TextureRef emissiveTexture;
  Vec3 emissiveFactor = Vec3::Zero();       // linear RGB
  std::string alphaMode = "OPAQUE";         // OPAQUE, MASK or BLEND
  float alphaCutoff = 0.5f;
  bool doubleSided = false;
  std::string extensionsJson;               // the material's "extensions" object as JSON text, or empty
  std::string extrasJson;                   // the material's "extras" value as JSON text, or empty
};

// Texture sampling state (glTF sampler); filter and wrap values use glTF/OpenGL enums, -1 = unset.
struct Sampler {
  std::string name;
  int magFilter = -1;
  int minFilter = -1;
  int wrapS = 10497;  // REPEAT
  int wrapT = 10497;
};

// An image kept encoded (PNG, JPEG, …) exactly as it was read, so it is written back byte for byte.
struct Image {
  std::string name;
  std::string mimeType;            // "image/png", "image/jpeg", …
  std::string uri;                 // original file name when the image was external, for reference
  std::vector<std::uint8_t> bytes; // the encoded file contents
};

// A texture: an image with a sampler.
struct Texture {
  std::string name;
  int image = -1;    // index into Character::images
  int sampler = -1;  // index into Character::samplers, -1 for the default sampler
};

}  // namespace rigforge
