#include <GLFW/glfw3.h>
#include <imgui.h>
#include <imgui_stdlib.h>

#include <algorithm>
#include <filesystem>
#include <string>
#include <system_error>
#include <vector>

#include "panels.hpp"
#include "studio_actions.hpp"
#include "studio_retarget.hpp"

namespace rigforge::studio {
namespace {

// The folders and files of the folder a typed path is in (or is), folders first, for clicking instead of
// typing. Hidden entries are left out.
std::vector<std::filesystem::directory_entry> dialogFolderListing(const std::string& typed) {
  std::error_code error;
  std::filesystem::path folder =
      typed.empty() ? std::filesystem::current_path(error) : std::filesystem::path(typed);
  if (!std::filesystem::is_directory(folder, error)) folder = folder.parent_path();
  if (folder.empty()) folder = std::filesystem::current_path(error);
  std::vector<std::filesystem::directory_entry> entries;
  for (std::filesystem::directory_iterator it(folder, error), end; !error && it != end; it.increment(error)) {
    if (it->path().filename().string().starts_with(".")) continue;
    entries.push_back(*it);
  }
  std::sort(entries.begin(), entries.end(), [](const auto& a, const auto& b) {
    std::error_code ignored;
    const bool aFolder = a.is_directory(ignored);
    const bool bFolder = b.is_directory(ignored);
    if (aFolder != bFolder) return aFolder;
    return a.path().filename() < b.path().filename();
  });
  return entries;
}

// A path prompt with a listing to click through; returns true when the user confirmed `prompt.path`.
bool dialogPathPrompt(const char* title, const char* action, PathPrompt& prompt) {
  if (prompt.open && !ImGui::IsPopupOpen(title)) ImGui::OpenPopup(title);
  bool confirmed = false;
  ImGui::SetNextWindowSize(ImVec2(640.0f, 420.0f), ImGuiCond_Appearing);
  if (ImGui::BeginPopupModal(title, &prompt.open)) {
    if (ImGui::IsWindowAppearing()) ImGui::SetKeyboardFocusHere();
    ImGui::SetNextItemWidth(-90.0f);
    const bool entered = ImGui::InputText("##path", &prompt.path, ImGuiInputTextFlags_EnterReturnsTrue);
    ImGui::SameLine();
    confirmed = ImGui::Button(action, ImVec2(80.0f, 0.0f)) || entered;
    ImGui::BeginChild("listing", ImVec2(0.0f, -ImGui::GetFrameHeightWithSpacing()), true);
    std::error_code error;
    std::filesystem::path folder(prompt.path);
    if (!std::filesystem::is_directory(folder, error)) folder = folder.parent_path();
    if (ImGui::Selectable(".."))
      prompt.path = std::filesystem::absolute(folder, error).parent_path().string() + "/";
    for (const std::filesystem::directory_entry& entry : dialogFolderListing(prompt.path)) {
      const bool isFolder = entry.is_directory(error);
      const std::string name = entry.path().filename().string() + (isFolder ? "/" : "");
      if (ImGui::Selectable(name.c_str(), false, ImGuiSelectableFlags_AllowDoubleClick)) {
        prompt.path = entry.path().string() + (isFolder ? "/" : "");
        if (!isFolder && ImGui::IsMouseDoubleClicked(ImGuiMouseButton_Left)) confirmed = true;
      }
    }
    ImGui::EndChild();
    if (ImGui::Button("Cancel")) prompt.open = false;
    if (confirmed || !prompt.open) ImGui::CloseCurrentPopup();
    ImGui::EndPopup();
  }
  if (confirmed) prompt.open = false;
  return confirmed;
}

// Shows the gizmo in `mode`.
void showGizmo(ViewportTools& tools, editor::GizmoMode mode) {
  tools.gizmoShown = true;
  tools.gizmoMode = mode;
}

}  // namespace

void drawDialogs(StudioSession& session) {
  if (dialogPathPrompt("Open", "Open", session.openPrompt)) (void)openFile(session, session.openPrompt.path);
  if (dialogPathPrompt("Export Selected", "Export", session.exportPrompt)) {
    (void)exportSelected(session, session.exportPrompt.path);
  }
  if (dialogPathPrompt("Load Chain Map", "Load", session.loadMapPrompt)) {
    (void)loadChainMapFile(session, session.loadMapPrompt.path);
  }
  if (dialogPathPrompt("Save Chain Map", "Save", session.saveMapPrompt)) {
    (void)saveChainMapFile(session, session.saveMapPrompt.path);
  }
  if (session.quitAsked && !session.history.modified()) {
    session.quitConfirmed = true;
    return;
  }
  if (session.quitAsked && !ImGui::IsPopupOpen("Unsaved changes")) ImGui::OpenPopup("Unsaved changes");
  if (ImGui::BeginPopupModal("Unsaved changes", nullptr, ImGuiWindowFlags_AlwaysAutoResize)) {
    ImGui::Text("The document has edits that were not exported. Quit anyway?");
    if (ImGui::Button("Quit without saving")) {
      session.quitConfirmed = true;
      ImGui::CloseCurrentPopup();
    }
    ImGui::SameLine();
    if (ImGui::Button("Export first...")) {
      session.quitAsked = false;
      session.exportPrompt = {
          true, session.preferences.lastFolder.empty() ? "" : session.preferences.lastFolder + "/"};
      ImGui::CloseCurrentPopup();
    }
    ImGui::SameLine();
    if (ImGui::Button("Cancel")) {
      session.quitAsked = false;
      ImGui::CloseCurrentPopup();
    }
    ImGui::EndPopup();
  }
}

void handleShortcuts(StudioSession& session) {
  ImGuiIO& io = ImGui::GetIO();
  if (io.WantTextInput) return;
  const auto pressed = [](int key) { return ImGui::IsKeyPressed(key, false); };
  if (io.KeyCtrl && pressed(GLFW_KEY_Z)) (void)(io.KeyShift ? redo(session) : undo(session));
  if (io.KeyCtrl && pressed(GLFW_KEY_Y)) (void)redo(session);
  if (io.KeyCtrl && pressed(GLFW_KEY_O)) session.openPrompt = {true, session.preferences.lastFolder};
  if (io.KeyCtrl && pressed(GLFW_KEY_E)) session.exportPrompt = {true, session.preferences.lastFolder + "/"};
  if (io.KeyCtrl && pressed(GLFW_KEY_Q)) session.quitAsked = true;
  // ImGui 1.86 indexes keys by the backend's codes, GLFW's here.
  if (!io.KeyCtrl && pressed(GLFW_KEY_G)) showGizmo(session.tools, editor::GizmoMode::kTranslate);
  if (!io.KeyCtrl && pressed(GLFW_KEY_R)) showGizmo(session.tools, editor::GizmoMode::kRotate);
  if (!io.KeyCtrl && pressed(GLFW_KEY_S)) showGizmo(session.tools, editor::GizmoMode::kScale);
  if (pressed(GLFW_KEY_KP_1)) snapView(session, editor::SnapView::kFront, io.KeyCtrl);
  if (pressed(GLFW_KEY_KP_3)) snapView(session, editor::SnapView::kRight, io.KeyCtrl);
  if (pressed(GLFW_KEY_KP_7)) snapView(session, editor::SnapView::kTop, io.KeyCtrl);
  if (pressed(GLFW_KEY_KP_5)) session.camera.orthographic = !session.camera.orthographic;
  if (pressed(GLFW_KEY_KP_DECIMAL)) frameSelection(session);
  if (pressed(GLFW_KEY_HOME)) frameAll(session);
  const TimelineRange range = timelineRange(session);
  if (pressed(GLFW_KEY_SPACE) && !range.empty()) session.playback.playing = !session.playback.playing;
  if (ImGui::IsKeyPressed(GLFW_KEY_RIGHT) && !range.empty())
    session.playback.step(1, range.fps, range.start, range.end);
  if (ImGui::IsKeyPressed(GLFW_KEY_LEFT) && !range.empty())
    session.playback.step(-1, range.fps, range.start, range.end);
}

}  // namespace rigforge::studio
