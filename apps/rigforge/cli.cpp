#include "cli.hpp"

#include <iostream>
#include <string>
#include <vector>

#include "verbs.hpp"

namespace rigforge::cli {

void printError(const Error& error) {
  // Messages quoted from Assimp or a JSON parser may hold line breaks or other control characters: the
  // error stays one line.
  std::string line = error.toString();
  for (char& c : line) {
    if (static_cast<unsigned char>(c) < 0x20) c = ' ';
  }
  std::cerr << "rigforge: " << line << "\n";
}

int run(int argc, char** argv) {
  if (argc >= 2 && std::string(argv[1]) == "studio") {
    const Status status = launchStudio(std::vector<std::string>(argv + 2, argv + argc));
    printError(status.error());
    return kExitBadInput;
  }
  CLI::App app{"RigForge: load, convert, rig, solve IK and retarget humanoid characters and motion.",
               "rigforge"};
  app.require_subcommand(1);
  app.set_version_flag("--version", "rigforge 0.1.0");

  struct Verb {
    CLI::App* command;
    VerbAction action;
  };
  std::vector<Verb> verbs;
  const auto add = [&](const char* name, const char* description, VerbAction (*registerVerb)(CLI::App&)) {
    CLI::App* command = app.add_subcommand(name, description);
    verbs.push_back({command, registerVerb(*command)});
  };
  add("info", "Describe a character or motion file: meshes, skins, joints, clips, size, units.", addInfoVerb);
  add("convert", "Convert any supported file to glTF/GLB or BVH.", addConvertVerb);
  add("demo",
      "Run the main job on built-in defaults: rig HUMAN.blend, retarget CMU 01_01.bvh onto it, draw both.",
      addDemoVerb);
  add("ik", "Solve IK for one pose (chains towards target positions) and write the posed character.",
      addIkVerb);
  add("bench-ik", "Compare every IK solver and orocos KDL on the same seeded chains and targets.",
      addBenchIkVerb);
  add("match", "Match the limbs of two skeletons and print or write the chain map.", addMatchVerb);
  add("render", "Draw a contact sheet (PNG) of a character or motion: skeleton, mesh, weights, side by side.",
      addRenderVerb);
  add("rig", "Rig a static human mesh or scan: fit a humanoid skeleton and compute skin weights.",
      addRigVerb);
  add("weights", "Recompute the skin weights of a character's meshes (heat, voxel or nearest bone).",
      addWeightsVerb);
  add("retarget", "Put a motion on another character (automatic chain map, IK cleanup, foot contacts).",
      addRetargetVerb);
  add("eval-rig", "Measure the native rigger on synthetic humanoids and real meshes against the targets.",
      addEvalRigVerb);
  add("study", "Compare rigging or retargeting methods over many inputs and write a report (HTML, CSV, JSON).",
      addStudyVerb);
  add("batch", "Run a manifest of rig, retarget and convert jobs on all cores, resumable; or submit it to Slurm.",
      addBatchVerb);
  add("studio", "Open the interactive editor (rigforge-studio) on the given files.", addStudioVerb);

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);
    return code == 0 ? kExitSuccess : kExitBadUsage;
  }
  for (const Verb& verb : verbs) {
    if (!verb.command->parsed()) continue;
    const Status status = verb.action();
    if (status.ok()) return kExitSuccess;
    printError(status.error());
    return status.error().code == ErrorCode::kUsage ? kExitBadUsage : kExitBadInput;
  }
  return kExitBadUsage;
}

}  // namespace rigforge::cli
