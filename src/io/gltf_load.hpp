#pragma once

#include <tiny_gltf.h>

#include <string>
#include <string_view>
#include <vector>

#include "rigforge/core/result.hpp"

namespace rigforge::gltf {

// A glTF document parsed by tinygltf, with images kept encoded (never decoded) and what tinygltf warned
// about.
struct LoadedModel {
  tinygltf::Model model;
  bool binary = false;                // the bytes were GLB
  std::vector<std::string> warnings;  // tinygltf's warnings, one sentence each
};

// Parses glTF JSON or GLB bytes. Before tinygltf sees them, the GLB header and chunks, the JSON syntax, the
// top-level structure, required extensions and external buffer files are checked so that errors name the
// file and a JSON path. `baseDir` resolves external URIs; "" refuses every external file. No exception
// escapes.
Result<LoadedModel> loadGltfModel(std::string_view bytes, const std::string& file,
                                  const std::string& baseDir);

}  // namespace rigforge::gltf
