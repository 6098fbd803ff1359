#pragma once

#include "assimp_context.hpp"

namespace rigforge::assimp_detail {

// Turns every aiMaterial into a glTF metallic-roughness Material, in the scene's order (so aiMesh material
// indices stay valid): base colour from AI_MATKEY_BASE_COLOR, else the diffuse colour, with the opacity as
// alpha (BLEND when below one); metallic and roughness factors when the file has them, else a dielectric
// (metallic 0) with roughness from the Phong shininess when given (sqrt(2 / (shininess + 2))), else 1;
// emissive colour; two-sidedness. The base colour (or diffuse) texture and the normal map are loaded as
// images (see TextureLoader).
void buildMaterials(ImportContext& context);

}  // namespace rigforge::assimp_detail
