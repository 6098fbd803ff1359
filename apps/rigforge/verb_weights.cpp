#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>

#include "cli.hpp"
#include "import_flags.hpp"
#include "progress_line.hpp"
#include "rigforge/document/atomic_file.hpp"
#include "rigforge/io/character_file.hpp"
#include "rigforge/rig/rig_report_json.hpp"
#include "rigforge/rig/weights_character.hpp"
#include "verbs.hpp"

namespace rigforge::cli {

namespace {

struct WeightsVerbOptions {
  std::string input;
  std::string output;
  std::string report;
  ImportFlags import;
  std::string method = "heat";
  std::string fallback = "nearest";
  std::string joints = "rest";
  int influences = 4;
  int smooth = 0;
  int voxelResolution = 128;
  double heatConstant = HeatOptions{}.heatConstant;
  float normalAlignment = HeatOptions{}.normalAlignment;
};

Status runWeights(const WeightsVerbOptions& options) {
  Result<ImportOptions> importOptions = options.import.toOptions();
  if (!importOptions) return importOptions.error();
  CharacterWeightsOptions weightsOptions;
  // Both names are checked by CLI11 (IsMember).
  weightsOptions.weights.method = parseWeightsMethod(options.method).value_or(weightsOptions.weights.method);
  weightsOptions.weights.heatFallback =
      parseWeightsMethod(options.fallback).value_or(weightsOptions.weights.heatFallback);
  weightsOptions.weights.influences = options.influences;
  weightsOptions.weights.smoothIterations = options.smooth;
  weightsOptions.weights.voxel.resolution = options.voxelResolution;
  weightsOptions.weights.heat.heatConstant = options.heatConstant;
  weightsOptions.weights.heat.normalAlignment = options.normalAlignment;
  weightsOptions.jointSource =
      options.joints == "bind" ? WeightsJointSource::kBind : WeightsJointSource::kRest;

  Result<Character> loaded = [&] {
    ProgressLine progress("loading " + options.input);
    return loadCharacter(options.input, *importOptions);
  }();
  if (!loaded) return loaded.error();
  Character& character = *loaded;
  Result<CharacterWeightsReport> report = [&] {
    ProgressLine progress("computing " + options.method + " weights");
    CharacterWeightsOptions shown = weightsOptions;  // with a callback that refers to `progress`
    shown.weights.progress = progress.callback();
    return recomputeCharacterWeights(character, shown);
  }();
  if (!report) {
    Error error = report.error();
    if (error.file.empty()) error.file = options.input;
    return error;
  }
  {
    ProgressLine progress("writing " + options.output);
    if (Status status = saveCharacter(character, options.output); !status) return status;
  }
  if (!options.report.empty()) {
    if (Status status = writeFileAtomically(options.report, toJson(*report, character).dump(2) + "\n");
        !status)
      return status;
  }
  for (const std::string& warning : report->warnings) std::cerr << "rigforge: warning: " << warning << "\n";
  for (const SkeletonWeightsReport& skeleton : report->skeletons) {
    std::cout << "skeleton '" << character.skeletons[skeleton.skeleton].name << "': " << skeleton.meshes
              << " meshes, " << skeleton.vertices << " welded vertices (" << skeleton.originalVertices
              << " original), " << skeleton.bones << " bones, " << skeleton.weights.components.size()
              << " components, " << toString(skeleton.weights.requested) << " weights, "
              << skeleton.weights.fallbackCount() << " fallbacks\n";
    for (const std::string& sentence : skeleton.weights.sentences()) std::cout << "  " << sentence << "\n";
  }
  std::cout << "wrote " << options.output << "\n";
  return {};
}

}  // namespace

VerbAction addWeightsVerb(CLI::App& app) {
  auto options = std::make_shared<WeightsVerbOptions>();
  app.add_option("CHARACTER", options->input, "Character with a skeleton and meshes (glTF, GLB, FBX, X, …)")
      ->required();
  app.add_option("-o,--output", options->output, "Output file: .glb or .gltf")->required();
  app.add_option("--method", options->method, "Skin weights method")
      ->check(CLI::IsMember({"heat", "voxel", "nearest"}))
      ->type_name("heat|voxel|nearest");
  app.add_option("--influences", options->influences, "Influences per vertex")
      ->check(CLI::IsMember({4, 8}))
      ->type_name("4|8");
  app.add_option("--fallback", options->fallback, "Method for a mesh piece bone heat cannot solve")
      ->check(CLI::IsMember({"voxel", "nearest"}))
      ->type_name("voxel|nearest");
  app.add_option("--smooth", options->smooth, "Neighbour-averaging passes after the method")
      ->check(CLI::Range(0, 1000))
      ->type_name("N");
  app.add_option("--heat-constant", options->heatConstant,
                 "Bone heat's c: larger keeps each bone's weight closer to its own part (default 4; Baran & "
                 "Popović: 1)")
      ->check(CLI::Range(1e-3, 1e6))
      ->type_name("C");
  app.add_option("--normal-alignment", options->normalAlignment,
                 "Bone heat: prefer the bone behind the surface, exponent of |cos| of the angle between the "
                 "vertex normal and the bone (default 1; 0: plain distance)")
      ->check(CLI::Range(0.0, 10.0))
      ->type_name("K");
  app.add_option("--voxel-resolution", options->voxelResolution,
                 "Voxels along the longest side (voxel method)")
      ->check(CLI::Range(8, 1024))
      ->type_name("N");
  app.add_option("--joints", options->joints,
                 "Joint positions: the rest pose (as placed by hand) or the old skin's bind pose")
      ->check(CLI::IsMember({"rest", "bind"}))
      ->type_name("rest|bind");
  app.add_option("--report", options->report, "Write a JSON report of methods and fallbacks")
      ->type_name("FILE");
  options->import.addTo(app);
  return [options] { return runWeights(*options); };
}

}  // namespace rigforge::cli
