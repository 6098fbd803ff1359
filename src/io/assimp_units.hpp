#pragma once

#include "assimp_context.hpp"
#include "rigforge/core/result.hpp"
#include "rigforge/io/options.hpp"

namespace rigforge::assimp_detail {

// Decides the file's unit and up axis and, when options.convertToMetresYUp, converts the Character to metres,
// +Y up (needs skeleton, meshes and clips built). Precedence: the import options; then what the format states
// and Assimp leaves unapplied (FBX UnitScaleFactor in cm per unit, UpAxis/UpAxisSign); Collada comes out of
// Assimp in metres, +Y up already (its loader applies <unit> and <up_axis> to the root node); otherwise
// detectUnitsAndUp on the model-space rest positions of the skinned joints, or of the mesh vertices when
// nothing is skinned, or of all joints. Records the decision and the conversion in character.source.
Status applyUnitsAndAxes(ImportContext& context, const ImportOptions& options);

}  // namespace rigforge::assimp_detail
