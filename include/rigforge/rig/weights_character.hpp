#pragma once

#include <string>
#include <vector>

#include "rigforge/core/character.hpp"
#include "rigforge/rig/weights_options.hpp"

namespace rigforge {

// Where the joints are taken from when a character is re-weighted.
enum class WeightsJointSource {
  kRest,  // the skeleton's rest pose, as the user placed the joints
  kBind,  // the existing skin's bind pose (its inverse bind matrices become the rest pose first)
};

// Options of recomputeCharacterWeights: the weights options (their `joints` are ignored: the deforming
// joints are those of the existing skins, or every joint when a skeleton has none; their `progress` hears
// each skeleton's weights as its share of the whole) and the joint source.
struct CharacterWeightsOptions {
  WeightsOptions weights;
  WeightsJointSource jointSource = WeightsJointSource::kRest;
};

// What was re-weighted for one skeleton.
struct SkeletonWeightsReport {
  int skeleton = 0;
  int meshes = 0;
  int vertices = 0;          // welded vertices weighted
  int originalVertices = 0;  // vertices of the primitives, before welding
  int bones = 0;
  WeightsReport weights;
};

struct CharacterWeightsReport {
  std::vector<SkeletonWeightsReport> skeletons;
  std::vector<std::string> warnings;  // sentences: meshes skipped, bind pose differing from the rest pose
};

// Recomputes the skin of every mesh placed on a skeleton: the meshes of each skeleton are gathered into one
// model-space mesh at the rest pose (skinned primitives as they are in bind space, rigid ones moved into
// model space by their node), welded by exact position so UV seams do not split the surface, weighted, and
// each skeleton gets one skin (inverse bind matrices from the rest pose) shared by its meshes. Unused old
// skins are removed. Fails, changing nothing, when the character has no skeleton with a mesh or on invalid
// input.
Result<CharacterWeightsReport> recomputeCharacterWeights(Character& character,
                                                         const CharacterWeightsOptions& options = {});

}  // namespace rigforge
