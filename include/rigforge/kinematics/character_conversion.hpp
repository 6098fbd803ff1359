#pragma once

// What `rigforge convert` and a batch's convert jobs do to a character between loading and saving.

#include <string>

#include "rigforge/core/character.hpp"
#include "rigforge/core/result.hpp"

namespace rigforge {

// The changes a conversion makes, each off by default.
struct CharacterConversion {
  std::string clip;    // keep only the clip of this name; empty keeps every clip
  float scale = 1.0f;  // uniform scale after the importer's unit conversion (> 0, finite)
  float fps = 0.0f;    // resample every clip at this rate, frames per second; 0 keeps the keys
};

// Applies `conversion` to `character`: the clip kept, the scale, the resampling, in that order. Errors
// (kUsage) name `file`: a clip name the character does not have (the message lists those it has), a scale
// that is not a positive finite number, a negative or non-finite rate.
Status convertCharacter(Character& character, const CharacterConversion& conversion, const std::string& file);

}  // namespace rigforge
