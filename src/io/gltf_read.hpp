#pragma once

#include <tiny_gltf.h>

#include <string>
#include <vector>

#include "rigforge/core/character.hpp"

namespace rigforge::gltf {

// State shared by the steps that turn a parsed glTF model into a Character: the model, the file name for
// error messages, the Character being filled and the node → joint mapping of skeleton 0.
struct ReadContext {
  const tinygltf::Model& model;
  std::string file;
  Character& character;
  std::vector<int> nodeToJoint;  // glTF node index → joint index in skeleton 0
  std::vector<int> jointToNode;  // joint index in skeleton 0 → glTF node index

  void warn(std::string sentence) { character.source.warnings.push_back(std::move(sentence)); }
};

// Nodes → skeleton 0 (parent before child, unique names, TRS rest pose). Fills the node ↔ joint maps.
Status readSkeleton(ReadContext& context);
// Meshes with all primitives (strips and fans become triangle lists), attributes and influences.
Status readMeshes(ReadContext& context);
// Skins (joints, inverse bind matrices) and mesh instances (node → mesh, skin); checks influence joints.
// Drops the skins of a bare skeleton that are exactly those the writer adds (gltf_skeleton_skin.hpp).
Status readSkinsAndInstances(ReadContext& context);
// Animations → clips (translation, rotation, scale channels).
Status readAnimations(ReadContext& context);
// Materials, textures, samplers and images (kept encoded).
Status readMaterials(ReadContext& context);

}  // namespace rigforge::gltf
