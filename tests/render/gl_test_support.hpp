#pragma once

#include <gtest/gtest.h>

#include <memory>

#include "rigforge/render/headless_context.hpp"
#include "rigforge/render/image.hpp"

namespace rigforge::testing {

// One headless context for the whole test program (EGL allows one display per process), made current on
// first use. Null, with the reason printed, where EGL is missing: GL tests then fail.
inline HeadlessContext* sharedContext() {
  static Result<std::unique_ptr<HeadlessContext>> context = HeadlessContext::create();
  if (!context.ok()) {
    ADD_FAILURE() << context.error().toString();
    return nullptr;
  }
  return context->get();
}

struct Rgb {
  int r = 0;
  int g = 0;
  int b = 0;
};

inline Rgb pixelAt(const RgbaImage& image, int x, int y) {
  const std::uint8_t* p = image.at(x, y);
  return {p[0], p[1], p[2]};
}

// True when one channel clearly dominates the two others.
inline bool isReddish(const Rgb& c) { return c.r > 150 && c.g < c.r / 2 && c.b < c.r / 2; }
inline bool isGreenish(const Rgb& c) { return c.g > 150 && c.r < c.g / 2 && c.b < c.g / 2; }
inline bool isBluish(const Rgb& c) { return c.b > 150 && c.r < c.b / 2 && c.g < (c.b * 3) / 4; }

// Number of pixels of `a` that match no pixel within one pixel of their mirror position in `b` (left/right),
// where matching means every channel is within `tolerance`: edges a pixel apart (rasterization and the
// multisample pattern are not mirror symmetric) do not count, shapes that differ do.
inline int mirrorMismatch(const RgbaImage& a, const RgbaImage& b, int tolerance) {
  const auto close = [&](const std::uint8_t* p, int x, int y) {
    if (x < 0 || y < 0 || x >= b.width || y >= b.height) return false;
    const std::uint8_t* q = b.at(x, y);
    for (int c = 0; c < 3; ++c) {
      if (std::abs(p[c] - q[c]) > tolerance) return false;
    }
    return true;
  };
  int count = 0;
  for (int y = 0; y < a.height; ++y) {
    for (int x = 0; x < a.width; ++x) {
      const std::uint8_t* p = a.at(x, y);
      const int mirrored = b.width - 1 - x;
      bool matched = false;
      for (int dy = -1; dy <= 1 && !matched; ++dy) {
        for (int dx = -1; dx <= 1 && !matched; ++dx) matched = close(p, mirrored + dx, y + dy);
      }
      count += matched ? 0 : 1;
    }
  }
  return count;
}

// Number of pixels that differ by more than `tolerance` in some channel.
inline int pixelDifference(const RgbaImage& a, const RgbaImage& b, int tolerance) {
  int count = 0;
  for (size_t i = 0; i + 3 < a.pixels.size() && i + 3 < b.pixels.size(); i += 4) {
    for (int c = 0; c < 3; ++c) {
      if (std::abs(a.pixels[i + c] - b.pixels[i + c]) > tolerance) {
        ++count;
        break;
      }
    }
  }
  return count;
}

}  // namespace rigforge::testing
