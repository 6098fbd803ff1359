#pragma once

#include <string>
#include <vector>

#include "rigforge/core/animation.hpp"
#include "rigforge/core/material.hpp"
#include "rigforge/core/mesh.hpp"
#include "rigforge/core/skeleton.hpp"

namespace rigforge {

// Where a Character came from and what was done to it on the way in: the basis of `rigforge info` and of an
// honest report to the user.
struct SourceInfo {
  std::string file;                      // path it was loaded from
  std::string format;                    // "glTF", "GLB", "BVH", or the Assimp format name
  float metresPerUnit = 1.0f;            // scale applied to the file's lengths to get metres
  std::string detectedUnit;              // "m", "cm", "inch", "cmu" (0.0564 m), … as detected or forced
  std::string detectedUp;                // "+Y" or "+Z": the file's up axis as detected or forced
  std::vector<std::string> conversions;  // each conversion applied, as a sentence
  std::vector<std::string> warnings;     // each repair or dropped feature, as a sentence
};

// Everything RigForge knows about a character or a motion file: skeletons, meshes with their skins and
// placements, animation clips, and the materials, textures and images kept for a lossless round trip. All
// lengths are in metres, +Y up, facing +Z, after whatever conversions `source` lists. A BVH file gives a
// Character with one skeleton, one clip and no mesh; an OBJ scan gives one with meshes only.
struct Character {
  std::string name;
  std::vector<Skeleton> skeletons;
  std::vector<Mesh> meshes;
  std::vector<MeshInstance> instances;
  std::vector<Skin> skins;
  std::vector<AnimationClip> clips;
  std::vector<Material> materials;
  std::vector<Texture> textures;
  std::vector<Sampler> samplers;
  std::vector<Image> images;
  SourceInfo source;

  // Index of the clip called `clipName`, or -1.
  int findClip(const std::string& clipName) const;
  // The first clip that animates skeleton `skeleton`, or null.
  const AnimationClip* firstClipOn(int skeleton) const;

  // Checks every cross reference (instances, skins, clips, materials, textures, images, influences) and the
  // invariants of each skeleton, clip and primitive. The error names the offending element.
  Status validate() const;
};

}  // namespace rigforge
