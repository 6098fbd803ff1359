#pragma once

#include <optional>
#include <string>

#include "rigforge/core/up_axis.hpp"

namespace rigforge {

// How an importer turns the file's lengths and axes into RigForge's metres, +Y up. Unset fields are detected
// (a human is 1.4–2.1 m tall; Z-up files are recognised by their extent and hierarchy); set fields override
// detection. Whatever was detected or forced is recorded in Character::source.
struct ImportOptions {
  std::optional<float> metresPerUnit;  // override: metres per file unit (0.01 for cm, 0.0254 for inches)
  std::optional<UpAxis> up;            // override: the file's up axis
  bool convertToMetresYUp = true;  // false keeps the file's own units and axes (detection is still reported)
};

}  // namespace rigforge
