#pragma once

#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "rigforge/core/result.hpp"

namespace rigforge {

// An 8-bit RGBA picture held in memory, rows from top to bottom: what the renderer reads back, what a contact
// sheet is assembled in and what is written as PNG. Colours are display (sRGB) values.
struct RgbaImage {
  int width = 0;                     // pixels
  int height = 0;                    // pixels
  std::vector<std::uint8_t> pixels;  // width × height × 4 bytes, row 0 at the top

  static RgbaImage filled(int width, int height, std::uint32_t rgba);

  bool empty() const { return width == 0 || height == 0; }
  std::uint8_t* at(int x, int y) { return pixels.data() + 4 * (static_cast<size_t>(y) * width + x); }
  const std::uint8_t* at(int x, int y) const {
    return pixels.data() + 4 * (static_cast<size_t>(y) * width + x);
  }

  // Copies `source` with its top-left corner at (x, y), clipped to this image.
  void paste(const RgbaImage& source, int x, int y);
};

// Writes `image` as a PNG file, atomically (rigforge::writeFileAtomically).
Status savePng(const RgbaImage& image, const std::string& path);

// Reads a PNG (or any format stb_image decodes) as RGBA.
Result<RgbaImage> loadPng(const std::string& path);
// Decodes an encoded image (PNG, JPEG, BMP, TGA: what a glTF or Assimp file embeds) into RGBA8; the error
// names `nameForErrors`.
Result<RgbaImage> decodeImage(std::span<const std::uint8_t> bytes, const std::string& nameForErrors);

}  // namespace rigforge
