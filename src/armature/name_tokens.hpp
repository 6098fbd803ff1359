#pragma once

#include <string>
#include <string_view>
#include <vector>

namespace rigforge::armature_detail {

// The words of a joint name, lower case: split at every non-alphanumeric character, at lower→upper case
// changes and at letter↔digit changes ("mixamorig:LeftHandIndex1" → mixamorig, left, hand, index, 1;
// "B_UpperEyeLid_Left" → b, upper, eye, lid, left). Word tests ("is this a twist bone?") use these so that
// "ForeArm" never matches "ear".
std::vector<std::string> nameTokens(std::string_view name);

// The comparison key of a joint name: everything up to the last ':' or '|' (a namespace such as
// "Armature|" or "mixamorig:") dropped, then only letters and digits kept, lower-cased ("mixamorig:Left_Arm"
// → "leftarm").
std::string nameKey(std::string_view name);

// True when any token of `name` is one of `words`.
bool hasToken(std::string_view name, const std::vector<std::string_view>& words);

}  // namespace rigforge::armature_detail
