#pragma once

#include <map>
#include <string>

#include "assimp_context.hpp"

namespace rigforge::assimp_detail {

// Finds the image a material's texture path names and adds it to the Character once, as encoded bytes: an
// embedded aiTexture ("*0" or a file name the scene embeds) or a file on disk, looked for as given, relative
// to the model's folder, and by its bare file name in the model's folder (paths written on another machine,
// with backslashes). An image that cannot be found or is stored as raw texels gives a warning and no texture.
class TextureLoader {
 public:
  explicit TextureLoader(ImportContext& context) : context_(context) {}

  // Index into character.textures for `reference`, or -1 (warned once per reference).
  int load(const std::string& reference, const std::string& materialName);

 private:
  int addImage(Image image);

  ImportContext& context_;
  std::map<std::string, int> textureOfKey_;  // embedded index or resolved path → texture index (-1: failed)
};

}  // namespace rigforge::assimp_detail
