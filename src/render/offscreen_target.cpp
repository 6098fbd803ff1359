#include "rigforge/render/offscreen_target.hpp"

#include <algorithm>
#include <cstring>
#include <string>

#include "gl.hpp"

namespace rigforge {

Result<std::unique_ptr<OffscreenTarget>> OffscreenTarget::create(int width, int height, int samples) {
  GLint maxSize = 0;
  glGetIntegerv(GL_MAX_RENDERBUFFER_SIZE, &maxSize);
  if (width < 1 || height < 1 || width > maxSize || height > maxSize) {
    return makeError(ErrorCode::kUsage, "expected a picture size between 1×1 and " + std::to_string(maxSize) +
                                            "×" + std::to_string(maxSize) + " pixels, found " +
                                            std::to_string(width) + "×" + std::to_string(height));
  }
  GLint maxSamples = 1;
  glGetIntegerv(GL_MAX_SAMPLES, &maxSamples);
  const int sampleCount = std::clamp(samples, 1, std::max(maxSamples, 1));

  std::unique_ptr<OffscreenTarget> target(new OffscreenTarget);
  target->width_ = width;
  target->height_ = height;
  glGenRenderbuffers(1, &target->colorBuffer_);
  glBindRenderbuffer(GL_RENDERBUFFER, target->colorBuffer_);
  glRenderbufferStorageMultisample(GL_RENDERBUFFER, sampleCount, GL_RGBA8, width, height);
  glGenRenderbuffers(1, &target->depthBuffer_);
  glBindRenderbuffer(GL_RENDERBUFFER, target->depthBuffer_);
  glRenderbufferStorageMultisample(GL_RENDERBUFFER, sampleCount, GL_DEPTH_COMPONENT24, width, height);
  glGenFramebuffers(1, &target->drawFramebuffer_);
  glBindFramebuffer(GL_FRAMEBUFFER, target->drawFramebuffer_);
  glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, target->colorBuffer_);
  glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, target->depthBuffer_);
  const GLenum drawStatus = glCheckFramebufferStatus(GL_FRAMEBUFFER);

  glGenTextures(1, &target->resolveTexture_);
  glBindTexture(GL_TEXTURE_2D, target->resolveTexture_);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, width, height, 0, GL_RGBA, GL_UNSIGNED_BYTE, nullptr);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
  glBindTexture(GL_TEXTURE_2D, 0);
  glGenFramebuffers(1, &target->resolveFramebuffer_);
  glBindFramebuffer(GL_FRAMEBUFFER, target->resolveFramebuffer_);
  glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, target->resolveTexture_, 0);
  const GLenum resolveStatus = glCheckFramebufferStatus(GL_FRAMEBUFFER);
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
  glBindRenderbuffer(GL_RENDERBUFFER, 0);
  if (drawStatus != GL_FRAMEBUFFER_COMPLETE || resolveStatus != GL_FRAMEBUFFER_COMPLETE) {
    return makeError(ErrorCode::kUnsupported, "expected a complete framebuffer of " + std::to_string(width) +
                                                  "×" + std::to_string(height) + " pixels, found status " +
                                                  std::to_string(drawStatus) + "/" +
                                                  std::to_string(resolveStatus));
  }
  return target;
}

OffscreenTarget::~OffscreenTarget() {
  glDeleteFramebuffers(1, &drawFramebuffer_);
  glDeleteFramebuffers(1, &resolveFramebuffer_);
  glDeleteRenderbuffers(1, &colorBuffer_);
  glDeleteRenderbuffers(1, &depthBuffer_);
  glDeleteTextures(1, &resolveTexture_);
}

void OffscreenTarget::bind() const {
  glBindFramebuffer(GL_FRAMEBUFFER, drawFramebuffer_);
  glViewport(0, 0, width_, height_);
}

unsigned OffscreenTarget::resolve() const {
  glBindFramebuffer(GL_READ_FRAMEBUFFER, drawFramebuffer_);
  glBindFramebuffer(GL_DRAW_FRAMEBUFFER, resolveFramebuffer_);
  glBlitFramebuffer(0, 0, width_, height_, 0, 0, width_, height_, GL_COLOR_BUFFER_BIT, GL_NEAREST);
  glBindFramebuffer(GL_FRAMEBUFFER, drawFramebuffer_);
  return resolveTexture_;
}

RgbaImage OffscreenTarget::read() const {
  resolve();
  glBindFramebuffer(GL_READ_FRAMEBUFFER, resolveFramebuffer_);
  RgbaImage image;
  image.width = width_;
  image.height = height_;
  std::vector<std::uint8_t> bottomUp(static_cast<size_t>(width_) * height_ * 4);
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glReadPixels(0, 0, width_, height_, GL_RGBA, GL_UNSIGNED_BYTE, bottomUp.data());
  image.pixels.resize(bottomUp.size());
  const size_t rowBytes = static_cast<size_t>(width_) * 4;
  for (int row = 0; row < height_; ++row) {
    std::memcpy(image.pixels.data() + row * rowBytes, bottomUp.data() + (height_ - 1 - row) * rowBytes,
                rowBytes);
  }
  glBindFramebuffer(GL_FRAMEBUFFER, drawFramebuffer_);
  return image;
}

}  // namespace rigforge
