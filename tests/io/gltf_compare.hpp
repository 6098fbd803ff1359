#pragma once

#include <gtest/gtest.h>

#include <string>

#include "rigforge/core/character.hpp"

namespace rigforge::testing {

// Field-by-field comparison of two Characters for glTF round-trip tests: skeletons (names, parents, rest
// poses), meshes (every attribute, indices, influences), skins (joints, inverse bind matrices), instances,
// clips (key times and values within `tolerance`), materials, textures, samplers and images (bytes exactly).
// Character::name and SourceInfo are not compared (they describe the file, not the content). The failure
// message names the first differing field.
inline ::testing::AssertionResult sameCharacter(const Character& a, const Character& b,
                                                float tolerance = 1e-6f) {
  using ::testing::AssertionFailure;
  const auto near = [&](const auto& x, const auto& y) { return (x - y).cwiseAbs().maxCoeff() <= tolerance; };
  const auto nearQuat = [&](const Quat& x, const Quat& y) {
    return (x.coeffs() - y.coeffs()).cwiseAbs().maxCoeff() <= tolerance;
  };
  if (a.skeletons.size() != b.skeletons.size()) return AssertionFailure() << "skeleton count";
  for (size_t s = 0; s < a.skeletons.size(); ++s) {
    const Skeleton& x = a.skeletons[s];
    const Skeleton& y = b.skeletons[s];
    if (x.name != y.name)
      return AssertionFailure() << "skeletons[" << s << "].name '" << x.name << "' vs '" << y.name << "'";
    if (x.jointNames != y.jointNames) return AssertionFailure() << "skeletons[" << s << "].jointNames";
    if (x.parents != y.parents) return AssertionFailure() << "skeletons[" << s << "].parents";
    for (size_t j = 0; j < x.restPose.size(); ++j) {
      const Transform& p = x.restPose[j];
      const Transform& q = y.restPose[j];
      if (!near(p.translation, q.translation) || !nearQuat(p.rotation, q.rotation) ||
          !near(p.scale, q.scale)) {
        return AssertionFailure() << "skeletons[" << s << "].restPose[" << j << "] (" << x.jointNames[j]
                                  << ")";
      }
    }
  }
  if (a.meshes.size() != b.meshes.size())
    return AssertionFailure() << "mesh count " << a.meshes.size() << " vs " << b.meshes.size();
  for (size_t m = 0; m < a.meshes.size(); ++m) {
    const Mesh& x = a.meshes[m];
    const Mesh& y = b.meshes[m];
    const std::string where = "meshes[" + std::to_string(m) + "]";
    if (x.name != y.name) return AssertionFailure() << where << ".name";
    if (x.primitives.size() != y.primitives.size()) return AssertionFailure() << where << " primitive count";
    for (size_t p = 0; p < x.primitives.size(); ++p) {
      const Primitive& u = x.primitives[p];
      const Primitive& v = y.primitives[p];
      const std::string at = where + ".primitives[" + std::to_string(p) + "]";
      const auto sameList = [&](const auto& l, const auto& r,
                                const char* field) -> ::testing::AssertionResult {
        if (l.size() != r.size())
          return AssertionFailure() << at << "." << field << " size " << l.size() << " vs " << r.size();
        for (size_t i = 0; i < l.size(); ++i) {
          if (!near(l[i], r[i])) return AssertionFailure() << at << "." << field << "[" << i << "]";
        }
        return ::testing::AssertionSuccess();
      };
      if (auto r = sameList(u.positions, v.positions, "positions"); !r) return r;
      if (auto r = sameList(u.normals, v.normals, "normals"); !r) return r;
      if (auto r = sameList(u.tangents, v.tangents, "tangents"); !r) return r;
      if (auto r = sameList(u.texcoords0, v.texcoords0, "texcoords0"); !r) return r;
      if (auto r = sameList(u.texcoords1, v.texcoords1, "texcoords1"); !r) return r;
      if (auto r = sameList(u.colors0, v.colors0, "colors0"); !r) return r;
      if (u.indices != v.indices) return AssertionFailure() << at << ".indices";
      if (u.material != v.material) return AssertionFailure() << at << ".material";
      if (u.influences.perVertex != v.influences.perVertex)
        return AssertionFailure() << at << ".influences.perVertex";
      if (u.influences.joints != v.influences.joints) return AssertionFailure() << at << ".influences.joints";
      if (u.influences.weights.size() != v.influences.weights.size())
        return AssertionFailure() << at << ".influences.weights";
      for (size_t i = 0; i < u.influences.weights.size(); ++i) {
        if (std::abs(u.influences.weights[i] - v.influences.weights[i]) > tolerance) {
          return AssertionFailure() << at << ".influences.weights[" << i << "]";
        }
      }
    }
  }
  if (a.skins.size() != b.skins.size()) return AssertionFailure() << "skin count";
  for (size_t s = 0; s < a.skins.size(); ++s) {
    if (a.skins[s].name != b.skins[s].name || a.skins[s].skeleton != b.skins[s].skeleton ||
        a.skins[s].joints != b.skins[s].joints) {
      return AssertionFailure() << "skins[" << s << "] name/skeleton/joints";
    }
    for (size_t j = 0; j < a.skins[s].inverseBindMatrices.size(); ++j) {
      if (!near(a.skins[s].inverseBindMatrices[j], b.skins[s].inverseBindMatrices[j])) {
        return AssertionFailure() << "skins[" << s << "].inverseBindMatrices[" << j << "]";
      }
    }
  }
  if (a.instances.size() != b.instances.size()) return AssertionFailure() << "instance count";
  for (size_t i = 0; i < a.instances.size(); ++i) {
    const MeshInstance& x = a.instances[i];
    const MeshInstance& y = b.instances[i];
    if (x.mesh != y.mesh || x.skeleton != y.skeleton || x.node != y.node || x.skin != y.skin) {
      return AssertionFailure() << "instances[" << i << "]";
    }
  }
  if (a.clips.size() != b.clips.size()) return AssertionFailure() << "clip count";
  for (size_t c = 0; c < a.clips.size(); ++c) {
    const AnimationClip& x = a.clips[c];
    const AnimationClip& y = b.clips[c];
    const std::string where = "clips[" + std::to_string(c) + "]";
    if (x.name != y.name || x.skeleton != y.skeleton) return AssertionFailure() << where << " name/skeleton";
    if (x.tracks.size() != y.tracks.size()) return AssertionFailure() << where << " track count";
    for (size_t t = 0; t < x.tracks.size(); ++t) {
      const JointTracks* other = y.findTracks(x.tracks[t].joint);
      if (other == nullptr)
        return AssertionFailure() << where << " no tracks for joint " << x.tracks[t].joint;
      const auto sameTrack = [&](const auto& l, const auto& r,
                                 const char* field) -> ::testing::AssertionResult {
        if (l.interpolation != r.interpolation || l.times.size() != r.times.size() ||
            l.values.size() != r.values.size()) {
          return AssertionFailure() << where << ".tracks[" << t << "]." << field << " shape";
        }
        for (size_t k = 0; k < l.times.size(); ++k) {
          if (std::abs(l.times[k] - r.times[k]) > tolerance) {
            return AssertionFailure() << where << ".tracks[" << t << "]." << field << ".times[" << k << "]";
          }
        }
        for (size_t k = 0; k < l.values.size(); ++k) {
          bool same;
          if constexpr (std::is_same_v<std::decay_t<decltype(l.values[k])>, Quat>) {
            same = nearQuat(l.values[k], r.values[k]);
          } else {
            same = near(l.values[k], r.values[k]);
          }
          if (!same)
            return AssertionFailure() << where << ".tracks[" << t << "]." << field << ".values[" << k << "]";
        }
        return ::testing::AssertionSuccess();
      };
      if (auto r = sameTrack(x.tracks[t].translation, other->translation, "translation"); !r) return r;
      if (auto r = sameTrack(x.tracks[t].rotation, other->rotation, "rotation"); !r) return r;
      if (auto r = sameTrack(x.tracks[t].scale, other->scale, "scale"); !r) return r;
    }
  }
  if (a.materials.size() != b.materials.size()) return AssertionFailure() << "material count";
  for (size_t m = 0; m < a.materials.size(); ++m) {
    const Material& x = a.materials[m];
    const Material& y = b.materials[m];
    const std::string where = "materials[" + std::to_string(m) + "]";
    const auto sameRef = [&](const TextureRef& l, const TextureRef& r) {
      return l.texture == r.texture && l.texCoord == r.texCoord && std::abs(l.scale - r.scale) <= tolerance &&
             l.extensionsJson == r.extensionsJson;
    };
    if (x.name != y.name || !near(x.baseColorFactor, y.baseColorFactor) ||
        std::abs(x.metallicFactor - y.metallicFactor) > tolerance ||
        std::abs(x.roughnessFactor - y.roughnessFactor) > tolerance ||
        !near(x.emissiveFactor, y.emissiveFactor) || x.alphaMode != y.alphaMode ||
        std::abs(x.alphaCutoff - y.alphaCutoff) > tolerance || x.doubleSided != y.doubleSided) {
      return AssertionFailure() << where << " factors or modes";
    }
    if (!sameRef(x.baseColorTexture, y.baseColorTexture) ||
        !sameRef(x.metallicRoughnessTexture, y.metallicRoughnessTexture) ||
        !sameRef(x.normalTexture, y.normalTexture) || !sameRef(x.occlusionTexture, y.occlusionTexture) ||
        !sameRef(x.emissiveTexture, y.emissiveTexture)) {
      return AssertionFailure() << where << " texture references";
    }
    if (x.extensionsJson != y.extensionsJson) {
      return AssertionFailure() << where << ".extensions " << x.extensionsJson << " vs " << y.extensionsJson;
    }
    if (x.extrasJson != y.extrasJson) return AssertionFailure() << where << ".extras";
  }
  if (a.textures.size() != b.textures.size()) return AssertionFailure() << "texture count";
  for (size_t t = 0; t < a.textures.size(); ++t) {
    if (a.textures[t].name != b.textures[t].name || a.textures[t].image != b.textures[t].image ||
        a.textures[t].sampler != b.textures[t].sampler) {
      return AssertionFailure() << "textures[" << t << "]";
    }
  }
  if (a.samplers.size() != b.samplers.size()) return AssertionFailure() << "sampler count";
  for (size_t s = 0; s < a.samplers.size(); ++s) {
    const Sampler& x = a.samplers[s];
    const Sampler& y = b.samplers[s];
    if (x.name != y.name || x.magFilter != y.magFilter || x.minFilter != y.minFilter || x.wrapS != y.wrapS ||
        x.wrapT != y.wrapT) {
      return AssertionFailure() << "samplers[" << s << "]";
    }
  }
  if (a.images.size() != b.images.size()) return AssertionFailure() << "image count";
  for (size_t i = 0; i < a.images.size(); ++i) {
    if (a.images[i].name != b.images[i].name || a.images[i].mimeType != b.images[i].mimeType) {
      return AssertionFailure() << "images[" << i << "] name or MIME type";
    }
    if (a.images[i].bytes != b.images[i].bytes) return AssertionFailure() << "images[" << i << "].bytes";
  }
  return ::testing::AssertionSuccess();
}

}  // namespace rigforge::testing
