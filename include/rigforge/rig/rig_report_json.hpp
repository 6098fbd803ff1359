#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "rigforge/rig/character_rigging.hpp"
#include "rigforge/rig/humanoid_check.hpp"
#include "rigforge/rig/rig_placement.hpp"
#include "rigforge/rig/weights_character.hpp"

namespace rigforge {

// The reports of rigging and re-weighting as JSON: the documents `rigforge rig --report` and
// `rigforge weights --report` write, and what the bindings' to_dict() return. Field names are camelCase.

// {normalized, upAxis, translationMetres, turnDegrees, tiltDegrees, sentence}.
nlohmann::json toJson(const RigPlacement& placement);
// {score, threshold, legs, arms, heads, cues: [{name, score, found}]}.
nlohmann::json toJson(const HumanoidConfidence& humanoid);
// {rigger, humanoid (null without the check), placement, seconds, joints, foundFrom (per joint, what it was
// placed from; [] when the rigger does not say), preparation, detected, assumptions, warnings, toolStderr}.
nlohmann::json toJson(const CharacterRig& rig);
// {component, vertices, triangles, method, fellBack, note}.
nlohmann::json toJson(const ComponentWeightsReport& component);
// {warnings, skeletons: [{skeleton, meshes, vertices, originalVertices, bones, method, fallbacks, warnings,
// components}]}, each skeleton named by `skeletonNames[index]` (the character's skeleton names, by index).
nlohmann::json toJson(const CharacterWeightsReport& report, const std::vector<std::string>& skeletonNames);
// The same with the skeleton names of the re-weighted `character`.
nlohmann::json toJson(const CharacterWeightsReport& report, const Character& character);

}  // namespace rigforge
