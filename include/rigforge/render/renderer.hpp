#pragma once

#include <memory>

#include "rigforge/core/result.hpp"
#include "rigforge/render/camera.hpp"
#include "rigforge/render/scene.hpp"

namespace rigforge {

// Draws a Scene with OpenGL 3.3 core into whatever framebuffer is bound (an OffscreenTarget headless, a
// window in the editor): the ground grid and axes, the meshes with two-sided Lambert shading from a
// headlight, then, over them, the skeletons' bones and joints and the markers. It owns its shader programs
// and vertex buffers (re-filled every draw) and nothing of the platform; it needs a current context for its
// whole life.
class Renderer {
 public:
  // Compiles the shaders; the error carries the driver's log.
  static Result<std::unique_ptr<Renderer>> create();

  ~Renderer();
  Renderer(const Renderer&) = delete;
  Renderer& operator=(const Renderer&) = delete;

  // Clears the bound framebuffer's viewport of `width` × `height` pixels and draws `scene` seen by `camera`.
  void draw(const Scene& scene, const Camera& camera, int width, int height);

 private:
  struct Impl;
  explicit Renderer(std::unique_ptr<Impl> impl);
  std::unique_ptr<Impl> impl_;
};

}  // namespace rigforge
