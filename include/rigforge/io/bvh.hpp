#pragma once

#include <string>

#include "rigforge/core/character.hpp"
#include "rigforge/io/options.hpp"

namespace rigforge {

// Reads a BVH motion file into a Character with one skeleton, one clip and no mesh. Any channel order and
// count per joint, `End Site` (kept as an end joint named <parent>_End), translation channels on any joint,
// CRLF or LF line ends, tabs and comments are accepted. Units and up axis are detected unless `options` sets
// them (CMU files: 0.0564 m per unit; others cm or inches; some Z-up). Errors name the line.
Result<Character> readBvh(const std::string& path, const ImportOptions& options = {});
Result<Character> readBvhFromText(std::string_view text, const std::string& nameForErrors,
                                  const ImportOptions& options = {});

struct BvhWriteOptions {
  int skeleton = 0;                  // which skeleton of the character
  int clip = 0;                      // which clip (-1 writes the rest pose as one frame)
  std::string rotationOrder = "ZXY"; // Euler channel order written for every joint
  float fps = 0.0f;                  // frame rate; 0 uses the clip's own key rate (30 without keys)
  float unitsPerMetre = 1.0f;        // 100 writes centimetres
};

// Writes one skeleton and one clip as BVH, atomically. The root gets 6 channels; other joints 3 rotation
// channels, plus translation channels when their translation is animated.
Status writeBvh(const Character& character, const std::string& path, const BvhWriteOptions& options = {});
std::string writeBvhToText(const Character& character, const BvhWriteOptions& options, Status* status);

}  // namespace rigforge
