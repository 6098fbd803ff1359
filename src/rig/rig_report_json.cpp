#include "rigforge/rig/rig_report_json.hpp"

namespace rigforge {

nlohmann::json toJson(const RigPlacement& placement) {
  const Vec3& at = placement.standing;
  return {{"normalized", placement.normalized},
          {"upAxis", placement.upAxis},
          {"translationMetres", {at.x(), at.y(), at.z()}},
          {"turnDegrees", placement.turnDegrees},
          {"tiltDegrees", placement.tiltDegrees},
          {"sentence", placement.sentence()}};
}

nlohmann::json toJson(const HumanoidConfidence& humanoid) {
  nlohmann::json cues = nlohmann::json::array();
  for (const HumanoidCue& cue : humanoid.cues)
    cues.push_back({{"name", cue.name}, {"score", cue.score}, {"found", cue.found}});
  return {{"score", humanoid.score}, {"threshold", kHumanoidThreshold}, {"legs", humanoid.legs},
          {"arms", humanoid.arms},   {"heads", humanoid.heads},         {"cues", cues}};
}

nlohmann::json toJson(const CharacterRig& rig) {
  return {{"rigger", rig.report.rigger},
          {"humanoid", rig.report.humanoid ? toJson(*rig.report.humanoid) : nlohmann::json(nullptr)},
          {"placement", toJson(rig.placement)},
          {"seconds", rig.report.seconds},
          {"joints", rig.character.skeletons.empty() ? std::vector<std::string>{}
                                                     : rig.character.skeletons.front().jointNames},
          {"foundFrom", rig.report.jointSources},
          {"preparation", rig.preparation},
          {"detected", rig.report.detected},
          {"assumptions", rig.report.assumptions},
          {"warnings", rig.report.warnings},
          {"toolStderr", rig.report.toolStderr}};
}

nlohmann::json toJson(const ComponentWeightsReport& component) {
  return {{"component", component.component},     {"vertices", component.vertexCount},
          {"triangles", component.triangleCount}, {"method", toString(component.method)},
          {"fellBack", component.fellBack},       {"note", component.note}};
}

nlohmann::json toJson(const CharacterWeightsReport& report, const std::vector<std::string>& skeletonNames) {
  nlohmann::json out;
  out["warnings"] = report.warnings;
  out["skeletons"] = nlohmann::json::array();
  for (const SkeletonWeightsReport& skeleton : report.skeletons) {
    nlohmann::json entry;
    const size_t index = static_cast<size_t>(skeleton.skeleton);
    entry["skeleton"] = index < skeletonNames.size() ? skeletonNames[index] : std::string();
    entry["meshes"] = skeleton.meshes;
    entry["vertices"] = skeleton.vertices;
    entry["originalVertices"] = skeleton.originalVertices;
    entry["bones"] = skeleton.bones;
    entry["method"] = toString(skeleton.weights.requested);
    entry["fallbacks"] = skeleton.weights.fallbackCount();
    entry["warnings"] = skeleton.weights.warnings;
    entry["components"] = nlohmann::json::array();
    for (const ComponentWeightsReport& component : skeleton.weights.components)
      entry["components"].push_back(toJson(component));
    out["skeletons"].push_back(std::move(entry));
  }
  return out;
}

nlohmann::json toJson(const CharacterWeightsReport& report, const Character& character) {
  std::vector<std::string> names;
  for (const Skeleton& skeleton : character.skeletons) names.push_back(skeleton.name);
  return toJson(report, names);
}

}  // namespace rigforge
