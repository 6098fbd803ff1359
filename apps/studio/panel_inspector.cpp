#include <imgui.h>

#include <cmath>
#include <memory>
#include <string>

#include "panels.hpp"
#include "rigforge/editor/document_commands.hpp"
#include "studio_actions.hpp"

namespace rigforge::studio {
namespace {

constexpr float kDegrees = 57.2957795f;

// The selected joint's rest transform as numbers: translation (metres), rotation (XYZ Euler angles,
// degrees) and scale; every change is a SetJointRest command, so a drag of a field is one undo step.
void inspectorJoint(StudioSession& session, const editor::DocumentCharacter& each, int joint) {
  const Skeleton& skeleton = each.character.skeletons[0];
  const Transform& rest = skeleton.restPose[joint];
  ImGui::Text("Joint  %s", skeleton.jointNames[joint].c_str());
  const int parent = skeleton.parents[joint];
  ImGui::TextDisabled("parent %s", parent == kNoParent ? "(root)" : skeleton.jointNames[parent].c_str());
  if (const editor::PosedCharacter* posed = session.viewport.find(each.id);
      posed != nullptr && joint < static_cast<int>(posed->joints.size())) {
    const Vec3& world = posed->joints[joint];
    ImGui::TextDisabled("world %.3f %.3f %.3f m", world.x(), world.y(), world.z());
  }
  if (!each.character.skins.empty()) {
    ImGui::Checkbox("Show its skin weights", &session.highlights.weightsOfSelection);
    if (ImGui::IsItemHovered())
      ImGui::SetTooltip("Colour the meshes by this joint's weights (blue 0, red 1)");
  }
  ImGui::Separator();
  ImGui::TextUnformatted("Rest pose (parent space)");
  Transform edited = rest;
  bool changed = false;
  float translation[3] = {rest.translation.x(), rest.translation.y(), rest.translation.z()};
  if (ImGui::DragFloat3("Location m", translation, 0.002f, 0.0f, 0.0f, "%.4f")) {
    edited.translation = Vec3(translation[0], translation[1], translation[2]);
    changed = true;
  }
  const Vec3 euler = rest.rotation.toRotationMatrix().eulerAngles(0, 1, 2) * kDegrees;
  float angles[3] = {euler.x(), euler.y(), euler.z()};
  if (ImGui::DragFloat3("Rotation °", angles, 0.25f, 0.0f, 0.0f, "%.2f")) {
    edited.rotation = Quat(Eigen::AngleAxisf(angles[0] / kDegrees, Vec3::UnitX()) *
                           Eigen::AngleAxisf(angles[1] / kDegrees, Vec3::UnitY()) *
                           Eigen::AngleAxisf(angles[2] / kDegrees, Vec3::UnitZ()))
                          .normalized();
    changed = true;
  }
  float scale[3] = {rest.scale.x(), rest.scale.y(), rest.scale.z()};
  if (ImGui::DragFloat3("Scale", scale, 0.005f, 0.001f, 1000.0f, "%.3f")) {
    edited.scale = Vec3(scale[0], scale[1], scale[2]).cwiseMax(Vec3::Constant(0.001f));
    changed = true;
  }
  if (changed) submit(session, std::make_unique<editor::SetJointRest>(each.id, joint, edited));
}

void inspectorCharacter(StudioSession& session, const editor::DocumentCharacter& each) {
  ImGui::Text("%s", each.character.name.empty() ? "(unnamed)" : each.character.name.c_str());
  if (!each.path.empty()) ImGui::TextDisabled("%s", each.path.c_str());
  int joints = 0;
  for (const Skeleton& skeleton : each.character.skeletons) joints += skeleton.jointCount();
  size_t vertices = 0;
  for (const Mesh& mesh : each.character.meshes) {
    for (const Primitive& primitive : mesh.primitives) vertices += primitive.positions.size();
  }
  ImGui::Text("%d joints, %zu meshes (%zu vertices), %zu skins", joints, each.character.meshes.size(),
              vertices, each.character.skins.size());
  const bool primary = session.document.primary == each.id;
  const bool secondary = session.document.secondary == each.id;
  if (ImGui::RadioButton("Source", primary) && !primary) {
    submit(session, std::make_unique<editor::SetRole>(each.id, editor::CharacterRole::kPrimary));
  }
  ImGui::SameLine();
  if (ImGui::RadioButton("Target", secondary) && !secondary) {
    submit(session, std::make_unique<editor::SetRole>(each.id, editor::CharacterRole::kSecondary));
  }
  const std::string current = each.clip < 0 ? "rest pose" : each.character.clips[each.clip].name;
  if (ImGui::BeginCombo("Clip", current.c_str())) {
    if (ImGui::Selectable("rest pose", each.clip < 0))
      submit(session, std::make_unique<editor::ShowClip>(each.id, -1));
    for (size_t c = 0; c < each.character.clips.size(); ++c) {
      ImGui::PushID(static_cast<int>(c));
      const AnimationClip& clip = each.character.clips[c];
      if (ImGui::Selectable(clip.name.empty() ? "(unnamed)" : clip.name.c_str(),
                            each.clip == static_cast<int>(c))) {
        submit(session, std::make_unique<editor::ShowClip>(each.id, static_cast<int>(c)));
      }
      ImGui::PopID();
    }
    ImGui::EndCombo();
  }
  if (each.clip >= 0) {
    const AnimationClip& clip = each.character.clips[each.clip];
    ImGui::TextDisabled("%.2f s, %d keys, %.1f fps", clip.duration(), clip.maxKeyCount(),
                        clip.estimatedFps());
  }
}

void inspectorSelection(StudioSession& session) {
  const editor::Selection& selection = session.document.selection;
  const editor::DocumentCharacter* each = session.document.find(selection.character);
  if (each == nullptr) {
    ImGui::TextDisabled("Nothing selected. Click a joint in the viewport or a name in the outliner.");
    return;
  }
  inspectorCharacter(session, *each);
  if (selection.joint >= 0 && !each->character.skeletons.empty()) {
    ImGui::Separator();
    inspectorJoint(session, *each, selection.joint);
  }
}

}  // namespace

void drawInspector(StudioSession& session, const PanelRect& rect) {
  ImGui::SetNextWindowPos(ImVec2(rect.x, rect.y));
  ImGui::SetNextWindowSize(ImVec2(rect.width, rect.height));
  ImGui::Begin("Properties", nullptr,
               ImGuiWindowFlags_NoResize | ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoCollapse |
                   ImGuiWindowFlags_NoTitleBar);
  if (ImGui::BeginTabBar("properties-tabs")) {
    const auto bringForward = [&](PropertiesTab tab) {
      return session.bringTabForward == tab ? ImGuiTabItemFlags_SetSelected : ImGuiTabItemFlags_None;
    };
    if (ImGui::BeginTabItem("Inspector", nullptr, bringForward(PropertiesTab::kInspector))) {
      inspectorSelection(session);
      ImGui::EndTabItem();
    }
    if (ImGui::BeginTabItem("Retarget", nullptr, bringForward(PropertiesTab::kRetarget))) {
      drawRetargetTab(session);
      ImGui::EndTabItem();
    }
    if (ImGui::BeginTabItem("IK", nullptr, bringForward(PropertiesTab::kIk))) {
      drawIkTab(session);
      ImGui::EndTabItem();
    }
    if (ImGui::BeginTabItem("Rig", nullptr, bringForward(PropertiesTab::kRig))) {
      drawRigTab(session);
      ImGui::EndTabItem();
    }
    session.bringTabForward = PropertiesTab::kNone;
    ImGui::EndTabBar();
  }
  ImGui::End();
}

}  // namespace rigforge::studio
