#include <charconv>
#include <cmath>
#include <filesystem>
#include <iostream>
#include <memory>

#include "cli.hpp"
#include "progress_line.hpp"
#include "rigforge/document/atomic_file.hpp"
#include "rigforge/eval/reference_skin_report.hpp"
#include "rigforge/eval/rig_evaluation.hpp"
#include "rigforge/eval/rig_evaluation_report.hpp"
#include "rigforge/io/character_file.hpp"
#include "verbs.hpp"

namespace rigforge::cli {

namespace {

struct EvalRigOptions {
  int count = 100;
  std::uint32_t seed = 1;
  bool real = false;
  std::string json;
  std::string report;
  std::string motion;
  std::string keep;
  std::string weights = "heat";
  int frames = 24;
  float voxelSize = 0.0f;  // 0: 0.01 m, or 0.005 m for hands with separate fingers
  std::string fingers = "none";
  bool separateParts = false;
  std::string models = "/usr/share/assimp/models";
  std::vector<std::string> skinReferences;
  int skinSynthetic = 0;
  std::string methods = "heat,voxel,nearest";
};

// One entry of --methods: NAME[:KEY=VALUE]…, NAME heat, voxel or nearest; keys influences (4 or 8), smooth
// (passes), c (bone heat's constant) and alignment (its normal alignment).
Result<ReferenceSkinMethod> parseSkinMethod(const std::string& text) {
  ReferenceSkinMethod method;
  method.name = text;
  std::vector<std::string> parts;
  for (size_t start = 0;;) {
    const size_t colon = text.find(':', start);
    parts.push_back(text.substr(start, colon - start));
    if (colon == std::string::npos) break;
    start = colon + 1;
  }
  const std::optional<WeightsMethod> kind = parseWeightsMethod(parts.front());
  const auto usage = [&text](const std::string& what) {
    return makeError(ErrorCode::kUsage, "--methods: '" + text + "': expected " + what);
  };
  if (!kind) return usage("heat, voxel or nearest before the first ':'");
  method.weights.method = *kind;
  for (size_t i = 1; i < parts.size(); ++i) {
    const size_t equals = parts[i].find('=');
    const std::string key = parts[i].substr(0, equals);
    const std::string value = equals == std::string::npos ? "" : parts[i].substr(equals + 1);
    double number = 0.0;
    const auto [end, failure] = std::from_chars(value.data(), value.data() + value.size(), number);
    if (value.empty() || failure != std::errc() || end != value.data() + value.size() ||
        !std::isfinite(number))
      return usage("KEY=NUMBER after ':', found '" + parts[i] + "'");
    const bool whole = number == std::floor(number);
    if (key == "influences" && (number == 4 || number == 8)) {
      method.weights.influences = static_cast<int>(number);
    } else if (key == "smooth" && whole && number >= 0 && number <= 1000) {
      method.weights.smoothIterations = static_cast<int>(number);
    } else if (key == "c" && number > 0 && number <= 1e6) {
      method.weights.heat.heatConstant = number;
    } else if (key == "alignment" && number >= 0 && number <= 10) {
      method.weights.heat.normalAlignment = static_cast<float>(number);
    } else {
      return usage("influences=4|8, smooth=0…1000, c=C > 0 or alignment=0…10, found '" + parts[i] + "'");
    }
  }
  return method;
}

Status runSkinReferences(const EvalRigOptions& options) {
  ReferenceSkinOptions reference;
  reference.framesPerClip = options.frames;
  for (size_t start = 0;;) {
    const size_t comma = options.methods.find(',', start);
    Result<ReferenceSkinMethod> method = parseSkinMethod(options.methods.substr(start, comma - start));
    if (!method) return method.error();
    reference.methods.push_back(std::move(*method));
    if (comma == std::string::npos) break;
    start = comma + 1;
  }
  std::vector<ReferenceSkinEvaluation> evaluations;
  for (int i = 0; i < options.skinSynthetic; ++i) {
    const std::uint32_t seed = options.seed + static_cast<std::uint32_t>(i);
    std::unique_ptr<ProgressLine> progress =
        std::make_unique<ProgressLine>("eval-rig: synthetic humanoid, seed " + std::to_string(seed));
    Result<ReferenceSkinEvaluation> evaluation =
        evaluateSyntheticReferenceSkin(seed, options.voxelSize > 0.0f ? options.voxelSize : 0.01f,
                                       options.motion, options.models, reference);
    progress.reset();
    if (!evaluation) return evaluation.error();
    evaluations.push_back(std::move(*evaluation));
  }
  for (const std::string& path : options.skinReferences) {
    Result<Character> character = loadCharacter(path);
    if (!character) return character.error();
    std::unique_ptr<ProgressLine> progress = std::make_unique<ProgressLine>("eval-rig: " + path);
    Result<ReferenceSkinEvaluation> evaluation = evaluateAgainstReferenceSkin(*character, reference);
    progress.reset();
    if (!evaluation) return evaluation.error();
    evaluation->name = std::filesystem::path(path).filename().string();
    evaluations.push_back(std::move(*evaluation));
  }
  const std::string markdown = referenceSkinToMarkdown(evaluations);
  if (!options.report.empty()) {
    if (Status status = writeFileAtomically(options.report, markdown); !status) return status;
  }
  if (!options.json.empty()) {
    nlohmann::json all = nlohmann::json::array();
    for (const ReferenceSkinEvaluation& evaluation : evaluations) all.push_back(toJson(evaluation));
    if (Status status = writeFileAtomically(options.json, all.dump(2) + "\n"); !status) return status;
  }
  if (options.report.empty()) {
    std::cout << markdown;
    return {};
  }
  for (const ReferenceSkinEvaluation& evaluation : evaluations) {
    for (const ReferenceSkinMethodResult& method : evaluation.methods) {
      std::cout << evaluation.name << ", " << method.method << ": ";
      if (!method.error.empty()) {
        std::cout << "failed: " << method.error << "\n";
        continue;
      }
      const std::vector<std::string> lines = referenceSkinTargetLines(method);
      for (size_t i = 0; i < lines.size(); ++i) std::cout << (i == 0 ? "" : "; ") << lines[i];
      std::cout << "\n";
    }
  }
  std::cout << "report written to " << options.report << "\n";
  return {};
}

Status runEvalRig(const EvalRigOptions& options) {
  if (!options.skinReferences.empty() || options.skinSynthetic > 0) return runSkinReferences(options);
  RigEvaluationOptions evaluation;
  const std::optional<SyntheticFingers> fingers = parseSyntheticFingers(options.fingers);
  if (!fingers)
    return makeError(ErrorCode::kUsage,
                     "--fingers: expected none, spread, together or fused, found '" + options.fingers + "'");
  evaluation.fingers = *fingers;
  evaluation.separateParts = options.separateParts;
  const bool separate = *fingers == SyntheticFingers::kSpread || *fingers == SyntheticFingers::kTogether;
  evaluation.count = options.count;
  evaluation.seed = options.seed;
  evaluation.real = options.real;
  evaluation.motion = options.motion;
  evaluation.keepDir = options.keep;
  evaluation.skinFrames = options.frames;
  evaluation.voxelSize = options.voxelSize > 0.0f ? options.voxelSize : separate ? 0.005f : 0.01f;
  evaluation.modelsDir = options.models;
  const std::optional<WeightsMethod> method = parseWeightsMethod(options.weights);
  if (!method)
    return makeError(ErrorCode::kUsage,
                     "--weights: expected heat, voxel or nearest, found '" + options.weights + "'");
  evaluation.weights = *method;
  std::unique_ptr<ProgressLine> progress;
  evaluation.progress = [&progress](int done, int total, const std::string& next) {
    progress.reset();
    progress = std::make_unique<ProgressLine>("eval-rig " + std::to_string(done + 1) + "/" +
                                              std::to_string(total) + ": " + next);
  };
  Result<RigEvaluation> result = runRigEvaluation(evaluation);
  progress.reset();
  if (!result) return result.error();

  const std::string markdown = rigEvaluationToMarkdown(*result);
  if (!options.report.empty()) {
    if (Status status = writeFileAtomically(options.report, markdown); !status) return status;
  }
  if (!options.json.empty()) {
    if (Status status = writeFileAtomically(options.json, toJson(*result).dump(2) + "\n"); !status)
      return status;
  }
  if (options.report.empty()) {
    std::cout << markdown;
  } else {
    for (const std::string& line : rigTargetLines(result->summary)) std::cout << line << "\n";
    for (const RigCaseResult& c : result->real) {
      std::cout << c.name << ": " << (c.valid ? "valid rig" : "no valid rig: " + c.error)
                << ", joints inside " << c.inside.inside << "/" << (c.inside.inside + c.inside.outside);
      if (c.hasSkin)
        std::cout << ", torn vertices " << c.skin.tornVertices << ", stuck vertices " << c.skin.stuckVertices;
      std::cout << "\n";
    }
    std::cout << "report written to " << options.report << "\n";
  }
  return {};
}

}  // namespace

VerbAction addEvalRigVerb(CLI::App& app) {
  auto options = std::make_shared<EvalRigOptions>();
  app.add_option("--count", options->count, "Synthetic humanoids to rig and measure (default 100)");
  app.add_option("--seed", options->seed, "First seed of the synthetic humanoids (default 1)");
  app.add_flag("--real", options->real, "Also HUMAN.blend and BCN_Epileptic.X (Debian's assimp-testmodels)");
  app.add_option("--json", options->json, "Write every measurement as JSON")->type_name("FILE");
  app.add_option("-o,--output", options->report, "Write the Markdown report here instead of printing it")
      ->type_name("FILE");
  app.add_option("--motion", options->motion, "Clip the skins play (default: CMU 01_01.bvh)")
      ->type_name("FILE");
  app.add_option("--keep", options->keep, "Folder to write every rigged character into (.glb)")
      ->type_name("DIR");
  app.add_option("--weights", options->weights,
                 "Skin weights of the evaluated rigs: heat (default), voxel, nearest");
  app.add_option("--frames", options->frames, "Frames of the clip each skin check compares (default 24)");
  app.add_option(
      "--voxel-size", options->voxelSize,
      "Marching-cubes spacing of the humanoids, metres (default 0.01; 0.005 with spread or together "
      "fingers, which need at most that)");
  app.add_flag("--separate-parts", options->separateParts,
               "Build the synthetic humanoids of separate overlapping pieces (head, chest, pelvis, every limb "
               "segment, each hand), as game characters often are");
  app.add_option(
      "--fingers", options->fingers,
      "The synthetic humanoids' hands: none (paddles, default), spread, together or fused; the report "
      "gives the fingers' joint error apart from the body's");
  app.add_option("--models", options->models, "Folder of the assimp test models")->type_name("DIR");
  app.add_option("--skin-reference", options->skinReferences,
                 "Instead of the humanoid run: re-weight this skinned file on its own skeleton with each of "
                 "--methods and compare with its own skin over its clips (repeatable)")
      ->type_name("FILE");
  app.add_option(
         "--skin-synthetic", options->skinSynthetic,
         "Instead of the humanoid run: N synthetic humanoids from --seed with their generator's designed "
         "skin as the reference, playing --motion, compared like --skin-reference")
      ->type_name("N");
  app.add_option(
      "--methods", options->methods,
      "With --skin-reference or --skin-synthetic: comma-separated "
      "NAME[:KEY=VALUE]…, NAME heat, voxel or nearest, keys influences=4|8, smooth=N, c=C (bone heat's "
      "constant), alignment=K (its normal alignment) (default heat,voxel,nearest)");
  return [options] { return runEvalRig(*options); };
}

}  // namespace rigforge::cli
