#include "rigforge/io/character_file.hpp"

#include <algorithm>
#include <cctype>
#include <cstring>
#include <filesystem>
#include <fstream>

#include "character_shape.hpp"
#include "rigforge/io/assimp_import.hpp"

namespace rigforge {

namespace {

std::string lowerExtension(const std::string& path) {
  std::string extension = std::filesystem::path(path).extension().string();
  std::transform(extension.begin(), extension.end(), extension.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return extension;
}

const char* describe(FileFormat format) {
  switch (format) {
    case FileFormat::kGltf:
      return "glTF JSON";
    case FileFormat::kGlb:
      return "binary glTF (GLB)";
    case FileFormat::kBvh:
      return "BVH motion";
    case FileFormat::kAssimp:
      return "a format read through Assimp";
  }
  return "unknown";
}

// The format the first bytes announce, or kAssimp when they announce none of RigForge's own formats.
FileFormat sniff(const std::string& head) {
  if (head.size() >= 4 && std::memcmp(head.data(), "glTF", 4) == 0) return FileFormat::kGlb;
  size_t start = 0;
  if (head.size() >= 3 && static_cast<unsigned char>(head[0]) == 0xEF &&
      static_cast<unsigned char>(head[1]) == 0xBB && static_cast<unsigned char>(head[2]) == 0xBF) {
    start = 3;  // UTF-8 byte order mark
  }
  while (start < head.size() && std::isspace(static_cast<unsigned char>(head[start]))) ++start;
  const std::string_view rest = std::string_view(head).substr(start);
  if (rest.starts_with("HIERARCHY")) return FileFormat::kBvh;
  if (rest.starts_with("{") && rest.find("\"asset\"") != std::string_view::npos) return FileFormat::kGltf;
  return FileFormat::kAssimp;
}

}  // namespace

Result<FileFormat> detectFormat(const std::string& path) {
  std::error_code ec;
  if (!std::filesystem::exists(path, ec)) return makeError(ErrorCode::kIo, "cannot open: no such file", path);
  if (std::filesystem::is_directory(path, ec))
    return makeError(ErrorCode::kIo, "expected a file, found a folder", path);
  std::ifstream stream(path, std::ios::binary);
  if (!stream) return makeError(ErrorCode::kIo, "cannot open: permission denied or unreadable", path);
  std::string head(4096, '\0');
  stream.read(head.data(), static_cast<std::streamsize>(head.size()));
  head.resize(static_cast<size_t>(stream.gcount()));
  if (head.empty())
    return makeError(ErrorCode::kParse, "expected a character or motion file, found an empty file", path);

  const FileFormat found = sniff(head);
  const std::string extension = lowerExtension(path);
  FileFormat expected = FileFormat::kAssimp;
  if (extension == ".glb") expected = FileFormat::kGlb;
  if (extension == ".gltf") expected = FileFormat::kGltf;
  if (extension == ".bvh") expected = FileFormat::kBvh;
  // A .gltf whose JSON is larger than the sniffed head may hide "asset" further on: trust the extension then.
  if (expected == FileFormat::kGltf && found == FileFormat::kAssimp && head.find('{') != std::string::npos) {
    return FileFormat::kGltf;
  }
  if (expected != FileFormat::kAssimp && found != expected) {
    return makeError(ErrorCode::kParse,
                     std::string("expected ") + describe(expected) + " as the extension says, found " +
                         (found == FileFormat::kAssimp ? std::string("other content") : describe(found)),
                     path, "1");
  }
  if (expected == FileFormat::kAssimp && found != FileFormat::kAssimp) {
    return makeError(ErrorCode::kParse,
                     std::string("the extension '") + extension + "' does not match the content, which is " +
                         describe(found) + "; rename the file",
                     path, "1");
  }
  return found;
}

Result<Character> loadCharacter(const std::string& path, const ImportOptions& options) {
  Result<FileFormat> format = detectFormat(path);
  if (!format) return format.error();
  Result<Character> character = *format == FileFormat::kBvh      ? loadBvh(path, options)
                                : *format == FileFormat::kAssimp ? loadWithAssimp(path, options)
                                                                 : loadGltf(path, options);
  if (!character) return character;
  if (Status status = io_detail::checkCharacterHasShape(*character, path); !status) return status.error();
  return character;
}

Status saveCharacter(const Character& character, const std::string& path, const SaveOptions& options) {
  const std::string extension = lowerExtension(path);
  if (extension == ".glb") return saveGltf(character, path, GltfWriteOptions{.binary = true});
  if (extension == ".gltf") return saveGltf(character, path, GltfWriteOptions{.binary = false});
  if (extension == ".bvh") return saveBvh(character, path, options.bvh);
  return makeError(ErrorCode::kUsage,
                   "expected an output extension .glb, .gltf or .bvh, found '" + extension + "'", path);
}

}  // namespace rigforge
