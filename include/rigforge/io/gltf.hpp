#pragma once

#include <string>
#include <string_view>

#include "rigforge/core/character.hpp"
#include "rigforge/io/options.hpp"

namespace rigforge {

// Reads a glTF 2.0 file (.gltf with external or embedded buffers, or .glb) into a Character: the node
// hierarchy as one skeleton (nodes reordered parent-before-child), meshes with all primitives, skins, every
// animation as a clip, materials, textures, samplers and images (kept encoded). glTF is metres and +Y up by
// definition, so no conversion is applied unless `options` forces one. Repairs (renamed duplicate nodes,
// renormalized weights) are listed in source.warnings.
Result<Character> loadGltf(const std::string& path, const ImportOptions& options = {});

// Parses glTF or GLB bytes already in memory; `baseDir` resolves external URIs ("" allows only embedded
// data).
Result<Character> parseGltf(std::string_view bytes, const std::string& nameForErrors,
                            const std::string& baseDir, const ImportOptions& options = {});

struct GltfWriteOptions {
  bool binary = true;  // GLB; false writes .gltf JSON with the buffer and images embedded as data URIs
};

// Writes a Character as glTF 2.0, atomically. Every exported file passes the Khronos glTF-Validator with no
// errors. The format follows `options.binary`; saveCharacter picks it from the extension.
Status saveGltf(const Character& character, const std::string& path, const GltfWriteOptions& options = {});

// The bytes saveGltf would write (GLB or .gltf JSON with everything embedded), for callers that keep files
// in memory (tests, fuzzing, network services).
Result<std::string> gltfToText(const Character& character, const GltfWriteOptions& options = {});

}  // namespace rigforge
