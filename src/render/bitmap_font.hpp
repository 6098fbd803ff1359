#pragma once

#include <cstdint>
#include <string_view>

#include "rigforge/render/image.hpp"

namespace rigforge {

// A 5×7 pixel bitmap font for labelling pictures without a font library: digits, upper-case letters (lower
// case is drawn as upper case) and a few signs (space . : - _ / # ( ) = +). Unknown characters draw as a box.
inline constexpr int kGlyphWidth = 5;    // pixels, before scaling
inline constexpr int kGlyphHeight = 7;   // pixels, before scaling
inline constexpr int kGlyphAdvance = 6;  // pixels from one character to the next, before scaling

// Width in pixels of `text` drawn at `scale` (each font pixel becomes scale × scale image pixels).
int textWidth(std::string_view text, int scale);

// Draws `text` with its top-left corner at (x, y), clipped to the image, on a filled background box one font
// pixel wider on every side (`background` 0 for none). Colours are 0xRRGGBBAA.
void drawText(RgbaImage& image, int x, int y, std::string_view text, int scale, std::uint32_t color,
              std::uint32_t background = 0);

}  // namespace rigforge
