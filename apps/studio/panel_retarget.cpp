#include <imgui.h>

#include <algorithm>
#include <memory>
#include <string>

#include "panels.hpp"
#include "rigforge/editor/document_commands.hpp"
#include "rigforge/editor/retarget_commands.hpp"
#include "studio_actions.hpp"
#include "studio_retarget.hpp"

namespace rigforge::studio {
namespace {

std::string retargetEndsText(const ChainEnds& ends) { return ends.root + " > " + ends.effector; }

// One option of the setup changed by a widget: a SetRetargetSetup named after the widget, so a drag folds.
void retargetSubmitSetup(StudioSession& session, const editor::RetargetSetup& setup, const char* what) {
  submit(session, std::make_unique<editor::SetRetargetSetup>(setup, what));
}

// The limb scale of the chains labelled `label` (the setup's own limb scale until changed), dragged from 0
// (the source's positions) to 1 (scaled to the target's limbs).
void retargetChainScale(StudioSession& session, LimbLabel label) {
  editor::RetargetSetup setup = session.document.retarget;
  float scale = setup.options().limbScaleOf(label);
  ImGui::SetNextItemWidth(-1.0f);
  if (!ImGui::DragFloat("##scale", &scale, 0.01f, 0.0f, 1.0f, "%.2f")) return;
  std::erase_if(setup.chainLimbScales, [label](const auto& entry) { return entry.first == label; });
  setup.chainLimbScales.emplace_back(label, std::clamp(scale, 0.0f, 1.0f));
  retargetSubmitSetup(session, setup, (std::string("Limb scale ") + toString(label)).c_str());
}

void retargetMapTable(StudioSession& session, const editor::RetargetPairing& pairing) {
  const ChainMap& map = editor::effectiveChainMap(session.document, pairing);
  ImGui::Text("Chain map: %s",
              session.document.retarget.map ? session.document.retarget.mapOrigin.c_str() : "automatic");
  const ImGuiTableFlags flags =
      ImGuiTableFlags_Borders | ImGuiTableFlags_RowBg | ImGuiTableFlags_SizingStretchProp;
  if (!ImGui::BeginTable("chain-map", 5, flags)) return;
  ImGui::TableSetupColumn("target chain", ImGuiTableColumnFlags_WidthStretch, 1.2f);
  ImGui::TableSetupColumn("driven by (source)", ImGuiTableColumnFlags_WidthStretch, 1.2f);
  ImGui::TableSetupColumn("score", ImGuiTableColumnFlags_WidthFixed, 44.0f);
  ImGui::TableSetupColumn("limb scale", ImGuiTableColumnFlags_WidthFixed, 54.0f);
  ImGui::TableSetupColumn("", ImGuiTableColumnFlags_WidthFixed, 22.0f);
  ImGui::TableHeadersRow();
  int row = 0;
  const auto sourceCombo = [&](const ChainEnds& target, const std::string& current) {
    ImGui::SetNextItemWidth(-1.0f);
    if (!ImGui::BeginCombo("##source", current.c_str())) return;
    for (const editor::PairingLimb& limb : pairing.sourceLimbs) {
      const std::string text = std::string(toString(limb.label)) + "  " + retargetEndsText(limb.ends);
      if (ImGui::Selectable(text.c_str(), text == current)) (void)setChainSource(session, target, limb.ends);
    }
    ImGui::EndCombo();
  };
  for (const ChainPair& pair : map.pairs) {
    ImGui::PushID(row++);
    const ChainEnds target{pair.targetRoot, pair.targetEffector};
    ImGui::TableNextRow();
    ImGui::TableNextColumn();
    ImGui::Text("%s", toString(pair.label));
    if (ImGui::IsItemHovered()) ImGui::SetTooltip("%s", retargetEndsText(target).c_str());
    ImGui::TableNextColumn();
    sourceCombo(target, retargetEndsText(ChainEnds{pair.sourceRoot, pair.sourceEffector}));
    ImGui::TableNextColumn();
    if (pair.score >= 0.0f) ImGui::Text("%.2f", pair.score);
    ImGui::TableNextColumn();
    retargetChainScale(session, pair.label);
    ImGui::TableNextColumn();
    if (ImGui::SmallButton("x")) (void)dropChainPair(session, target);
    if (ImGui::IsItemHovered()) ImGui::SetTooltip("Drop: the target chain keeps its rest pose");
    ImGui::PopID();
  }
  for (const ChainEnds& target : map.unmatchedTarget) {
    ImGui::PushID(row++);
    ImGui::TableNextRow();
    ImGui::TableNextColumn();
    ImGui::TextDisabled("%s", retargetEndsText(target).c_str());
    ImGui::TableNextColumn();
    sourceCombo(target, "(unmatched: add)");
    ImGui::TableNextColumn();
    ImGui::TableNextColumn();
    ImGui::TableNextColumn();
    ImGui::PopID();
  }
  ImGui::EndTable();
  if (ImGui::Button("Automatic")) (void)useAutomaticChainMap(session);
  ImGui::SameLine();
  if (ImGui::Button("Load map...")) session.loadMapPrompt = {true, session.preferences.lastFolder + "/"};
  ImGui::SameLine();
  if (ImGui::Button("Save map..."))
    session.saveMapPrompt = {true, session.preferences.lastFolder + "/chain-map.json"};
}

void retargetOptions(StudioSession& session) {
  editor::RetargetSetup setup = session.document.retarget;
  if (ImGui::SliderFloat("Limb scale", &setup.limbScale, 0.0f, 1.0f, "%.2f")) {
    retargetSubmitSetup(session, setup, "Limb scale");
  }
  if (ImGui::IsItemHovered())
    ImGui::SetTooltip("0: the source's hand and foot positions; 1: scaled to the target's limbs");
  if (ImGui::SliderFloat("Root scale", &setup.rootScale, 0.0f, 1.0f, "%.2f")) {
    retargetSubmitSetup(session, setup, "Root scale");
  }
  if (ImGui::Checkbox("Foot contacts", &setup.contacts)) retargetSubmitSetup(session, setup, "Foot contacts");
  ImGui::SameLine();
  if (ImGui::Checkbox("In place", &setup.inPlace)) retargetSubmitSetup(session, setup, "In place");
  ImGui::SameLine();
  if (ImGui::Checkbox("Smooth", &setup.smoothing)) retargetSubmitSetup(session, setup, "Smoothing");
  if (ImGui::Checkbox("IK cleanup", &setup.ik)) retargetSubmitSetup(session, setup, "IK cleanup");
  ImGui::SameLine();
  ImGui::SetNextItemWidth(-1.0f);
  const std::string current = setup.solver ? toString(*setup.solver) : "two-bone + fabrik";
  if (ImGui::BeginCombo("##solver", current.c_str())) {
    if (ImGui::Selectable("two-bone + fabrik", !setup.solver)) {
      setup.solver.reset();
      retargetSubmitSetup(session, setup, "IK solver");
    }
    for (SolverKind kind :
         {SolverKind::kTwoBone, SolverKind::kFabrik, SolverKind::kDampedLeastSquares,
          SolverKind::kSelectivelyDamped, SolverKind::kPseudoInverse, SolverKind::kJacobianTranspose,
          SolverKind::kCcdBackward, SolverKind::kCcdForward, SolverKind::kHybrid}) {
      if (ImGui::Selectable(toString(kind), setup.solver == kind)) {
        setup.solver = kind;
        retargetSubmitSetup(session, setup, "IK solver");
      }
    }
    ImGui::EndCombo();
  }
}

// Every retarget result open, with its figures: the comparison table. The checkbox shows a result, a click
// selects it (to export it or look at it).
void retargetResults(StudioSession& session) {
  const ImGuiTableFlags flags = ImGuiTableFlags_Borders | ImGuiTableFlags_RowBg |
                                ImGuiTableFlags_SizingFixedFit | ImGuiTableFlags_ScrollX;
  if (!ImGui::BeginTable("results", 8, flags)) return;
  ImGui::TableSetupColumn("show");
  ImGui::TableSetupColumn("#");
  ImGui::TableSetupColumn("effector mm");
  ImGui::TableSetupColumn("sliding cm");
  ImGui::TableSetupColumn("source cm");
  ImGui::TableSetupColumn("below floor cm");
  ImGui::TableSetupColumn("us/frame");
  ImGui::TableSetupColumn("setup");
  ImGui::TableHeadersRow();
  for (const editor::DocumentCharacter& each : session.document.characters) {
    if (!each.retargeted) continue;
    const editor::RetargetProvenance& run = *each.retargeted;
    const RetargetMetrics& m = run.metrics;
    ImGui::PushID(static_cast<int>(each.id));
    ImGui::TableNextRow();
    ImGui::TableNextColumn();
    bool visible = each.visible;
    if (ImGui::Checkbox("##show", &visible))
      submit(session, std::make_unique<editor::SetVisibility>(each.id, visible));
    ImGui::TableNextColumn();
    const bool selected = session.document.selection.character == each.id;
    if (ImGui::Selectable(std::to_string(run.run).c_str(), selected, ImGuiSelectableFlags_SpanAllColumns)) {
      submit(session, std::make_unique<editor::Select>(editor::Selection{each.id, -1}));
    }
    ImGui::TableNextColumn();
    ImGui::Text("%.1f", 1000.0 * m.effectorErrorMean);
    ImGui::TableNextColumn();
    ImGui::Text("%.2f", m.footSlidingAfterCm);
    ImGui::TableNextColumn();
    ImGui::Text("%.2f", m.sourceFootSlidingCm);
    ImGui::TableNextColumn();
    ImGui::Text("%.2f", 100.0 * m.floorPenetrationMax);
    ImGui::TableNextColumn();
    ImGui::Text("%.1f", 1e6 * m.secondsPerFrame);
    ImGui::TableNextColumn();
    ImGui::TextUnformatted(run.label.c_str());
    ImGui::PopID();
  }
  ImGui::EndTable();
}

}  // namespace

void drawRetargetTab(StudioSession& session) {
  const editor::DocumentCharacter* source = session.document.find(session.document.primary);
  const editor::DocumentCharacter* target = session.document.find(session.document.secondary);
  ImGui::Text("Source  %s",
              source != nullptr ? source->character.name.c_str() : "(none: right-click in the outliner)");
  ImGui::Text("Target  %s", target != nullptr ? target->character.name.c_str() : "(none)");
  if (source != nullptr && target != nullptr) {
    ImGui::SameLine();
    if (ImGui::SmallButton("swap")) {
      submit(session, std::make_unique<editor::SetRole>(target->id, editor::CharacterRole::kPrimary));
    }
  }
  if (source == nullptr || target == nullptr) {
    ImGui::TextWrapped("Open a motion and a character: the first is the source, the second the target.");
    return;
  }
  if (!ensurePairing(session)) {
    ImGui::PushStyleColor(ImGuiCol_Text, ImVec4(1.0f, 0.45f, 0.4f, 1.0f));
    ImGui::TextWrapped("%s", session.pairingError.c_str());
    ImGui::PopStyleColor();
    return;
  }
  ImGui::Separator();
  retargetMapTable(session, *session.pairing);
  ImGui::Separator();
  retargetOptions(session);
  if (ImGui::Button("Retarget", ImVec2(-1.0f, 0.0f))) (void)retargetNow(session);
  ImGui::Separator();
  ImGui::TextUnformatted("Results (tick two to play them side by side)");
  retargetResults(session);
}

}  // namespace rigforge::studio
