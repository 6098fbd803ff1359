#pragma once

#include <tiny_gltf.h>

#include <set>
#include <string>

#include "gltf_buffer_builder.hpp"
#include "rigforge/core/character.hpp"

namespace rigforge::gltf {

// State shared by the steps that build a tinygltf model from a Character for export.
struct WriteContext {
  const Character& character;
  tinygltf::Model& model;
  BufferBuilder& buffer;
  bool binary = true;                    // GLB (images as bufferViews) or .gltf (images as data URIs)
  std::set<std::string> extensionsUsed;  // every extension name found in kept extension objects
};

// Standard base64 (RFC 4648, with padding) for data URIs.
std::string base64(const std::vector<std::uint8_t>& bytes);

// Materials, textures, samplers and images (written back byte for byte).
Status writeMaterials(WriteContext& context);

}  // namespace rigforge::gltf
