#pragma once

#include <string>
#include <vector>

#include "rigforge/core/character.hpp"
#include "rigforge/core/result.hpp"
#include "rigforge/render/contact_sheet.hpp"

namespace rigforge::cli {

// The planted-foot spans of one clip of a character (clipFootContacts, retarget/clip_foot_contacts.hpp) as
// contact-sheet markers (`rigforge render --contacts`): magenta on the left foot, green on the right, sized
// by the body's height. Empty when the clip does not animate the first skeleton or no leg is found; fails on
// an unknown clip name.
Result<std::vector<JointMarkerSpan>> footContactMarkers(const Character& character, const std::string& clip);

}  // namespace rigforge::cli
