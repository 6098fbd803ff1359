#include <imgui.h>
#include <imgui_stdlib.h>

#include <memory>
#include <string>

#include "panels.hpp"
#include "rigforge/editor/ik_edit.hpp"
#include "studio_actions.hpp"

namespace rigforge::studio {
namespace {

constexpr float kIkDegrees = 57.2957795f;

const char* ikConstraintName(const JointConstraint* constraint) {
  if (constraint == nullptr) return "free";
  switch (constraint->kind) {
    case ConstraintKind::kBallSocket:
      return "cone";
    case ConstraintKind::kHinge:
      return "hinge";
    case ConstraintKind::kTwist:
      return "twist";
  }
  return "free";
}

// The limit rows of one chain: per joint none, a cone (half-angle), a hinge (about the joint's rest X, range)
// or a twist range, each change one SetIkChain.
void ikLimits(StudioSession& session, const editor::DocumentCharacter& character, int index,
              const IkChain& chain) {
  const Skeleton& skeleton = character.character.skeletons[0];
  for (int joint : chain.joints) {
    ImGui::PushID(joint);
    const JointConstraint* limit = nullptr;
    for (const JointConstraint& each : chain.constraints) {
      if (each.joint == joint) limit = &each;
    }
    ImGui::SetNextItemWidth(80.0f);
    if (ImGui::BeginCombo("##kind", ikConstraintName(limit))) {
      const auto choose = [&](const char* name, std::optional<ConstraintKind> kind) {
        if (!ImGui::Selectable(name, std::string(name) == ikConstraintName(limit))) return;
        IkChain edited = chain;
        std::erase_if(edited.constraints,
                      [joint](const JointConstraint& each) { return each.joint == joint; });
        if (kind) {
          JointConstraint added;
          added.joint = joint;
          added.kind = *kind;
          if (*kind == ConstraintKind::kBallSocket) added.coneAngle = 0.8f;
          if (*kind == ConstraintKind::kHinge) {
            added.axis = Vec3::UnitX();
            added.minAngle = -2.4f;
            added.maxAngle = 0.0f;
          }
          if (*kind == ConstraintKind::kTwist) {
            added.minAngle = -0.8f;
            added.maxAngle = 0.8f;
          }
          edited.constraints.push_back(added);
        }
        submit(session, std::make_unique<editor::SetIkChain>(character.id, index, edited, "Joint limit"));
      };
      choose("free", std::nullopt);
      choose("cone", ConstraintKind::kBallSocket);
      choose("hinge", ConstraintKind::kHinge);
      choose("twist", ConstraintKind::kTwist);
      ImGui::EndCombo();
    }
    ImGui::SameLine();
    if (limit != nullptr) {
      JointConstraint edited = *limit;
      bool changed = false;
      ImGui::SetNextItemWidth(120.0f);
      if (limit->kind == ConstraintKind::kBallSocket) {
        float degrees = edited.coneAngle * kIkDegrees;
        changed = ImGui::SliderFloat("##cone", &degrees, 0.0f, 180.0f, "%.0f°");
        edited.coneAngle = degrees / kIkDegrees;
      } else {
        float range[2] = {edited.minAngle * kIkDegrees, edited.maxAngle * kIkDegrees};
        changed = ImGui::SliderFloat2("##range", range, -180.0f, 180.0f, "%.0f°");
        edited.minAngle = std::min(range[0], range[1]) / kIkDegrees;
        edited.maxAngle = std::max(range[0], range[1]) / kIkDegrees;
      }
      if (changed) {
        IkChain next = chain;
        for (JointConstraint& each : next.constraints) {
          if (each.joint == joint) each = edited;
        }
        submit(session, std::make_unique<editor::SetIkChain>(character.id, index, next, "Joint limit"));
      }
      ImGui::SameLine();
    }
    ImGui::TextUnformatted(skeleton.jointNames[static_cast<size_t>(joint)].c_str());
    ImGui::PopID();
  }
}

void ikChainEditor(StudioSession& session, const editor::DocumentCharacter& character, int index) {
  const IkChain& chain = character.ik.chains[static_cast<size_t>(index)].chain;
  ImGui::PushID(index);
  const bool open = ImGui::CollapsingHeader(chain.name.c_str(), ImGuiTreeNodeFlags_DefaultOpen);
  ImGui::SameLine(ImGui::GetContentRegionMax().x - 55.0f);
  if (ImGui::SmallButton("remove"))
    submit(session, std::make_unique<editor::RemoveIkChain>(character.id, index));
  if (open) {
    if (ImGui::BeginCombo("Solver", toString(chain.solver))) {
      for (SolverKind kind :
           {SolverKind::kTwoBone, SolverKind::kFabrik, SolverKind::kDampedLeastSquares,
            SolverKind::kSelectivelyDamped, SolverKind::kPseudoInverse, SolverKind::kJacobianTranspose,
            SolverKind::kCcdBackward, SolverKind::kCcdForward, SolverKind::kHybrid}) {
        if (ImGui::Selectable(toString(kind), kind == chain.solver)) {
          IkChain edited = chain;
          edited.solver = kind;
          submit(session, std::make_unique<editor::SetIkChain>(character.id, index, edited, "IK solver"));
        }
      }
      ImGui::EndCombo();
    }
    float weight = chain.weight;
    if (ImGui::SliderFloat("Weight", &weight, 0.0f, 1.0f, "%.2f")) {
      IkChain edited = chain;
      edited.weight = weight;
      submit(session, std::make_unique<editor::SetIkChain>(character.id, index, edited, "IK weight"));
    }
    if (ImGui::TreeNode("Settings")) {
      for (const SolverParameterInfo& parameter : solverParameters()) {
        std::string value = getSolverParameter(chain.settings, parameter.name);
        const std::string name(parameter.name);
        ImGui::SetNextItemWidth(140.0f);
        if (ImGui::InputText(name.c_str(), &value, ImGuiInputTextFlags_EnterReturnsTrue)) {
          IkChain edited = chain;
          if (Status status = setSolverParameter(edited.settings, name, value); !status) {
            session.log.error(status.error().toString());
          } else {
            submit(session, std::make_unique<editor::SetIkChain>(character.id, index, edited, "IK " + name));
          }
        }
        if (ImGui::IsItemHovered())
          ImGui::SetTooltip("%.*s", static_cast<int>(parameter.description.size()),
                            parameter.description.data());
      }
      ImGui::TreePop();
    }
    if (ImGui::TreeNode("Joint limits")) {
      ikLimits(session, character, index, chain);
      ImGui::TreePop();
    }
  }
  ImGui::PopID();
}

}  // namespace

void drawIkTab(StudioSession& session) {
  const editor::Selection& selection = session.document.selection;
  const editor::DocumentCharacter* character = session.document.find(selection.character);
  if (character == nullptr || character->character.skeletons.empty()) {
    ImGui::TextWrapped("Select a character with a skeleton to give it IK chains.");
    return;
  }
  const Skeleton& skeleton = character->character.skeletons[0];
  ImGui::TextWrapped(
      "Chains of %s: select the chain's first joint, press \"Chain from here\", select its last "
      "joint, press \"Chain to here\". Drag a chain's magenta handle in the viewport to solve.",
      character->character.name.c_str());
  editor::Selection& root = session.tools.ikChainRoot;
  ImGui::BeginDisabled(selection.joint < 0);
  if (ImGui::Button("Chain from here")) root = selection;
  ImGui::EndDisabled();
  ImGui::SameLine();
  const bool canFinish = root.character == character->id && root.joint >= 0 && selection.joint >= 0 &&
                         selection.joint != root.joint;
  ImGui::BeginDisabled(!canFinish);
  if (ImGui::Button("Chain to here")) {
    (void)addIkChain(session, character->id, skeleton.jointNames[static_cast<size_t>(root.joint)],
                     skeleton.jointNames[static_cast<size_t>(selection.joint)], std::nullopt);
  }
  ImGui::EndDisabled();
  if (root.character == character->id && root.joint >= 0) {
    ImGui::SameLine();
    ImGui::TextDisabled("from %s", skeleton.jointNames[static_cast<size_t>(root.joint)].c_str());
  }
  if (ImGui::BeginCombo("Armature mode", toString(character->ik.mode))) {
    for (ArmatureMode mode : allArmatureModes()) {
      if (ImGui::Selectable(toString(mode), mode == character->ik.mode)) {
        submit(session, std::make_unique<editor::SetIkMode>(character->id, mode));
      }
    }
    ImGui::EndCombo();
  }
  for (int c = 0; c < static_cast<int>(character->ik.chains.size()); ++c)
    ikChainEditor(session, *character, c);
}

}  // namespace rigforge::studio
