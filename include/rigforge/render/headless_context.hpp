#pragma once

#include <memory>
#include <string>

#include "rigforge/core/result.hpp"

namespace rigforge {

// An OpenGL 3.3 core context without any window, created through EGL's surfaceless platform
// (EGL_MESA_platform_surfaceless; Mesa's llvmpipe renders on the CPU where there is no GPU). It owns the EGL
// display and context and makes the context current on the creating thread; drawing goes into framebuffer
// objects (see OffscreenTarget). This is the only platform code of the render layer: the editor gives the
// Renderer a window's context instead. EGL keeps one display per process, so create at most one at a time.
class HeadlessContext {
 public:
  // Fails with kUnsupported, saying what was missing (libEGL's surfaceless platform, an EGL display, an
  // OpenGL 3.3 core context), on a machine without a usable EGL/OpenGL driver.
  static Result<std::unique_ptr<HeadlessContext>> create();

  ~HeadlessContext();
  HeadlessContext(const HeadlessContext&) = delete;
  HeadlessContext& operator=(const HeadlessContext&) = delete;

  // GL_RENDERER and GL_VERSION, e.g. "llvmpipe (LLVM 15.0.6, 256 bits), 4.5 (Core Profile) Mesa 22.3.6".
  const std::string& description() const { return description_; }

 private:
  HeadlessContext() = default;

  void* display_ = nullptr;  // EGLDisplay
  void* context_ = nullptr;  // EGLContext
  std::string description_;
};

}  // namespace rigforge
