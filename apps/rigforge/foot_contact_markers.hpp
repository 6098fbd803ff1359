#pragma once

#include <string>
#include <vector>

#include "rigforge/core/character.hpp"
#include "rigforge/core/result.hpp"
#include "rigforge/render/contact_sheet.hpp"

namespace rigforge::cli {

// The planted-foot spans of one clip of a character, as contact-sheet markers (`rigforge render --contacts`):
// the legs come from the armature analysis, and each leg's last joint is tested with the retargeter's contact
// detector and its default thresholds, on the clip sampled at its own frame rate. Empty when the clip does
// not animate the first skeleton or no leg is found; fails on an unknown clip name.
Result<std::vector<JointMarkerSpan>> footContactMarkers(const Character& character, const std::string& clip);

}  // namespace rigforge::cli
