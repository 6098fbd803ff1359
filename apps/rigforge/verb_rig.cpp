#include <iostream>
#include <memory>

#include "cli.hpp"
#include "progress_line.hpp"
#include "rigforge/armature/name_profile.hpp"
#include "rigforge/batch/file_jobs.hpp"
#include "rigforge/rig/rigger_choice.hpp"
#include "verbs.hpp"

namespace rigforge::cli {

namespace {

struct RigOptions {
  std::string input;
  std::string output;
  std::string profile = "mixamo";
  std::string weights = "heat";
  std::string rigger = "native";
  std::string config;
  std::string up = "auto";
  std::string report;
  int influences = 4;
  bool force = false;
  bool normalize = false;
};

Status runRig(const RigOptions& options) {
  CharacterRigOptions rigOptions;
  const std::optional<WeightsMethod> method = parseWeightsMethod(options.weights);
  if (!method) {
    return makeError(ErrorCode::kUsage,
                     "--weights: expected heat, voxel or nearest, found '" + options.weights + "'");
  }
  rigOptions.rig.weights.method = *method;
  if (options.influences != 4 && options.influences != 8) {
    return makeError(ErrorCode::kUsage,
                     "--influences: expected 4 or 8, found " + std::to_string(options.influences));
  }
  rigOptions.rig.weights.influences = options.influences;
  rigOptions.rig.force = options.force;
  rigOptions.normalize = options.normalize;
  if (options.up != "auto") {
    rigOptions.prepare.frame.up = parseUpAxis(options.up);
    if (!rigOptions.prepare.frame.up)
      return makeError(ErrorCode::kUsage, "--up: expected auto, y, z, -z or x, found '" + options.up + "'");
  }
  const NameProfile* profile = findNameProfile(options.profile);
  const NameProfile* mixamo = findNameProfile("mixamo");
  if (profile == nullptr || mixamo == nullptr) {
    return makeError(ErrorCode::kUsage,
                     "--profile: expected mixamo, vrm, unity or unreal, found '" + options.profile + "'");
  }
  if (profile != mixamo) rigOptions.jointNames = profileRenaming(*mixamo, *profile);
  if (options.rigger != "native" && options.config.empty()) {
    return makeError(
        ErrorCode::kUsage,
        "--rigger " + options.rigger + ": expected --config FILE naming the external riggers, found none");
  }
  Result<std::unique_ptr<AutoRigger>> rigger = makeRigger(options.rigger, options.config);
  if (!rigger) return rigger.error();

  RigFileJob job;
  job.mesh = options.input;
  job.output = options.output;
  job.report = options.report;
  job.options = rigOptions;
  Result<CharacterRig> rigged = [&] {
    ProgressLine progress("rigging " + options.input + " with " + (*rigger)->name());
    job.options.progress = progress.callback();
    return rigFile(job, **rigger);
  }();
  if (!rigged) return rigged.error();
  for (const std::string& warning : rigged->report.warnings)
    std::cerr << "rigforge: warning: " << warning << "\n";
  std::cout << "rigged " << options.input << " with " << rigged->report.rigger << ": "
            << rigged->character.skeletons.front().jointCount() << " joints, "
            << rigged->character.meshes.size() << " meshes, " << rigged->report.seconds << " s\n";
  if (rigged->report.humanoid)
    std::cout << "humanoid confidence " << rigged->report.humanoid->summary() << "\n";
  std::cout << rigged->placement.sentence() << "\n";
  std::cout << "wrote " << options.output << "\n";
  return {};
}

}  // namespace

VerbAction addRigVerb(CLI::App& app) {
  auto options = std::make_shared<RigOptions>();
  app.add_option("mesh", options->input, "Static mesh or scan to rig (OBJ, PLY, glTF, FBX, blend, …)")
      ->required();
  app.add_option("-o,--output", options->output, "Rigged character to write (.glb or .gltf)")->required();
  app.add_option("--profile", options->profile, "Joint names: mixamo (default), vrm, unity or unreal");
  app.add_option("--weights", options->weights, "Skin weights: heat (default), voxel or nearest");
  app.add_option("--influences", options->influences, "Influences per vertex: 4 (default) or 8");
  app.add_option("--rigger", options->rigger,
                 "native (default) or the name of an external rigger in --config");
  app.add_option("--config", options->config, "RigForge config file listing external riggers (JSON)");
  app.add_option("--up", options->up, "Up axis of the mesh: auto (default), y, z, -z or x");
  app.add_option("--report", options->report, "Write what was detected, assumed and warned as JSON");
  app.add_flag("--force", options->force, "Rig a mesh that does not look humanoid (with a warning)");
  app.add_flag("--normalize", options->normalize,
               "Move the output to the origin facing +Z instead of rigging it where it stands");
  return [options] { return runRig(*options); };
}

}  // namespace rigforge::cli
