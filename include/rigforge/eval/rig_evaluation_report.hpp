#pragma once

#include <nlohmann/json.hpp>
#include <string>

#include "rigforge/eval/rig_evaluation.hpp"

namespace rigforge {

// The evaluation as a Markdown report: the aggregate against the targets, one row per synthetic humanoid,
// one block per real mesh, and the worst synthetic cases with their worst joints.
std::string rigEvaluationToMarkdown(const RigEvaluation& evaluation);

// The aggregate lines against the targets, one per target ("valid rigs 100/100 (target 100 %): met").
std::vector<std::string> rigTargetLines(const RigEvaluationSummary& summary);

// The evaluation as JSON: options, summary, and every case with its per-joint errors (metres and %).
nlohmann::json toJson(const RigEvaluation& evaluation);
nlohmann::json toJson(const RigCaseResult& result);

}  // namespace rigforge
