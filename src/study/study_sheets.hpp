#pragma once

// The pictures of a study's cells: a contact sheet of each result and its thumbnail.

#include <string>

#include "rigforge/core/character.hpp"
#include "rigforge/core/result.hpp"
#include "rigforge/render/image.hpp"
#include "rigforge/study/study_results.hpp"

namespace rigforge::study {

// A sheet's picture scaled down (box filter) to at most `maxWidth` pixels wide; unchanged when narrower.
RgbaImage shrinkImage(const RgbaImage& image, int maxWidth);

// What one cell's sheet shows: the source playing beside the result (retarget), or the rigged character at
// rest (rig, `source` null).
struct CellSheet {
  const Character* source = nullptr;  // retarget: the motion's character
  std::string sourceClip;             // its clip's name
  std::string frames;                 // FrameSelection text; "" for about 12 frames
};

// Renders `cell`'s sheet from its output file into <reportFolder>/<cell folder>/sheet.png and thumb.png and
// sets cell.sheet and cell.thumbnail. Needs a current OpenGL context (HeadlessContext) on this thread.
Status renderCellSheet(const CellSheet& sheet, const std::string& reportFolder, StudyCellResult& cell);

}  // namespace rigforge::study
