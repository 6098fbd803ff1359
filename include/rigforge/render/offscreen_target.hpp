#pragma once

#include <memory>

#include "rigforge/core/result.hpp"
#include "rigforge/render/image.hpp"

namespace rigforge {

// A framebuffer object to draw pictures into without a window: multisampled colour and depth renderbuffers,
// resolved into a single-sampled texture to read back or to show in a window. Needs a current OpenGL 3.3
// context (HeadlessContext or a window's) for its whole life.
class OffscreenTarget {
 public:
  // `samples` 1 for no multisampling (clamped to what the driver allows).
  static Result<std::unique_ptr<OffscreenTarget>> create(int width, int height, int samples = 4);

  ~OffscreenTarget();
  OffscreenTarget(const OffscreenTarget&) = delete;
  OffscreenTarget& operator=(const OffscreenTarget&) = delete;

  int width() const { return width_; }
  int height() const { return height_; }

  // Binds the framebuffer for drawing and sets the viewport to the whole target.
  void bind() const;
  // Resolves the samples into a single-sampled RGBA8 texture and returns its OpenGL name, for a window to
  // show (its rows run bottom to top, as OpenGL's). The draw framebuffer stays bound.
  unsigned resolve() const;
  // Resolves the samples and reads the picture back (rows top to bottom).
  RgbaImage read() const;

 private:
  OffscreenTarget() = default;

  int width_ = 0;
  int height_ = 0;
  unsigned drawFramebuffer_ = 0;
  unsigned colorBuffer_ = 0;
  unsigned depthBuffer_ = 0;
  unsigned resolveFramebuffer_ = 0;
  unsigned resolveTexture_ = 0;
};

}  // namespace rigforge
