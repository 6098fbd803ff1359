#pragma once

#include <string>
#include <vector>

#include "rigforge/core/character.hpp"
#include "rigforge/rig/auto_rigger.hpp"
#include "rigforge/rig/mesh_prepare.hpp"

namespace rigforge {

// Choices of rigCharacter: how the mesh is prepared and what the rigger is asked.
struct CharacterRigOptions {
  MeshPrepareOptions prepare;
  AutoRigOptions rig;
};

// A rigged character and how it came to be: the preparation's sentences, then the rigger's report.
struct CharacterRig {
  Character character;
  std::vector<std::string> preparation;  // what welding, cleaning and frame detection did
  RigReport report;
};

// Turns the static meshes of `input` into one skinned character: gathers every placed primitive into one
// model-space mesh, prepares it (weld, components, up/facing/scale detection, a decimated copy for very large
// meshes), rigs the prepared mesh in RigForge's frame (metres, +Y up, facing +Z, feet on y = 0) with
// `rigger`, and writes the result back onto every original vertex: the output keeps the input's meshes,
// materials, textures and images, moved into that frame, with the rigger's skeleton, one skin bound at its
// rest pose shared by all meshes, and no clips. Errors from preparation and the rigger pass through.
Result<CharacterRig> rigCharacter(const Character& input, AutoRigger& rigger,
                                  const CharacterRigOptions& options = {});

}  // namespace rigforge
