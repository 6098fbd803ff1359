#include "rigforge/render/headless_context.hpp"

#include <EGL/egl.h>
#include <EGL/eglext.h>

#include <cstdio>
#include <cstring>

#include "gl.hpp"

namespace rigforge {

namespace {

std::string eglErrorText(const char* call) {
  char text[96];
  std::snprintf(text, sizeof text, "%s failed with EGL error 0x%04X", call,
                static_cast<unsigned>(eglGetError()));
  return text;
}

Error unsupported(const std::string& expected, const std::string& found) {
  return makeError(ErrorCode::kUnsupported, "expected " + expected + ", found " + found);
}

bool hasExtension(const char* list, const char* name) {
  if (list == nullptr) return false;
  const size_t length = std::strlen(name);
  for (const char* at = std::strstr(list, name); at != nullptr; at = std::strstr(at + 1, name)) {
    if ((at == list || at[-1] == ' ') && (at[length] == ' ' || at[length] == '\0')) return true;
  }
  return false;
}

}  // namespace

Result<std::unique_ptr<HeadlessContext>> HeadlessContext::create() {
  const char* clientExtensions = eglQueryString(EGL_NO_DISPLAY, EGL_EXTENSIONS);
  if (!hasExtension(clientExtensions, "EGL_MESA_platform_surfaceless")) {
    return unsupported(
        "libEGL with the EGL_MESA_platform_surfaceless platform (Debian libegl1, libegl-mesa0)",
        clientExtensions == nullptr ? "no EGL client extensions" : "no surfaceless platform");
  }
  const auto getPlatformDisplay =
      reinterpret_cast<PFNEGLGETPLATFORMDISPLAYEXTPROC>(eglGetProcAddress("eglGetPlatformDisplayEXT"));
  if (getPlatformDisplay == nullptr) {
    return unsupported("eglGetPlatformDisplayEXT (EGL_EXT_platform_base)", "no such entry point");
  }
  EGLDisplay display = getPlatformDisplay(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, nullptr);
  if (display == EGL_NO_DISPLAY) {
    return unsupported("a surfaceless EGL display", eglErrorText("eglGetPlatformDisplayEXT"));
  }
  EGLint major = 0;
  EGLint minor = 0;
  if (eglInitialize(display, &major, &minor) == EGL_FALSE) {
    return unsupported("an EGL driver for the surfaceless display (Debian libegl-mesa0, libgl1-mesa-dri)",
                       eglErrorText("eglInitialize"));
  }
  std::unique_ptr<HeadlessContext> context(new HeadlessContext);
  context->display_ = display;
  if (eglBindAPI(EGL_OPENGL_API) == EGL_FALSE) {
    return unsupported("desktop OpenGL through EGL", eglErrorText("eglBindAPI"));
  }
  const EGLint configAttributes[] = {EGL_SURFACE_TYPE, 0, EGL_RENDERABLE_TYPE, EGL_OPENGL_BIT, EGL_NONE};
  EGLConfig config = nullptr;
  EGLint configCount = 0;
  if (eglChooseConfig(display, configAttributes, &config, 1, &configCount) == EGL_FALSE || configCount == 0) {
    config = EGL_NO_CONFIG_KHR;
  }
  const EGLint contextAttributes[] = {EGL_CONTEXT_MAJOR_VERSION,
                                      3,
                                      EGL_CONTEXT_MINOR_VERSION,
                                      3,
                                      EGL_CONTEXT_OPENGL_PROFILE_MASK,
                                      EGL_CONTEXT_OPENGL_CORE_PROFILE_BIT,
                                      EGL_NONE};
  EGLContext eglContext = eglCreateContext(display, config, EGL_NO_CONTEXT, contextAttributes);
  if (eglContext == EGL_NO_CONTEXT) {
    return unsupported("an OpenGL 3.3 core context", eglErrorText("eglCreateContext"));
  }
  context->context_ = eglContext;
  if (eglMakeCurrent(display, EGL_NO_SURFACE, EGL_NO_SURFACE, eglContext) == EGL_FALSE) {
    return unsupported("a current context without a surface (EGL_KHR_surfaceless_context)",
                       eglErrorText("eglMakeCurrent"));
  }
  GLint glMajor = 0;
  GLint glMinor = 0;
  glGetIntegerv(GL_MAJOR_VERSION, &glMajor);
  glGetIntegerv(GL_MINOR_VERSION, &glMinor);
  if (glMajor * 10 + glMinor < 33) {
    return unsupported("OpenGL 3.3 or newer",
                       "OpenGL " + std::to_string(glMajor) + "." + std::to_string(glMinor));
  }
  const auto* renderer = reinterpret_cast<const char*>(glGetString(GL_RENDERER));
  const auto* version = reinterpret_cast<const char*>(glGetString(GL_VERSION));
  context->description_ = std::string(renderer != nullptr ? renderer : "?") + ", " +
                          std::string(version != nullptr ? version : "?");
  return context;
}

HeadlessContext::~HeadlessContext() {
  if (display_ == nullptr) return;
  eglMakeCurrent(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
  if (context_ != nullptr) eglDestroyContext(display_, context_);
  eglTerminate(display_);
  eglReleaseThread();
}

}  // namespace rigforge
