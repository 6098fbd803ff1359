#pragma once

#include <string>

#include "rigforge/core/character.hpp"
#include "rigforge/io/options.hpp"

namespace rigforge {

// Reads a BVH motion file into a Character with one skeleton, one clip and no mesh. Any channel order and
// count per joint, `End Site` (kept as an end joint named <parent>_End), translation channels on any joint,
// CRLF or LF line ends, tabs and comments are accepted. Units and up axis are detected unless `options` sets
// them (CMU files: 0.0564 m per unit; others cm or inches; some Z-up). Errors name the line.
//
// Conventions: every ROOT, JOINT and End Site becomes one joint, in file order, with rest translation =
// OFFSET and identity rest rotation. Rotation channels are Euler angles in degrees composed in the order
// written, R = R_first · R_second · R_third (column vectors). Position channels give the joint's local
// translation: each one replaces the matching OFFSET component (as CMU files and Blender read them), the
// others keep the OFFSET's. The clip (named after the file stem) has one LINEAR key per frame at
// t = frame × frameTime: a rotation track for joints with rotation channels, a translation track for joints
// with position channels, no scale tracks. Well-formed frame lines beyond `Frames:` are ignored with a
// warning in character.source (Boxing_Toes.bvh has one); fewer lines are an error.
Result<Character> loadBvh(const std::string& path, const ImportOptions& options = {});
Result<Character> parseBvh(std::string_view text, const std::string& nameForErrors,
                           const ImportOptions& options = {});

struct BvhWriteOptions {
  int skeleton = 0;                   // which skeleton of the character
  int clip = 0;                       // which clip (-1 writes the rest pose as one frame)
  std::string rotationOrder = "ZXY";  // Euler channel order written for every joint
  float fps = 0.0f;                   // frame rate; 0 uses the clip's own key rate (30 without keys)
  float unitsPerMetre = 1.0f;         // 100 writes centimetres
};

// Writes one skeleton and one clip as BVH, atomically. The root gets 6 channels; other joints 3 rotation
// channels, plus translation channels when their translation is animated (differs from rest by more than
// 1e-6 m in some frame). BVH has no rest rotation, so OFFSET is the rest translation and each frame's full
// local rotation goes into the channels, which keeps every joint's world position. Leaf joints named *_End
// without tracks become End Sites. Frames are sampled from the clip at `fps` (by default at the mean key
// spacing of its densest track). BVH has no scale: each joint's ancestors' scale is baked into its
// translation (exact for uniform scale, the mean factor otherwise). Joint names have whitespace,
// braces, '#' and '/' replaced by '_' (made unique).
Status saveBvh(const Character& character, const std::string& path, const BvhWriteOptions& options = {});
// The text saveBvh would write; errors (bad options, an invalid skeleton or clip) carry no file.
Result<std::string> bvhToText(const Character& character, const BvhWriteOptions& options = {});

}  // namespace rigforge
