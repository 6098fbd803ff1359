#include <cmath>
#include <cstdio>
#include <iostream>
#include <memory>
#include <sstream>

#include "cli.hpp"
#include "import_flags.hpp"
#include "progress_line.hpp"
#include "rigforge/armature/chain_map_file.hpp"
#include "rigforge/armature/skeleton_matching.hpp"
#include "rigforge/io/character_file.hpp"
#include "verbs.hpp"

namespace rigforge::cli {

namespace {

struct MatchVerbOptions {
  std::string source;
  std::string target;
  std::string output;
  bool json = false;
  bool geometryOnly = false;
  ImportFlags import;
  MatchOptions match;
};

Result<ArmatureAnalysis> analyzeFile(const std::string& path, const ImportOptions& importOptions,
                                     const ArmatureOptions& armatureOptions) {
  Result<Character> character = [&] {
    ProgressLine progress("loading " + path);
    return loadCharacter(path, importOptions);
  }();
  if (!character) return character.error();
  const int skeleton = mainSkeletonIndex(*character);
  if (skeleton < 0) {
    return makeError(ErrorCode::kUnsupported, "expected a file with a skeleton, found none", path);
  }
  return analyzeArmature(*character, skeleton, armatureOptions);
}

std::string fixed(float value, int decimals = 2) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.*f", decimals, static_cast<double>(value));
  return buffer;
}

std::string vector(const Vec3& v) { return fixed(v.x()) + " " + fixed(v.y()) + " " + fixed(v.z()); }

std::string pad(const std::string& text, size_t width) {
  return text.size() >= width ? text + " " : text + std::string(width - text.size(), ' ');
}

std::string chainText(const std::string& root, const std::string& effector, size_t joints) {
  return (root == effector ? root : root + ".." + effector) + " (" + std::to_string(joints) + ")";
}

std::string describeSide(const char* role, const std::string& path, const ArmatureAnalysis& analysis) {
  std::ostringstream out;
  const ProfileMatch& profile = analysis.profile;
  out << role << ": " << path << " (skeleton '" << analysis.skeletonName << "', "
      << analysis.jointNames.size() << " joints, " << analysis.limbs.limbs.size() << " limbs, names "
      << (profile.profile ? profile.profile->name + " " + fixed(100.0f * profile.fraction, 0) + "%"
                          : std::string("unknown"))
      << ")\n";
  out << "  up " << vector(analysis.frame.up) << (analysis.frame.upDetected ? "" : " (assumed)")
      << ", facing " << vector(analysis.frame.facing) << (analysis.frame.facingDetected ? "" : " (assumed)")
      << ", height " << fixed(analysis.frame.height) << " m\n";
  return out.str();
}

std::string formatTable(const ChainMap& map) {
  std::ostringstream out;
  size_t sourceWidth = 12, targetWidth = 12;
  for (const ChainPair& pair : map.pairs) {
    sourceWidth = std::max(sourceWidth, chainText(pair.sourceRoot, pair.sourceEffector, 0).size() + 2);
    targetWidth = std::max(targetWidth, chainText(pair.targetRoot, pair.targetEffector, 0).size() + 2);
  }
  out << pad("label", 9) << pad("source chain", sourceWidth + 1) << pad("target chain", targetWidth + 1)
      << "score  eff  root dir  len  conn sym  label name\n";
  for (const ChainPair& pair : map.pairs) {
    const MatchTerms& t = pair.terms;
    out << pad(toString(pair.label), 9)
        << pad(chainText(pair.sourceRoot, pair.sourceEffector, pair.sourceJoints.size()), sourceWidth + 1)
        << pad(chainText(pair.targetRoot, pair.targetEffector, pair.targetJoints.size()), targetWidth + 1)
        << fixed(pair.score) << "   ";
    for (float term : {t.effector, t.root, t.direction, t.length, t.connectivity, t.symmetry, t.label}) {
      out << fixed(term) << " ";
    }
    out << (t.name >= 0.0f ? fixed(t.name) : std::string("-")) << "\n";
  }
  for (const auto& [title, list] : {std::pair{"unmatched source", &map.unmatchedSource},
                                    std::pair{"unmatched target", &map.unmatchedTarget}}) {
    if (list->empty()) continue;
    out << title << ":";
    for (const ChainEnds& ends : *list)
      out << " " << (ends.root == ends.effector ? ends.root : ends.root + ".." + ends.effector);
    out << "\n";
  }
  return out.str();
}

Status checkOptions(const MatchVerbOptions& options) {
  const MatchWeights& w = options.match.weights;
  for (const auto& [flag, value] :
       {std::pair{"--alpha", w.effector}, std::pair{"--beta", w.root}, std::pair{"--gamma", w.direction}}) {
    if (!std::isfinite(value) || value < 0.0f) {
      return makeError(ErrorCode::kUsage,
                       std::string(flag) + ": expected a weight >= 0, found " + std::to_string(value));
    }
  }
  if (!std::isfinite(options.match.threshold) || options.match.threshold < 0.0f ||
      options.match.threshold > 1.0f) {
    return makeError(ErrorCode::kUsage, "--threshold: expected a score in [0, 1], found " +
                                            std::to_string(options.match.threshold));
  }
  return {};
}

Status runMatch(const MatchVerbOptions& options) {
  if (Status status = checkOptions(options); !status) return status;
  Result<ImportOptions> importOptions = options.import.toOptions();
  if (!importOptions) return importOptions.error();
  ArmatureOptions armatureOptions;
  armatureOptions.useNames = !options.geometryOnly;
  Result<ArmatureAnalysis> source = analyzeFile(options.source, *importOptions, armatureOptions);
  if (!source) return source.error();
  Result<ArmatureAnalysis> target = analyzeFile(options.target, *importOptions, armatureOptions);
  if (!target) return target.error();
  const ChainMap map = matchSkeletons(*source, *target, options.match);
  if (!options.output.empty()) {
    if (Status status = saveChainMap(map, options.output); !status) return status;
  }
  if (options.json) {
    Result<std::string> text = chainMapToText(map);
    if (!text) return text.error();
    std::cout << *text;
  } else {
    std::cout << describeSide("source", options.source, *source)
              << describeSide("target", options.target, *target) << formatTable(map);
    if (!options.output.empty()) std::cout << "wrote " << options.output << "\n";
  }
  return {};
}

}  // namespace

VerbAction addMatchVerb(CLI::App& app) {
  auto options = std::make_shared<MatchVerbOptions>();
  app.add_option("SOURCE", options->source, "Skeleton the motion comes from (BVH, glTF, FBX, X, …)")
      ->required();
  app.add_option("TARGET", options->target, "Skeleton the motion goes to")->required();
  app.add_option("-o,--output", options->output,
                 "Write the chain map as JSON (edit it and pass it to retarget)");
  app.add_flag("--json", options->json, "Print the chain map as JSON instead of a table");
  app.add_flag("--geometry-only", options->geometryOnly,
               "Label limbs from geometry only, ignoring name profiles");
  app.add_option("--threshold", options->match.threshold, "Pairs scoring below this stay unmatched (0-1)")
      ->capture_default_str();
  app.add_option("--alpha", options->match.weights.effector, "Weight of the end-effector distance term")
      ->capture_default_str();
  app.add_option("--beta", options->match.weights.root, "Weight of the chain-root distance term")
      ->capture_default_str();
  app.add_option("--gamma", options->match.weights.direction, "Weight of the chain-direction term")
      ->capture_default_str();
  options->import.addTo(app);
  return [options]() -> Status { return runMatch(*options); };
}

}  // namespace rigforge::cli
