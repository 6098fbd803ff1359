#include <imgui.h>

#include "panels.hpp"
#include "studio_actions.hpp"

namespace rigforge::studio {

void drawMenuBar(StudioSession& session) {
  if (!ImGui::BeginMainMenuBar()) return;
  if (ImGui::BeginMenu("File")) {
    if (ImGui::MenuItem("Open...", "Ctrl+O")) session.openPrompt = {true, session.preferences.lastFolder};
    if (ImGui::BeginMenu("Open Recent", !session.preferences.recentFiles.empty())) {
      for (const std::string& path : session.preferences.recentFiles) {
        if (ImGui::MenuItem(path.c_str())) {
          const std::string chosen = path;  // opening reorders the list being drawn
          (void)openFile(session, chosen);
          break;
        }
      }
      ImGui::EndMenu();
    }
    const bool canExport =
        !session.document.selection.empty() || session.document.primary != editor::kNoCharacter;
    if (ImGui::MenuItem("Export Selected...", "Ctrl+E", false, canExport)) {
      session.exportPrompt = {
          true, session.preferences.lastFolder.empty() ? "" : session.preferences.lastFolder + "/"};
    }
    ImGui::Separator();
    if (ImGui::MenuItem("Quit", "Ctrl+Q")) session.quitAsked = true;
    ImGui::EndMenu();
  }
  if (ImGui::BeginMenu("Edit")) {
    const std::string undoLabel = "Undo " + session.history.undoLabel();
    const std::string redoLabel = "Redo " + session.history.redoLabel();
    if (ImGui::MenuItem(undoLabel.c_str(), "Ctrl+Z", false, session.history.canUndo())) (void)undo(session);
    if (ImGui::MenuItem(redoLabel.c_str(), "Ctrl+Shift+Z", false, session.history.canRedo()))
      (void)redo(session);
    ImGui::EndMenu();
  }
  if (ImGui::BeginMenu("View")) {
    if (ImGui::MenuItem("Front", "Numpad 1")) snapView(session, editor::SnapView::kFront, false);
    if (ImGui::MenuItem("Back", "Ctrl+Numpad 1")) snapView(session, editor::SnapView::kFront, true);
    if (ImGui::MenuItem("Right", "Numpad 3")) snapView(session, editor::SnapView::kRight, false);
    if (ImGui::MenuItem("Left", "Ctrl+Numpad 3")) snapView(session, editor::SnapView::kRight, true);
    if (ImGui::MenuItem("Top", "Numpad 7")) snapView(session, editor::SnapView::kTop, false);
    if (ImGui::MenuItem("Bottom", "Ctrl+Numpad 7")) snapView(session, editor::SnapView::kTop, true);
    ImGui::Separator();
    ImGui::MenuItem("Orthographic", "Numpad 5", &session.camera.orthographic);
    if (ImGui::MenuItem("Frame Selected", "Numpad .")) frameSelection(session);
    if (ImGui::MenuItem("Frame All", "Home")) frameAll(session);
    ImGui::EndMenu();
  }
  if (session.job) {
    // The job in progress at the bar's right end, with its stage and a way to stop it.
    const std::string text = session.job->label() + "  " + session.job->stage();
    const float width = ImGui::CalcTextSize(text.c_str()).x + 260.0f;
    ImGui::SetCursorPosX(ImGui::GetWindowWidth() - width);
    ImGui::TextUnformatted(text.c_str());
    ImGui::SetNextItemWidth(160.0f);
    ImGui::ProgressBar(session.job->fraction(), ImVec2(160.0f, 0.0f));
    if (ImGui::SmallButton(session.job->cancelRequested() ? "Cancelling" : "Cancel")) session.job->cancel();
  }
  ImGui::EndMainMenuBar();
}

}  // namespace rigforge::studio
