#include "assimp_textures.hpp"

#include <assimp/scene.h>

#include <algorithm>
#include <cctype>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>

namespace rigforge::assimp_detail {

namespace {

namespace fs = std::filesystem;

bool startsWith(const std::vector<std::uint8_t>& bytes, const char* magic, size_t offset = 0) {
  const size_t length = std::strlen(magic);
  return bytes.size() >= offset + length && std::memcmp(bytes.data() + offset, magic, length) == 0;
}

std::string lower(std::string text) {
  std::transform(text.begin(), text.end(), text.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return text;
}

// The MIME type the bytes announce, else the one the file extension or Assimp's format hint suggests.
std::string mimeTypeOf(const std::vector<std::uint8_t>& bytes, const std::string& extensionOrHint) {
  if (startsWith(bytes, "\x89PNG")) return "image/png";
  if (startsWith(bytes, "\xFF\xD8\xFF")) return "image/jpeg";
  if (startsWith(bytes, "RIFF") && startsWith(bytes, "WEBP", 8)) return "image/webp";
  if (startsWith(bytes, "\xABKTX 20")) return "image/ktx2";
  if (startsWith(bytes, "GIF8")) return "image/gif";
  if (startsWith(bytes, "BM")) return "image/bmp";
  if (startsWith(bytes, "DDS ")) return "image/vnd-ms.dds";
  const std::string hint = lower(extensionOrHint);
  if (hint == "tga" || hint == ".tga") return "image/x-tga";
  return "application/octet-stream";
}

std::vector<std::uint8_t> readBytes(const fs::path& path) {
  std::ifstream stream(path, std::ios::binary);
  return std::vector<std::uint8_t>(std::istreambuf_iterator<char>(stream), std::istreambuf_iterator<char>());
}

// The first candidate location of `reference` that is a regular file, or an empty path.
fs::path resolve(const std::string& reference, const std::string& directory) {
  std::string portable = reference;
  std::replace(portable.begin(), portable.end(), '\\', '/');
  if (portable.starts_with("file://")) portable.erase(0, 7);
  const fs::path given(portable);
  const fs::path folder(directory);
  std::error_code ec;
  for (const fs::path& candidate :
       {given.is_absolute() ? given : folder / given, folder / given.filename()}) {
    if (!candidate.empty() && fs::is_regular_file(candidate, ec)) return candidate.lexically_normal();
  }
  return {};
}

}  // namespace

int TextureLoader::addImage(Image image) {
  Texture texture;
  texture.name = image.name;
  texture.image = static_cast<int>(context_.character.images.size());
  context_.character.images.push_back(std::move(image));
  context_.character.textures.push_back(std::move(texture));
  return static_cast<int>(context_.character.textures.size()) - 1;
}

int TextureLoader::load(const std::string& reference, const std::string& materialName) {
  if (reference.empty()) return -1;
  const auto [embedded, embeddedIndex] = context_.scene.GetEmbeddedTextureAndIndex(reference.c_str());
  const fs::path resolved = embedded != nullptr ? fs::path() : resolve(reference, context_.directory);
  const std::string key = embedded != nullptr ? std::string("*").append(std::to_string(embeddedIndex))
                          : resolved.empty()  ? std::string("?").append(reference)
                                              : resolved.string();
  if (const auto cached = textureOfKey_.find(key); cached != textureOfKey_.end()) return cached->second;

  int texture = -1;
  Image image;
  if (embedded != nullptr) {
    if (embedded->mHeight != 0) {
      context_.warn("texture '" + reference + "' of material '" + materialName +
                    "' is embedded as raw texels, which RigForge does not encode; left out");
    } else {
      const auto* data = reinterpret_cast<const std::uint8_t*>(embedded->pcData);
      image.bytes.assign(data, data + embedded->mWidth);
      image.mimeType = mimeTypeOf(image.bytes, embedded->achFormatHint);
      image.name = embedded->mFilename.length > 0 ? fs::path(toString(embedded->mFilename)).stem().string()
                                                  : "embedded" + std::to_string(embeddedIndex);
      texture = addImage(std::move(image));
    }
  } else if (resolved.empty()) {
    context_.warn("texture file '" + reference + "' of material '" + materialName + "' not found next to " +
                  context_.path + "; material kept without it");
  } else {
    image.bytes = readBytes(resolved);
    if (image.bytes.empty()) {
      context_.warn("texture file '" + resolved.string() + "' of material '" + materialName +
                    "' is empty or unreadable; material kept without it");
    } else {
      image.mimeType = mimeTypeOf(image.bytes, resolved.extension().string());
      image.name = resolved.stem().string();
      image.uri = resolved.filename().string();
      texture = addImage(std::move(image));
    }
  }
  textureOfKey_.emplace(key, texture);
  return texture;
}

}  // namespace rigforge::assimp_detail
