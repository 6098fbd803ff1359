#include <filesystem>
#include <iostream>
#include <memory>
#include <string>
#include <vector>

#include "cli.hpp"
#include "verbs.hpp"

namespace rigforge::cli {

namespace {

struct DemoOptions {
  std::string mesh = "/usr/share/assimp/models/BLEND/HUMAN.blend";
  std::string motion = "/usr/share/assimp/models/BVH/01_01.bvh";
  std::string outputDir = "rigforge-demo";
};

// Runs one `rigforge` command line as the demo's step, printing it first so that a user can repeat it.
Status runStep(std::vector<std::string> arguments) {
  std::cout << "\n$ rigforge";
  for (const std::string& argument : arguments) std::cout << ' ' << argument;
  std::cout << '\n' << std::flush;
  arguments.insert(arguments.begin(), "rigforge");
  std::vector<char*> argv;
  for (std::string& argument : arguments) argv.push_back(argument.data());
  const int exitCode = run(static_cast<int>(argv.size()), argv.data());
  if (exitCode == kExitSuccess) return {};
  return makeError(ErrorCode::kInvalidData, "the demo step `rigforge " + arguments[1] +
                                                "` failed (exit code " + std::to_string(exitCode) +
                                                ", its message is above)");
}

// The main job on built-in defaults: rig the static mesh, put the motion on it, and draw both.
Status runDemo(const DemoOptions& options) {
  std::error_code ec;
  std::filesystem::create_directories(options.outputDir, ec);
  if (ec)
    return makeError(ErrorCode::kIo, "cannot create the output folder: " + ec.message(), options.outputDir);
  const std::filesystem::path folder(options.outputDir);
  const std::string meshStem = std::filesystem::path(options.mesh).stem().string();
  const std::string motionStem = std::filesystem::path(options.motion).stem().string();
  const std::string rigged = (folder / (meshStem + ".glb")).string();
  const std::string animated = (folder / (meshStem + "_" + motionStem + ".glb")).string();

  std::cout << "demo: rig " << options.mesh << ", retarget " << options.motion << " onto it, draw both\n";
  if (Status status = runStep({"rig", options.mesh, "-o", rigged}); !status) return status;
  if (Status status = runStep({"render", rigged, "--weights", "LeftForeArm", "--size", "320x480", "-o",
                               (folder / (meshStem + "_rig.png")).string()});
      !status) {
    return status;
  }
  if (Status status = runStep({"retarget", "--source", options.motion, "--target", rigged, "-o", animated});
      !status) {
    return status;
  }
  if (Status status = runStep({"render", animated, "--compare", options.motion, "--contacts", "-o",
                               (folder / (meshStem + "_" + motionStem + ".png")).string()});
      !status) {
    return status;
  }
  std::cout << "\ndemo: " << animated << " is " << options.mesh << " playing " << options.motion
            << "; open it in Blender or any glTF viewer\n";
  return {};
}

}  // namespace

VerbAction addDemoVerb(CLI::App& app) {
  auto options = std::make_shared<DemoOptions>();
  app.add_option("--mesh", options->mesh, "Static human mesh to rig (default: BLEND/HUMAN.blend)")
      ->type_name("FILE");
  app.add_option("--motion", options->motion, "Motion to put on it (default: CMU 01_01.bvh)")
      ->type_name("FILE");
  app.add_option("-o,--output", options->outputDir, "Output folder")->type_name("DIR");
  return [options] { return runDemo(*options); };
}

}  // namespace rigforge::cli
