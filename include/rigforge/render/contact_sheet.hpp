#pragma once

#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "rigforge/core/character.hpp"
#include "rigforge/core/result.hpp"
#include "rigforge/render/camera.hpp"
#include "rigforge/render/image.hpp"

namespace rigforge {

// Frames of a clip, counted from 0 at the clip's start time at the clip's own frame rate.
struct FrameSelection {
  int first = 0;
  int last = 0;  // inclusive
  int step = 1;  // ≥ 1
};

// Parses `a:b:step`, `a:b` (about 12 frames between a and b) or `a` against a clip of `frameCount` frames
// (frame numbers 0 … frameCount − 1). An empty text picks about 12 frames spread over the whole clip.
// Fails (kUsage) on anything else, saying what was expected and what was found.
Result<FrameSelection> parseFrameSelection(std::string_view text, int frameCount);

// A ball drawn on one joint while the clip's time is within [start, end]: a planted foot, a pinned hand.
struct JointMarkerSpan {
  int joint = -1;                             // joint index in the subject's first skeleton
  float start = 0.0f;                         // seconds, clip time
  float end = 0.0f;                           // seconds, clip time (inclusive)
  float radius = 0.03f;                       // metres
  Vec4 color = Vec4(1.0f, 0.2f, 0.8f, 1.0f);  // display RGBA
};

// One column of a contact sheet: a character, the clip to play, a short label and the markers to show.
struct SheetSubject {
  const Character* character = nullptr;
  std::string clip;   // clip name; empty for the first clip (the rest pose when there is none)
  std::string label;  // drawn in each of its cells, e.g. the file's stem
  std::vector<JointMarkerSpan> markers;  // drawn in the cells whose time they cover
};

// How a contact sheet looks.
struct ContactSheetOptions {
  std::string frames;  // FrameSelection text, empty for the default spread
  ViewKind view = ViewKind::kFront;
  int cellWidth = 256;       // pixels per cell
  int cellHeight = 256;      // pixels per cell
  int columns = 4;           // frames per row (each frame is one cell per subject, side by side)
  int samples = 4;           // multisampling per pixel
  std::string weightsJoint;  // heat map of this joint's weights on every subject, or empty
};

// Renders a grid of frames of the first subject's clip (frame numbers and times from its frame rate); every
// other subject is drawn beside it at the same time from its clip's start (`--compare`), so the sheet is
// columns × subjects cells wide. One camera framed on the bounding box of every subject over all selected
// frames serves all cells; each cell is labelled with its frame number and the subject's label. Each
// subject stands on its own floor, drawn moved so that every floor is the one grid's: a character's floor
// is the lowest vertex of its rest pose (the floor the retargeter plants feet on, so a foot above it or
// through it shows) when that lies within a quarter of the figure's height of the figure drawn, else (a rest
// pose that hangs elsewhere, and a bare skeleton) y = 0 or below the lowest point drawn. Needs a
// current OpenGL 3.3 context (HeadlessContext). Fails on an unknown clip, a bad frame selection or an unknown
// joint.
Result<RgbaImage> renderContactSheet(std::span<const SheetSubject> subjects,
                                     const ContactSheetOptions& options);

}  // namespace rigforge
