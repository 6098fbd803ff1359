#include <imgui.h>
#include <imgui_stdlib.h>

#include <string>

#include "panels.hpp"
#include "rigforge/rig/external_rigger.hpp"
#include "studio_jobs.hpp"

namespace rigforge::studio {
namespace {

constexpr const char* kRigProfiles[] = {"mixamo", "vrm", "unity",     "unreal",
                                        "godot",  "cmu", "biovision", "smpl"};
constexpr WeightsMethod kRigWeights[] = {WeightsMethod::kHeat, WeightsMethod::kVoxel,
                                         WeightsMethod::kNearest};

}  // namespace

void drawRigTab(StudioSession& session) {
  const editor::DocumentCharacter* character = session.document.find(session.document.selection.character);
  if (character == nullptr) {
    ImGui::TextWrapped("Select a character: a static mesh to rig, or a skinned one to weight again.");
    return;
  }
  RigPanelChoices& choices = session.rigChoices;
  const bool hasMesh = !character->character.meshes.empty();
  const bool skinned = !character->character.skins.empty();
  ImGui::Text("%s: %s", character->character.name.c_str(),
              !hasMesh  ? "no mesh"
              : skinned ? "skinned mesh"
                        : "static mesh");
  if (ImGui::BeginCombo("Weights", toString(choices.weights))) {
    for (WeightsMethod method : kRigWeights) {
      if (ImGui::Selectable(toString(method), method == choices.weights)) choices.weights = method;
    }
    ImGui::EndCombo();
  }
  ImGui::Separator();
  ImGui::TextUnformatted("Auto-rig");
  if (ImGui::BeginCombo("Rigger", choices.rigger.c_str())) {
    if (ImGui::Selectable("native", choices.rigger == "native")) choices.rigger = "native";
    if (!session.preferences.riggersConfig.empty()) {
      if (Result<std::vector<ExternalRiggerConfig>> riggers =
              loadRiggerConfig(session.preferences.riggersConfig)) {
        for (const ExternalRiggerConfig& config : *riggers) {
          if (ImGui::Selectable(config.name.c_str(), choices.rigger == config.name))
            choices.rigger = config.name;
        }
      }
    }
    ImGui::EndCombo();
  }
  if (ImGui::IsItemHovered()) ImGui::SetTooltip("External riggers come from the riggers config below");
  ImGui::InputText("Riggers config", &session.preferences.riggersConfig);
  if (ImGui::IsItemHovered()) {
    ImGui::SetTooltip(
        "A rigforge config JSON listing external riggers (RigNet, ...); kept in the preferences");
  }
  if (ImGui::BeginCombo("Joint names", choices.profile.c_str())) {
    for (const char* profile : kRigProfiles) {
      if (ImGui::Selectable(profile, choices.profile == profile)) choices.profile = profile;
    }
    ImGui::EndCombo();
  }
  ImGui::BeginDisabled(!hasMesh || session.job != nullptr);
  if (ImGui::Button("Rig the mesh", ImVec2(-1.0f, 0.0f))) {
    if (Status status = startRig(session, character->id, choices.rigger, choices.profile, choices.weights);
        !status) {
      session.log.error(status.error().toString());
    }
  }
  ImGui::EndDisabled();
  ImGui::Separator();
  ImGui::TextWrapped("Weights again on the character's own skeleton (after moving a joint with the gizmo):");
  ImGui::BeginDisabled(!skinned || session.job != nullptr);
  if (ImGui::Button("Recompute weights", ImVec2(-1.0f, 0.0f))) {
    if (Status status = startWeights(session, character->id, choices.weights); !status) {
      session.log.error(status.error().toString());
    }
  }
  ImGui::EndDisabled();
  ImGui::Checkbox("Show the selected joint's weights", &session.highlights.weightsOfSelection);
}

}  // namespace rigforge::studio
