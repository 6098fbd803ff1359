#include "studio_app.hpp"

#include <GLFW/glfw3.h>
#include <imgui.h>
#include <imgui_impl_glfw.h>
#include <imgui_impl_opengl3.h>

#include <cfloat>
#include <cstdio>
#include <cstring>
#include <memory>
#include <optional>

#include "panels.hpp"
#include "rigforge/document/atomic_file.hpp"
#include "rigforge/render/image.hpp"
#include "studio_actions.hpp"
#include "studio_jobs.hpp"
#include "studio_script.hpp"

namespace rigforge::studio {
namespace {

constexpr int kFramesAfterEvent = 3;  // ImGui settles hover and layout within a few frames of any input

void studioGlfwError(int code, const char* message) {
  std::fprintf(stderr, "rigforge-studio: GLFW %d: %s\n", code, message);
}

// Files dropped on the window, opened at the start of the next frame.
void studioDrop(GLFWwindow* window, int count, const char** paths) {
  auto* session = static_cast<StudioSession*>(glfwGetWindowUserPointer(window));
  for (int i = 0; i < count; ++i) session->droppedFiles.emplace_back(paths[i]);
}

Status studioCapture(GLFWwindow* window, const std::string& path) {
  int width = 0;
  int height = 0;
  glfwGetFramebufferSize(window, &width, &height);
  RgbaImage image;
  image.width = width;
  image.height = height;
  std::vector<std::uint8_t> bottomUp(static_cast<size_t>(width) * height * 4);
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glReadBuffer(GL_BACK);
  glReadPixels(0, 0, width, height, GL_RGBA, GL_UNSIGNED_BYTE, bottomUp.data());
  image.pixels.resize(bottomUp.size());
  const size_t row = static_cast<size_t>(width) * 4;
  for (int y = 0; y < height; ++y) {
    std::memcpy(image.pixels.data() + y * row, bottomUp.data() + (height - 1 - y) * row, row);
  }
  for (size_t p = 3; p < image.pixels.size(); p += 4) image.pixels[p] = 255;
  return savePng(image, path);
}

// One frame of the whole window: panels, the viewport's picture, ImGui's draw data.
void studioFrame(StudioSession& session, ViewportTarget& gpu, GLFWwindow* window, bool scripted) {
  ImGui_ImplOpenGL3_NewFrame();
  ImGui_ImplGlfw_NewFrame();
  // A scripted run is driven by its actions alone: the X server's pointer (in the middle of the screen) must
  // not hover or click anything.
  if (scripted) ImGui::GetIO().MousePos = ImVec2(-FLT_MAX, -FLT_MAX);
  ImGui::NewFrame();
  drawMenuBar(session);
  const ImGuiIO& io = ImGui::GetIO();
  const StudioFrameLayout frame =
      arrangePanels(session.layout, io.DisplaySize.x, io.DisplaySize.y, ImGui::GetFrameHeight());
  dragPanelBorders(session, frame);
  drawOutliner(session, frame.outliner);
  drawViewport(session, gpu, frame.viewport);
  drawInspector(session, frame.inspector);
  drawSequencer(session, frame.sequencer);
  drawLog(session, frame.log);
  drawDialogs(session);
  handleShortcuts(session);
  ImGui::Render();
  int width = 0;
  int height = 0;
  glfwGetFramebufferSize(window, &width, &height);
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
  glViewport(0, 0, width, height);
  glClearColor(0.1f, 0.1f, 0.11f, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT);
  ImGui_ImplOpenGL3_RenderDrawData(ImGui::GetDrawData());
}

}  // namespace

int runStudio(const StudioOptions& options) {
  StudioSession session;
  session.preferencesPath = options.preferencesPath.empty()     ? editor::defaultPreferencesPath()
                            : options.preferencesPath == "none" ? ""
                                                                : options.preferencesPath;
  if (!session.preferencesPath.empty()) {
    Result<editor::Preferences> preferences = editor::loadPreferences(session.preferencesPath);
    if (preferences) {
      session.preferences = *preferences;
    } else {
      session.log.warning(preferences.error().toString() + " (using the defaults)");
    }
  }
  session.camera.fovY = session.preferences.cameraFovY;
  session.camera.orthographic = session.preferences.orthographic;
  session.playback.speed = session.preferences.playbackSpeed;
  session.playback.loop = session.preferences.loop;

  std::optional<StudioScript> script;
  if (!options.scriptPath.empty()) {
    Result<StudioScript> loaded = StudioScript::load(options.scriptPath);
    if (!loaded) {
      std::fprintf(stderr, "rigforge-studio: %s\n", loaded.error().toString().c_str());
      return 1;
    }
    script = std::move(*loaded);
  }

  glfwSetErrorCallback(studioGlfwError);
  if (!glfwInit()) {
    std::fprintf(stderr, "rigforge-studio: expected a display to open a window on (is DISPLAY set?)\n");
    return 1;
  }
  glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, 3);
  glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, 3);
  glfwWindowHint(GLFW_OPENGL_PROFILE, GLFW_OPENGL_CORE_PROFILE);
  glfwWindowHint(GLFW_OPENGL_FORWARD_COMPAT, GLFW_TRUE);
  const int width = options.width > 0 ? options.width : session.preferences.windowWidth;
  const int height = options.height > 0 ? options.height : session.preferences.windowHeight;
  GLFWwindow* window = glfwCreateWindow(width, height, "RigForge Studio", nullptr, nullptr);
  if (window == nullptr) {
    std::fprintf(stderr, "rigforge-studio: expected an OpenGL 3.3 core context, found none\n");
    glfwTerminate();
    return 1;
  }
  glfwMakeContextCurrent(window);
  glfwSwapInterval(script ? 0 : 1);
  glfwSetWindowUserPointer(window, &session);
  glfwSetDropCallback(window, studioDrop);

  Result<std::unique_ptr<Renderer>> renderer = Renderer::create();
  if (!renderer) {
    std::fprintf(stderr, "rigforge-studio: %s\n", renderer.error().toString().c_str());
    glfwDestroyWindow(window);
    glfwTerminate();
    return 1;
  }
  ViewportTarget gpu;
  gpu.renderer = renderer->get();

  IMGUI_CHECKVERSION();
  ImGui::CreateContext();
  ImGui::GetIO().IniFilename = nullptr;  // the layout is fixed; the preferences keep what is kept
  ImGui::StyleColorsDark();
  ImGui_ImplGlfw_InitForOpenGL(window, true);
  ImGui_ImplOpenGL3_Init("#version 330 core");

  for (const std::string& file : options.files) (void)openFile(session, file);

  int exitCode = 0;
  int framesToDraw = kFramesAfterEvent;
  std::string pendingShot;
  int shotDelay = 0;
  double lastTime = glfwGetTime();
  while (true) {
    const bool busy = script.has_value() || session.playback.playing || framesToDraw > 0 ||
                      !pendingShot.empty() || jobRunning(session);
    if (busy) {
      glfwPollEvents();
    } else {
      glfwWaitEvents();
      framesToDraw = kFramesAfterEvent;
    }
    if (framesToDraw > 0) --framesToDraw;
    const double now = glfwGetTime();
    const TimelineRange range = timelineRange(session);
    // A scripted run is deterministic: its time moves only by its actions ("play-for"), never by the clock.
    if (options.scriptPath.empty())
      session.playback.advance(static_cast<float>(now - lastTime), range.start, range.end);
    lastTime = now;

    pollJob(session);
    for (const std::string& file : session.droppedFiles) (void)openFile(session, file);
    session.droppedFiles.clear();
    if (script && pendingShot.empty()) {
      if (script->finished() && !jobRunning(session)) {
        if (!script->status()) {
          std::fprintf(stderr, "rigforge-studio: %s\n", script->status().error().toString().c_str());
          exitCode = 1;
        } else if (session.jobFailed) {
          std::fprintf(stderr,
                       "rigforge-studio: %s: the background job of the last action failed (see the log)\n",
                       options.scriptPath.c_str());
          exitCode = 1;
        }
        pendingShot = options.screenshotPath.empty() ? "-" : options.screenshotPath;
        shotDelay = 2;
        script.reset();
      } else {
        const ScriptEffect effect = script->step(session);
        if (!effect.screenshotPath.empty()) {
          pendingShot = effect.screenshotPath;
          shotDelay = 2;
        }
      }
    } else if (!script && options.scriptPath.empty() && !options.screenshotPath.empty() &&
               pendingShot.empty() && exitCode == 0 && !session.screenshotTaken) {
      pendingShot = options.screenshotPath;
      shotDelay = 3;
    }

    studioFrame(session, gpu, window, !options.scriptPath.empty());
    runPending(session);
    if (!pendingShot.empty() && shotDelay-- <= 0) {
      if (pendingShot != "-") {
        if (Status status = studioCapture(window, pendingShot); !status) {
          std::fprintf(stderr, "rigforge-studio: %s\n", status.error().toString().c_str());
          exitCode = 1;
        }
      }
      session.screenshotTaken = true;
      const bool scriptEnded = !options.scriptPath.empty() && !script.has_value();
      pendingShot.clear();
      if (scriptEnded || options.scriptPath.empty()) session.quitConfirmed = true;
    }
    glfwSwapBuffers(window);

    if (glfwWindowShouldClose(window)) {
      glfwSetWindowShouldClose(window, GLFW_FALSE);
      session.quitAsked = true;
      framesToDraw = kFramesAfterEvent;
    }
    if (session.quitConfirmed) break;
  }

  if (!options.statePath.empty()) {
    const std::string text = describeSession(session).dump(2) + "\n";
    if (Status status = writeFileAtomically(options.statePath, text); !status) {
      std::fprintf(stderr, "rigforge-studio: %s\n", status.error().toString().c_str());
      exitCode = 1;
    }
  }
  if (!session.preferencesPath.empty()) {
    glfwGetWindowSize(window, &session.preferences.windowWidth, &session.preferences.windowHeight);
    session.preferences.cameraFovY = session.camera.fovY;
    session.preferences.orthographic = session.camera.orthographic;
    session.preferences.playbackSpeed = session.playback.speed;
    session.preferences.loop = session.playback.loop;
    if (Status status = editor::savePreferences(session.preferences, session.preferencesPath); !status) {
      std::fprintf(stderr, "rigforge-studio: %s\n", status.error().toString().c_str());
    }
  }
  gpu.target.reset();
  renderer->reset();
  ImGui_ImplOpenGL3_Shutdown();
  ImGui_ImplGlfw_Shutdown();
  ImGui::DestroyContext();
  glfwDestroyWindow(window);
  glfwTerminate();
  return exitCode;
}

}  // namespace rigforge::studio
