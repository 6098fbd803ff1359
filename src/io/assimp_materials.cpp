#include "assimp_materials.hpp"

#include <assimp/material.h>
#include <assimp/scene.h>

#include <algorithm>
#include <cmath>

#include "assimp_textures.hpp"

namespace rigforge::assimp_detail {

namespace {

bool getFloat(const aiMaterial& material, const char* key, unsigned type, unsigned index, float& out) {
  ai_real value = 0;
  if (material.Get(key, type, index, value) != AI_SUCCESS || !std::isfinite(value)) return false;
  out = static_cast<float>(value);
  return true;
}

bool getColor(const aiMaterial& material, const char* key, unsigned type, unsigned index, Vec4& out) {
  aiColor4D color;
  if (material.Get(key, type, index, color) != AI_SUCCESS) return false;
  const Vec4 value(color.r, color.g, color.b, color.a);
  if (!value.allFinite()) return false;
  out = value.cwiseMax(0.0f).cwiseMin(1.0f);
  return true;
}

// The texture of the first slot among `types` that has one, with its UV set (0 or 1).
TextureRef loadTexture(const aiMaterial& material, std::initializer_list<aiTextureType> types,
                       const std::string& materialName, TextureLoader& loader) {
  TextureRef ref;
  for (aiTextureType type : types) {
    aiString path;
    if (material.GetTextureCount(type) == 0 || material.GetTexture(type, 0, &path) != AI_SUCCESS) continue;
    ref.texture = loader.load(toString(path), materialName);
    int uvSet = 0;
    if (material.Get(AI_MATKEY_UVWSRC(type, 0), uvSet) == AI_SUCCESS) ref.texCoord = std::clamp(uvSet, 0, 1);
    return ref;
  }
  return ref;
}

Material convertMaterial(const aiMaterial& source, int index, TextureLoader& loader) {
  Material material;
  aiString name;
  material.name = source.Get(AI_MATKEY_NAME, name) == AI_SUCCESS && name.length > 0
                      ? toString(name)
                      : "material" + std::to_string(index);
  Vec4 color = Vec4::Ones();
  if (!getColor(source, AI_MATKEY_BASE_COLOR, color)) getColor(source, AI_MATKEY_COLOR_DIFFUSE, color);
  float opacity = 1.0f;
  if (getFloat(source, AI_MATKEY_OPACITY, opacity) && opacity > 0.0f && opacity < 1.0f) {
    color.w() *= opacity;
  }
  material.baseColorFactor = color;
  if (color.w() < 1.0f) material.alphaMode = "BLEND";

  float metallic = 0.0f;
  float roughness = 1.0f;
  float shininess = 0.0f;
  const bool pbr = getFloat(source, AI_MATKEY_METALLIC_FACTOR, metallic);
  if (!getFloat(source, AI_MATKEY_ROUGHNESS_FACTOR, roughness) && !pbr &&
      getFloat(source, AI_MATKEY_SHININESS, shininess) && shininess > 0.0f) {
    roughness = std::sqrt(2.0f / (shininess + 2.0f));
  }
  material.metallicFactor = std::clamp(metallic, 0.0f, 1.0f);
  material.roughnessFactor = std::clamp(roughness, 0.0f, 1.0f);

  Vec4 emissive = Vec4::Zero();
  if (getColor(source, AI_MATKEY_COLOR_EMISSIVE, emissive)) material.emissiveFactor = emissive.head<3>();
  int twoSided = 0;
  if (source.Get(AI_MATKEY_TWOSIDED, twoSided) == AI_SUCCESS) material.doubleSided = twoSided != 0;

  material.baseColorTexture =
      loadTexture(source, {aiTextureType_BASE_COLOR, aiTextureType_DIFFUSE}, material.name, loader);
  material.normalTexture = loadTexture(source, {aiTextureType_NORMALS}, material.name, loader);
  return material;
}

}  // namespace

void buildMaterials(ImportContext& context) {
  TextureLoader loader(context);
  for (unsigned m = 0; m < context.scene.mNumMaterials; ++m) {
    const aiMaterial* source = context.scene.mMaterials[m];
    context.character.materials.push_back(
        source != nullptr ? convertMaterial(*source, static_cast<int>(m), loader) : Material{});
  }
}

}  // namespace rigforge::assimp_detail
