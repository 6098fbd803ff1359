#pragma once

#include <map>
#include <string>
#include <vector>

#include "rigforge/core/character.hpp"
#include "rigforge/core/progress.hpp"
#include "rigforge/rig/auto_rigger.hpp"
#include "rigforge/rig/mesh_prepare.hpp"
#include "rigforge/rig/rig_placement.hpp"

namespace rigforge {

// Choices of rigCharacter: how the mesh is prepared and what the rigger is asked.
struct CharacterRigOptions {
  MeshPrepareOptions prepare;
  AutoRigOptions rig;
  bool normalize = false;  // move the output to the origin facing +Z instead of rigging it in place
  // Joint names of the output: the rigger's name → the name written. Joints not listed keep the rigger's
  // name, and so does a joint whose new name another joint already has. The rig layer knows no name profiles
  // (they live in armature, above it): a caller that wants a profile's names passes
  // profileRenaming(*findNameProfile("mixamo"), *findNameProfile("vrm")) (armature/name_profile.hpp).
  std::map<std::string, std::string> jointNames;
  // "preparing the mesh" up to 0.1, the rigger's stages up to 0.95 (in place of rig.progress), then
  // "writing the rig"; returning false cancels with kCancelled.
  ProgressCallback progress;
};

// A rigged character and how it came to be: the preparation's sentences, then the rigger's report.
struct CharacterRig {
  Character character;
  std::vector<std::string> preparation;  // what welding, cleaning and frame detection did
  RigReport report;
  RigPlacement placement;  // where the body stood and where the output is
};

// Turns the static meshes of `input` into one skinned character: gathers every placed primitive into one
// model-space mesh, prepares it (weld, components, up/facing/scale detection, a decimated copy for very large
// meshes), rigs the prepared mesh in RigForge's frame (metres, +Y up, facing +Z, feet on y = 0) with
// `rigger`, and writes the result back onto every original vertex: the output keeps the input's meshes,
// materials, textures and images with the rigger's skeleton (its joints renamed by `options.jointNames`), one
// skin bound at its rest pose shared by all meshes, and no clips. By default the output stays in the input's
// place (rig_placement.hpp: vertices only converted to metres with the body's up axis turned onto +Y, the
// skeleton moved and turned to where the body stands and faces); with `normalize` it is in RigForge's frame.
// Errors from preparation and the rigger pass through.
Result<CharacterRig> rigCharacter(const Character& input, AutoRigger& rigger,
                                  const CharacterRigOptions& options = {});

}  // namespace rigforge
