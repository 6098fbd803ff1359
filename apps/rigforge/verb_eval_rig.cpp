#include <iostream>
#include <memory>

#include "cli.hpp"
#include "progress_line.hpp"
#include "rigforge/document/atomic_file.hpp"
#include "rigforge/eval/rig_evaluation.hpp"
#include "rigforge/eval/rig_evaluation_report.hpp"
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
  float voxelSize = 0.01f;
  std::string models = "/usr/share/assimp/models";
};

Status runEvalRig(const EvalRigOptions& options) {
  RigEvaluationOptions evaluation;
  evaluation.count = options.count;
  evaluation.seed = options.seed;
  evaluation.real = options.real;
  evaluation.motion = options.motion;
  evaluation.keepDir = options.keep;
  evaluation.skinFrames = options.frames;
  evaluation.voxelSize = options.voxelSize;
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
  app.add_option("--voxel-size", options->voxelSize,
                 "Marching-cubes spacing of the humanoids, metres (default 0.01)");
  app.add_option("--models", options->models, "Folder of the assimp test models")->type_name("DIR");
  return [options] { return runEvalRig(*options); };
}

}  // namespace rigforge::cli
