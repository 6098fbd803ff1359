#include <imgui.h>

#include <algorithm>
#include <cmath>

#include "panels.hpp"
#include "rigforge/render/camera.hpp"
#include "studio_actions.hpp"
#include "studio_viewport_tools.hpp"

namespace rigforge::studio {
namespace {

constexpr float kOrbitRadiansPerPixel = 0.008f;

// The render layer's camera for the editor's orbit camera, with near and far planes around the scene.
Camera viewportCamera(const StudioSession& session) {
  const editor::OrbitCamera& orbit = session.camera;
  const float aspect = static_cast<float>(session.viewportWidth) / static_cast<float>(session.viewportHeight);
  const Eigen::AlignedBox3f box = session.viewport.bounds();
  const float sceneSize = box.isEmpty() ? 4.0f : box.diagonal().norm() + 4.0f;
  Camera camera;
  camera.view = orbit.view();
  camera.projection =
      orbit.projection(aspect, std::max(0.01f, 0.002f * orbit.distance), orbit.distance + 4.0f * sceneSize);
  camera.eye = orbit.eye();
  camera.orthographic = orbit.orthographic;
  return camera;
}

// Blender's header text for the view: which side it looks from and the projection.
const char* viewportViewName(const editor::OrbitCamera& camera) {
  constexpr float kEps = 1e-3f;
  const float halfPi = 1.5707963f;
  if (std::abs(camera.pitch - halfPi) < kEps) return "Top";
  if (std::abs(camera.pitch + halfPi) < kEps) return "Bottom";
  if (std::abs(camera.pitch) < kEps) {
    const float yaw = std::remainder(camera.yaw, 2.0f * 3.14159265f);
    if (std::abs(yaw) < kEps) return "Front";
    if (std::abs(yaw - halfPi) < kEps) return "Right";
    if (std::abs(yaw + halfPi) < kEps) return "Left";
    if (std::abs(std::abs(yaw) - 3.14159265f) < kEps) return "Back";
  }
  return "User";
}

void viewportHandleMouse(StudioSession& session) {
  ImGuiIO& io = ImGui::GetIO();
  const bool orbitDrag = ImGui::IsMouseDragging(ImGuiMouseButton_Middle, 0.0f) ||
                         (io.KeyAlt && ImGui::IsMouseDragging(ImGuiMouseButton_Left, 0.0f));
  if (orbitDrag && (io.MouseDelta.x != 0.0f || io.MouseDelta.y != 0.0f)) {
    if (io.KeyShift) {
      session.camera.pan(io.MouseDelta.x, io.MouseDelta.y, session.viewportHeight);
    } else if (io.KeyCtrl) {
      session.camera.zoom(-io.MouseDelta.y * 0.05f);
    } else {
      session.camera.orbit(-io.MouseDelta.x * kOrbitRadiansPerPixel, io.MouseDelta.y * kOrbitRadiansPerPixel);
    }
  }
  if (io.MouseWheel != 0.0f) session.camera.zoom(io.MouseWheel);
  const Vec2 pixel(session.pointer.x, session.pointer.y);
  if (ImGui::IsMouseClicked(ImGuiMouseButton_Left) && !io.KeyAlt)
    session.toolPressed = pressTool(session, pixel);
  if (session.toolPressed && ImGui::IsMouseDown(ImGuiMouseButton_Left) &&
      (io.MouseDelta.x != 0.0f || io.MouseDelta.y != 0.0f)) {
    dragTool(session, pixel);
  }
  if (ImGui::IsMouseReleased(ImGuiMouseButton_Left)) {
    const bool clicked =
        !io.KeyAlt && !session.toolPressed &&
        io.MouseDragMaxDistanceSqr[ImGuiMouseButton_Left] < io.MouseDragThreshold * io.MouseDragThreshold;
    releaseTool(session);
    session.toolPressed = false;
    if (clicked) {
      if (Status status = selectAt(session, session.pointer.x, session.pointer.y); !status) {
        session.log.error(status.error().toString());
      }
    }
  }
}

// The tool buttons over the picture's top-left corner: the gizmo's mode and axes.
void viewportToolBar(StudioSession& session, const ImVec2& origin) {
  ImGui::SetCursorScreenPos(ImVec2(origin.x + 8.0f, origin.y + 28.0f));
  ViewportTools& tools = session.tools;
  const auto modeButton = [&](const char* label, editor::GizmoMode mode) {
    const bool on = tools.gizmoShown && tools.gizmoMode == mode;
    if (on) ImGui::PushStyleColor(ImGuiCol_Button, ImGui::GetStyleColorVec4(ImGuiCol_ButtonActive));
    if (ImGui::SmallButton(label)) {
      tools.gizmoShown = !on;
      tools.gizmoMode = mode;
    }
    if (on) ImGui::PopStyleColor();
    ImGui::SameLine();
  };
  modeButton("Move (G)", editor::GizmoMode::kTranslate);
  modeButton("Rotate (R)", editor::GizmoMode::kRotate);
  modeButton("Scale (S)", editor::GizmoMode::kScale);
  if (ImGui::SmallButton(tools.gizmoSpace == editor::GizmoSpace::kWorld ? "World" : "Local")) {
    tools.gizmoSpace = tools.gizmoSpace == editor::GizmoSpace::kWorld ? editor::GizmoSpace::kLocal
                                                                      : editor::GizmoSpace::kWorld;
  }
}

}  // namespace

void drawViewport(StudioSession& session, ViewportTarget& gpu, const PanelRect& rect) {
  ImGui::SetNextWindowPos(ImVec2(rect.x, rect.y));
  ImGui::SetNextWindowSize(ImVec2(rect.width, rect.height));
  ImGui::PushStyleVar(ImGuiStyleVar_WindowPadding, ImVec2(0.0f, 0.0f));
  ImGui::Begin("Viewport", nullptr,
               ImGuiWindowFlags_NoTitleBar | ImGuiWindowFlags_NoResize | ImGuiWindowFlags_NoMove |
                   ImGuiWindowFlags_NoScrollbar | ImGuiWindowFlags_NoScrollWithMouse |
                   ImGuiWindowFlags_NoBringToFrontOnFocus);
  ImGui::PopStyleVar();
  const ImVec2 origin = ImGui::GetCursorScreenPos();
  const ImVec2 size = ImGui::GetContentRegionAvail();
  session.viewportWidth = std::max(1, static_cast<int>(size.x));
  session.viewportHeight = std::max(1, static_cast<int>(size.y));
  session.viewportOrigin[0] = origin.x;
  session.viewportOrigin[1] = origin.y;

  ImGui::InvisibleButton(
      "viewport-picture",
      ImVec2(static_cast<float>(session.viewportWidth), static_cast<float>(session.viewportHeight)),
      ImGuiButtonFlags_MouseButtonLeft | ImGuiButtonFlags_MouseButtonMiddle |
          ImGuiButtonFlags_MouseButtonRight);
  const bool hovered = ImGui::IsItemHovered();
  const bool active = ImGui::IsItemActive();
  const ImVec2 mouse = ImGui::GetIO().MousePos;
  if (hovered || active) {
    session.pointer.x = mouse.x - origin.x;
    session.pointer.y = mouse.y - origin.y;
    if (!session.toolPressed) hoverTools(session, Vec2(session.pointer.x, session.pointer.y));
    viewportHandleMouse(session);
    // While a clip plays the meshes move every frame: the hover then looks for joints only (a mesh pick would
    // refit every mesh's hierarchy each frame); a click still picks meshes.
    const editor::Ray ray = session.camera.rayThrough(session.pointer.x, session.pointer.y,
                                                      session.viewportWidth, session.viewportHeight);
    if (session.playback.playing) {
      const editor::JointPick joint = session.viewport.pickJoint(ray);
      session.highlights.hover =
          joint.hit() ? editor::Selection{joint.character, joint.joint} : editor::Selection{};
    } else {
      session.highlights.hover = pickAt(session, ray);
    }
  } else {
    session.highlights.hover = {};
  }

  updateViewport(session);
  if (!gpu.target || gpu.target->width() != session.viewportWidth ||
      gpu.target->height() != session.viewportHeight) {
    gpu.target.reset();
    Result<std::unique_ptr<OffscreenTarget>> target =
        OffscreenTarget::create(session.viewportWidth, session.viewportHeight, 4);
    if (target) gpu.target = std::move(*target);
  }
  if (gpu.target) {
    gpu.target->bind();
    gpu.renderer->draw(session.viewport.scene(), viewportCamera(session), session.viewportWidth,
                       session.viewportHeight);
    const unsigned texture = gpu.target->resolve();
    ImDrawList* draw = ImGui::GetWindowDrawList();
    draw->AddImage(reinterpret_cast<ImTextureID>(static_cast<intptr_t>(texture)), origin,
                   ImVec2(origin.x + size.x, origin.y + size.y), ImVec2(0.0f, 1.0f), ImVec2(1.0f, 0.0f));
    std::string header = std::string(viewportViewName(session.camera)) +
                         (session.camera.orthographic ? " Orthographic" : " Perspective");
    draw->AddText(ImVec2(origin.x + 10.0f, origin.y + 8.0f), IM_COL32(230, 230, 230, 255), header.c_str());
    drawViewportTools(session, *draw, origin);
    viewportToolBar(session, origin);
  }
  ImGui::End();
}

}  // namespace rigforge::studio
