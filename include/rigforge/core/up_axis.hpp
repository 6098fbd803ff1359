#pragma once

namespace rigforge {

// The axis a file points up along, before conversion to RigForge's +Y up (the importers detect it, or the
// user forces it; convertUnitsAndAxes rotates it onto +Y).
enum class UpAxis { kY, kZ, kNegZ, kX };

// "+Y", "+Z", "-Z" or "+X".
const char* toString(UpAxis axis);

}  // namespace rigforge
