#include <imgui.h>

#include <algorithm>

#include "panels.hpp"

namespace rigforge::studio {
namespace {

constexpr float kMinimumPanel = 120.0f;  // pixels every panel keeps
constexpr float kBorderGrip = 4.0f;      // pixels either side of a border that grab it

}  // namespace

StudioFrameLayout arrangePanels(const StudioLayout& layout, float windowWidth, float windowHeight,
                                float menuBarHeight) {
  const float bodyHeight = std::max(windowHeight - menuBarHeight, 2.0f * kMinimumPanel);
  const float left =
      std::clamp(layout.outlinerWidth, kMinimumPanel, std::max(kMinimumPanel, windowWidth / 3.0f));
  const float right =
      std::clamp(layout.inspectorWidth, kMinimumPanel, std::max(kMinimumPanel, windowWidth / 3.0f));
  const float bottom =
      std::clamp(layout.sequencerHeight, kMinimumPanel, std::max(kMinimumPanel, bodyHeight / 2.0f));
  const float middleWidth = std::max(windowWidth - left - right, kMinimumPanel);
  StudioFrameLayout frame;
  frame.outliner = {0.0f, menuBarHeight, left, bodyHeight};
  frame.inspector = {windowWidth - right, menuBarHeight, right, bodyHeight};
  frame.viewport = {left, menuBarHeight, middleWidth, bodyHeight - bottom};
  const float sequencerWidth = std::round(0.62f * middleWidth);
  frame.sequencer = {left, menuBarHeight + bodyHeight - bottom, sequencerWidth, bottom};
  frame.log = {left + sequencerWidth, menuBarHeight + bodyHeight - bottom, middleWidth - sequencerWidth,
               bottom};
  return frame;
}

void dragPanelBorders(StudioSession& session, const StudioFrameLayout& frame) {
  ImGuiIO& io = ImGui::GetIO();
  const ImVec2 mouse = io.MousePos;
  const bool inBody = mouse.y >= frame.outliner.y;
  const bool nearLeft = inBody && std::abs(mouse.x - (frame.outliner.x + frame.outliner.width)) < kBorderGrip;
  const bool nearRight = inBody && std::abs(mouse.x - frame.inspector.x) < kBorderGrip;
  const bool nearBottom = mouse.x > frame.viewport.x && mouse.x < frame.viewport.x + frame.viewport.width &&
                          std::abs(mouse.y - frame.sequencer.y) < kBorderGrip;
  StudioLayout& layout = session.layout;
  if (nearLeft || nearRight) ImGui::SetMouseCursor(ImGuiMouseCursor_ResizeEW);
  if (nearBottom) ImGui::SetMouseCursor(ImGuiMouseCursor_ResizeNS);
  if (ImGui::IsMouseClicked(ImGuiMouseButton_Left)) {
    session.draggedBorder = nearLeft ? 1 : nearRight ? 2 : nearBottom ? 3 : 0;
  }
  if (!ImGui::IsMouseDown(ImGuiMouseButton_Left)) session.draggedBorder = 0;
  if (session.draggedBorder == 1) layout.outlinerWidth += io.MouseDelta.x;
  if (session.draggedBorder == 2) layout.inspectorWidth -= io.MouseDelta.x;
  if (session.draggedBorder == 3) layout.sequencerHeight -= io.MouseDelta.y;
}

}  // namespace rigforge::studio
