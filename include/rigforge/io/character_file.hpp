#pragma once

#include <string>

#include "rigforge/core/character.hpp"
#include "rigforge/io/bvh.hpp"
#include "rigforge/io/gltf.hpp"
#include "rigforge/io/options.hpp"

namespace rigforge {

// The file formats RigForge tells apart by content.
enum class FileFormat { kGltf, kGlb, kBvh, kAssimp };

// Identifies a file's format from its first bytes (GLB magic, a JSON object with "asset", BVH's HIERARCHY)
// and checks it against the extension: a .bvh that holds GLB bytes is an error, not a guess.
Result<FileFormat> detectFormat(const std::string& path);

// Loads any supported character or motion file, choosing the reader by content.
Result<Character> loadCharacter(const std::string& path, const ImportOptions& options = {});

// Options for saveCharacter; the format follows the extension (.glb, .gltf, .bvh).
struct SaveOptions {
  BvhWriteOptions bvh;
};

// Saves a Character as glTF, GLB or BVH (by extension), atomically.
Status saveCharacter(const Character& character, const std::string& path, const SaveOptions& options = {});

}  // namespace rigforge
