#pragma once

#include <nlohmann/json.hpp>
#include <string>

#include "rigforge/core/character.hpp"

namespace rigforge::cli {

// Everything `rigforge info` reports about a Character, as a JSON object (the `--json` output, and the source
// of the text output): source and conversions, meshes, skins, the joint tree, clips, bounding box and height.
nlohmann::json summarizeCharacter(const Character& character);

// The human-readable form of a summary.
std::string formatSummary(const nlohmann::json& summary);

}  // namespace rigforge::cli
