#include <imgui.h>

#include "panels.hpp"

namespace rigforge::studio {

void drawLog(StudioSession& session, const PanelRect& rect) {
  ImGui::SetNextWindowPos(ImVec2(rect.x, rect.y));
  ImGui::SetNextWindowSize(ImVec2(rect.width, rect.height));
  ImGui::Begin("Log", nullptr,
               ImGuiWindowFlags_NoResize | ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoCollapse);
  for (const editor::LogMessage& message : session.log.messages()) {
    const ImVec4 color = message.level == editor::LogLevel::kError     ? ImVec4(1.0f, 0.45f, 0.4f, 1.0f)
                         : message.level == editor::LogLevel::kWarning ? ImVec4(1.0f, 0.8f, 0.35f, 1.0f)
                                                                       : ImVec4(0.8f, 0.8f, 0.8f, 1.0f);
    ImGui::PushStyleColor(ImGuiCol_Text, color);
    ImGui::TextWrapped("%s", message.text.c_str());
    ImGui::PopStyleColor();
  }
  // Follow the newest message unless the user scrolled up to read.
  if (ImGui::GetScrollY() >= ImGui::GetScrollMaxY() - 1.0f) ImGui::SetScrollHereY(1.0f);
  ImGui::End();
}

}  // namespace rigforge::studio
