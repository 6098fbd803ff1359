#include <imgui.h>

#include <memory>
#include <string>
#include <vector>

#include "panels.hpp"
#include "rigforge/editor/document_commands.hpp"
#include "studio_actions.hpp"

namespace rigforge::studio {
namespace {

// `ancestor` is `joint` or one of the joints above it.
bool isAncestorOrSelf(const Skeleton& skeleton, int ancestor, int joint) {
  for (int j = joint; j != kNoParent && j >= 0; j = skeleton.parents[j]) {
    if (j == ancestor) return true;
  }
  return false;
}

// The joint tree of a skeleton, children listed under their parent; a click selects the joint.
void outlinerJointTree(StudioSession& session, editor::CharacterId id, const Skeleton& skeleton,
                       const std::vector<std::vector<int>>& children, int joint) {
  const editor::Selection here{id, joint};
  ImGuiTreeNodeFlags flags = ImGuiTreeNodeFlags_OpenOnArrow | ImGuiTreeNodeFlags_SpanAvailWidth;
  if (children[joint].empty()) flags |= ImGuiTreeNodeFlags_Leaf;
  if (session.document.selection == here) flags |= ImGuiTreeNodeFlags_Selected;
  if (session.outlinerRevealPending && session.document.selection.character == id &&
      isAncestorOrSelf(skeleton, joint, session.document.selection.joint) &&
      joint != session.document.selection.joint) {
    ImGui::SetNextItemOpen(true);
  }
  if (session.highlights.hover == here) ImGui::PushStyleColor(ImGuiCol_Text, IM_COL32(115, 215, 255, 255));
  const bool open = ImGui::TreeNodeEx(reinterpret_cast<void*>(static_cast<intptr_t>(joint + 1)), flags, "%s",
                                      skeleton.jointNames[joint].c_str());
  if (session.highlights.hover == here) ImGui::PopStyleColor();
  if (ImGui::IsItemClicked() && !ImGui::IsItemToggledOpen()) {
    submit(session, std::make_unique<editor::Select>(here));
  }
  if (!open) return;
  for (int child : children[joint]) outlinerJointTree(session, id, skeleton, children, child);
  ImGui::TreePop();
}

void outlinerCharacter(StudioSession& session, const editor::DocumentCharacter& each) {
  ImGui::PushID(static_cast<int>(each.id));
  bool visible = each.visible;
  if (ImGui::Checkbox("##visible", &visible)) {
    submit(session, std::make_unique<editor::SetVisibility>(each.id, visible));
  }
  if (ImGui::IsItemHovered()) ImGui::SetTooltip("Show in the viewport");
  ImGui::SameLine();
  const char* role = session.document.primary == each.id     ? "[source] "
                     : session.document.secondary == each.id ? "[target] "
                                                             : "";
  const editor::Selection self{each.id, -1};
  ImGuiTreeNodeFlags flags =
      ImGuiTreeNodeFlags_OpenOnArrow | ImGuiTreeNodeFlags_DefaultOpen | ImGuiTreeNodeFlags_SpanAvailWidth;
  if (session.document.selection == self) flags |= ImGuiTreeNodeFlags_Selected;
  const std::string label =
      std::string(role) + (each.character.name.empty() ? "(unnamed)" : each.character.name);
  const bool open = ImGui::TreeNodeEx("character", flags, "%s", label.c_str());
  if (ImGui::IsItemClicked() && !ImGui::IsItemToggledOpen()) {
    submit(session, std::make_unique<editor::Select>(self));
  }
  if (ImGui::BeginPopupContextItem("character-menu")) {
    if (ImGui::MenuItem("Make source (primary)", nullptr, session.document.primary == each.id)) {
      submit(session, std::make_unique<editor::SetRole>(each.id, editor::CharacterRole::kPrimary));
    }
    if (ImGui::MenuItem("Make target (secondary)", nullptr, session.document.secondary == each.id)) {
      submit(session, std::make_unique<editor::SetRole>(each.id, editor::CharacterRole::kSecondary));
    }
    ImGui::Separator();
    if (ImGui::MenuItem("Close")) submit(session, std::make_unique<editor::RemoveCharacter>(each.id));
    ImGui::EndPopup();
  }
  if (open) {
    for (size_t s = 0; s < each.character.skeletons.size(); ++s) {
      const Skeleton& skeleton = each.character.skeletons[s];
      std::vector<std::vector<int>> children(skeleton.jointCount());
      std::vector<int> roots;
      for (int j = 0; j < skeleton.jointCount(); ++j) {
        (skeleton.parents[j] == kNoParent ? roots : children[skeleton.parents[j]]).push_back(j);
      }
      ImGui::PushID(static_cast<int>(s));
      if (ImGui::TreeNodeEx("skeleton", ImGuiTreeNodeFlags_DefaultOpen, "Skeleton (%d joints)",
                            skeleton.jointCount())) {
        if (s == 0) {
          for (int root : roots) outlinerJointTree(session, each.id, skeleton, children, root);
        } else {
          ImGui::TextDisabled("(only the first skeleton is edited)");
        }
        ImGui::TreePop();
      }
      ImGui::PopID();
    }
    if (!each.ik.chains.empty() && ImGui::TreeNode("ik", "IK chains (%zu)", each.ik.chains.size())) {
      for (const ArmatureChain& entry : each.ik.chains) {
        const editor::Selection target{each.id, entry.chain.joints.back()};
        if (ImGui::Selectable(entry.chain.name.c_str(), session.document.selection == target)) {
          submit(session, std::make_unique<editor::Select>(target));
        }
        if (ImGui::IsItemHovered()) {
          ImGui::SetTooltip("%s, %zu joints, %zu limits: click to select its effector",
                            toString(entry.chain.solver), entry.chain.joints.size(),
                            entry.chain.constraints.size());
        }
      }
      ImGui::TreePop();
    }
    if (!each.character.meshes.empty() &&
        ImGui::TreeNode("meshes", "Meshes (%zu)", each.character.meshes.size())) {
      for (const Mesh& mesh : each.character.meshes) {
        size_t vertices = 0;
        for (const Primitive& primitive : mesh.primitives) vertices += primitive.positions.size();
        ImGui::BulletText("%s  %zu vertices", mesh.name.empty() ? "(unnamed)" : mesh.name.c_str(), vertices);
      }
      ImGui::TreePop();
    }
    if (!each.character.clips.empty() &&
        ImGui::TreeNode("clips", "Clips (%zu)", each.character.clips.size())) {
      for (size_t c = 0; c < each.character.clips.size(); ++c) {
        const AnimationClip& clip = each.character.clips[c];
        const std::string name = clip.name.empty() ? "clip " + std::to_string(c) : clip.name;
        if (ImGui::Selectable(name.c_str(), each.clip == static_cast<int>(c))) {
          submit(session, std::make_unique<editor::ShowClip>(each.id, static_cast<int>(c)));
        }
      }
      ImGui::TreePop();
    }
    ImGui::TreePop();
  }
  ImGui::PopID();
}

}  // namespace

void drawOutliner(StudioSession& session, const PanelRect& rect) {
  ImGui::SetNextWindowPos(ImVec2(rect.x, rect.y));
  ImGui::SetNextWindowSize(ImVec2(rect.width, rect.height));
  ImGui::Begin("Outliner", nullptr,
               ImGuiWindowFlags_NoResize | ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoCollapse);
  if (session.document.characters.empty()) {
    ImGui::TextWrapped("Open a character or a motion (File > Open, Ctrl+O, or drop files on the window).");
  }
  // A selection made elsewhere (the viewport, a script) opens the tree down to the selected joint once.
  session.outlinerRevealPending = session.document.selection != session.outlinerRevealed;
  session.outlinerRevealed = session.document.selection;
  for (const editor::DocumentCharacter& each : session.document.characters) outlinerCharacter(session, each);
  ImGui::End();
}

}  // namespace rigforge::studio
