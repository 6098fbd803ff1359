#pragma once

#include <optional>
#include <string_view>

#include "rigforge/core/math.hpp"

namespace rigforge {

// The axis a file or a mesh points up along, before conversion to RigForge's +Y up: the importers detect it
// or the user forces it (`--up` of every verb), convertUnitsAndAxes rotates it onto +Y, and the mesh body
// frame takes it as up instead of detecting one.
enum class UpAxis { kY, kZ, kNegZ, kX };

// "+Y", "+Z", "-Z" or "+X".
const char* toString(UpAxis axis);

// Parses "y", "z", "-z" or "x" (a leading "+" and upper case accepted); nullopt for anything else.
std::optional<UpAxis> parseUpAxis(std::string_view text);

// The unit vector of the axis.
Vec3 upVector(UpAxis axis);

}  // namespace rigforge
