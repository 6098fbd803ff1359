#include "rigforge/eval/reference_skin_report.hpp"

#include <cstdio>
#include <sstream>

namespace rigforge {

namespace {

std::string number(double value, int decimals = 2) {
  char text[64];
  std::snprintf(text, sizeof(text), "%.*f", decimals, value);
  return text;
}

// "| mean | p95 | max | beyond | torn |" cells of one comparison.
std::string skinCells(const SkinComparison& skin) {
  return number(skin.meanPercent) + " | " + number(skin.p95Percent) + " | " + number(skin.maxPercent) +
         " | " + number(skin.verticesBeyondPercent, 1) + " | " + std::to_string(skin.tornVertices) + " | " +
         std::to_string(skin.referenceTornVertices);
}

const char* kSkinHeader =
    "mean % | p95 % | max % | vertices beyond 2 % (%) | torn vertices | the reference's torn vertices |";

void writeEvaluation(std::ostringstream& out, const ReferenceSkinEvaluation& evaluation) {
  out << "## " << evaluation.name << "\n\n"
      << evaluation.vertices << " vertices, " << evaluation.triangles << " triangles, height "
      << number(evaluation.height) << " m; skeleton " << evaluation.skeleton << " (" << evaluation.joints
      << " joints, " << evaluation.deformingJoints << " deforming); " << evaluation.frames
      << " poses from the clips";
  for (size_t c = 0; c < evaluation.clips.size(); ++c)
    out << (c == 0 ? " '" : ", '") << evaluation.clips[c] << "'";
  out << ". Distances are % of the height.\n\n";
  out << "| method | " << kSkinHeader << " weights (s) |\n|---|---|---|---|---|---|---|---|\n";
  for (const ReferenceSkinMethodResult& method : evaluation.methods) {
    if (!method.error.empty()) {
      out << "| " << method.method << " | failed: " << method.error << " | | | | | | |\n";
      continue;
    }
    out << "| " << method.method << " | " << skinCells(method.whole) << " | " << number(method.seconds)
        << " |\n";
  }
  out << "\n";
  for (const ReferenceSkinMethodResult& method : evaluation.methods) {
    if (!method.error.empty()) continue;
    out << "### " << evaluation.name << ", " << method.method << ", by region\n\n";
    for (const std::string& line : referenceSkinTargetLines(method)) out << "- " << line << "\n";
    for (const std::string& note : method.notes) out << "- note: " << note << "\n";
    out << "\n| region | vertices | " << kSkinHeader << "\n|---|---|---|---|---|---|---|---|\n";
    for (int r = 0; r < kBodyRegionCount; ++r) {
      if (evaluation.regionVertices[static_cast<size_t>(r)] == 0) continue;
      out << "| " << toString(static_cast<BodyRegion>(r)) << " | "
          << evaluation.regionVertices[static_cast<size_t>(r)] << " | "
          << skinCells(method.regions[static_cast<size_t>(r)]) << " |\n";
    }
    out << "\n";
  }
}

nlohmann::json skinJson(const SkinComparison& skin) {
  return {{"vertices", skin.vertices},
          {"frames", skin.frames},
          {"meanMetres", skin.mean},
          {"p95Metres", skin.p95},
          {"maxMetres", skin.max},
          {"meanPercent", skin.meanPercent},
          {"p95Percent", skin.p95Percent},
          {"maxPercent", skin.maxPercent},
          {"verticesBeyond", skin.verticesBeyond},
          {"verticesBeyondPercent", skin.verticesBeyondPercent},
          {"tornVertices", skin.tornVertices},
          {"referenceTornVertices", skin.referenceTornVertices},
          {"tornBeyondReference", skin.tornBeyondReference},
          {"stuckVertices", skin.stuckVertices}};
}

}  // namespace

std::string referenceSkinToMarkdown(std::span<const ReferenceSkinEvaluation> evaluations) {
  std::ostringstream out;
  out << "# Skin weights against an artist's skin\n\n"
      << "Each mesh is re-weighted on its own skeleton at the bind pose, with the joints its own skin uses; "
         "both skins play the same poses of the file's clips. A vertex's region is that of the joint "
         "weighing "
         "most on it in the artist's skin. Targets: mean ≤ 0.1 %, p95 ≤ 0.5 %, max ≤ 3 % of the height, at "
         "most 1 % of the vertices beyond 2 %, no more torn vertices than the artist's skin.\n\n";
  for (const ReferenceSkinEvaluation& evaluation : evaluations) writeEvaluation(out, evaluation);
  return out.str();
}

nlohmann::json toJson(const ReferenceSkinEvaluation& evaluation) {
  nlohmann::json regions = nlohmann::json::object();
  for (int r = 0; r < kBodyRegionCount; ++r)
    regions[toString(static_cast<BodyRegion>(r))] = evaluation.regionVertices[static_cast<size_t>(r)];
  nlohmann::json methods = nlohmann::json::array();
  for (const ReferenceSkinMethodResult& method : evaluation.methods) {
    nlohmann::json entry = {{"method", method.method}, {"seconds", method.seconds}, {"notes", method.notes}};
    if (!method.error.empty()) {
      entry["error"] = method.error;
    } else {
      entry["whole"] = skinJson(method.whole);
      nlohmann::json byRegion = nlohmann::json::object();
      for (int r = 0; r < kBodyRegionCount; ++r) {
        if (evaluation.regionVertices[static_cast<size_t>(r)] == 0) continue;
        byRegion[toString(static_cast<BodyRegion>(r))] = skinJson(method.regions[static_cast<size_t>(r)]);
      }
      entry["regions"] = std::move(byRegion);
      entry["targets"] = referenceSkinTargetLines(method);
    }
    methods.push_back(std::move(entry));
  }
  return {{"name", evaluation.name},           {"skeleton", evaluation.skeleton},
          {"joints", evaluation.joints},       {"deformingJoints", evaluation.deformingJoints},
          {"vertices", evaluation.vertices},   {"triangles", evaluation.triangles},
          {"heightMetres", evaluation.height}, {"clips", evaluation.clips},
          {"frames", evaluation.frames},       {"regionVertices", std::move(regions)},
          {"methods", std::move(methods)}};
}

}  // namespace rigforge
