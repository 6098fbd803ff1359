#pragma once

#include <nlohmann/json.hpp>
#include <span>
#include <string>

#include "rigforge/eval/reference_skin.hpp"

namespace rigforge {

// Reference-skin evaluations as a Markdown report: per character, one row per method (the whole mesh against
// the targets), then one table per method with a row per body region.
std::string referenceSkinToMarkdown(std::span<const ReferenceSkinEvaluation> evaluations);

// One evaluation as JSON: the character, its clips and region sizes, and every method's figures, whole and
// per region (percentages of the height, metres, counts).
nlohmann::json toJson(const ReferenceSkinEvaluation& evaluation);

}  // namespace rigforge
