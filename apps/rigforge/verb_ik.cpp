#include <charconv>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <memory>

#include "import_flags.hpp"
#include "joint_names.hpp"
#include "rigforge/ik/armature_file.hpp"
#include "rigforge/ik/armature_solver.hpp"
#include "rigforge/io/character_file.hpp"
#include "rigforge/kinematics/clip_sampler.hpp"
#include "rigforge/kinematics/pose_clip.hpp"
#include "verbs.hpp"

namespace rigforge::cli {

namespace {

struct IkOptions {
  std::string input;
  std::string output;
  ImportFlags import;
  std::vector<std::string> chains;     // ROOT:EFFECTOR, or ROOT alone with --to
  std::vector<std::string> effectors;  // --to EFFECTOR, one per --chain, or none
  std::vector<std::string> targets;    // x,y,z, one per chain
  std::string solver = "fabrik";
  std::vector<std::string> parameters;  // k=v
  std::string armature;
  std::string mode;
  std::string clip;
  int frame = 0;
  int iterations = 50;
  double tolerance = 1e-4;
};

Result<Vec3> parseTarget(const std::string& text, size_t index) {
  Vec3 value;
  std::string_view rest = text;
  for (int axis = 0; axis < 3; ++axis) {
    const size_t comma = rest.find(',');
    if ((axis < 2) == (comma == std::string_view::npos)) break;
    const std::string_view part = axis < 2 ? rest.substr(0, comma) : rest;
    float component = 0.0f;
    const auto [end, ec] = std::from_chars(part.data(), part.data() + part.size(), component);
    if (ec != std::errc() || end != part.data() + part.size() || !std::isfinite(component)) break;
    value[axis] = component;
    if (axis == 2) return value;
    rest = rest.substr(comma + 1);
  }
  return makeError(ErrorCode::kUsage, "--target " + std::to_string(index + 1) +
                                          ": expected x,y,z in metres, found '" + text + "'");
}

// Root and effector of the c-th --chain: ROOT:EFFECTOR split where both sides are joints, or ROOT with --to.
Result<JointPair> chainJoints(const IkOptions& options, const Skeleton& skeleton, size_t c) {
  if (options.effectors.empty()) return splitJointPair(skeleton, options.chains[c], "--chain", options.input);
  const JointPair pair{options.chains[c], options.effectors[c]};
  if (Result<int> root = findArgumentJoint(skeleton, pair.root, "--chain", options.input); !root)
    return root.error();
  if (Result<int> effector = findArgumentJoint(skeleton, pair.effector, "--to", options.input); !effector)
    return effector.error();
  return pair;
}

Result<IkArmature> armatureFromFlags(const IkOptions& options, const Skeleton& skeleton) {
  IkArmature armature;
  if (!options.armature.empty()) {
    Result<ArmatureFile> file = loadArmature(options.armature, skeleton);
    if (!file) return file.error();
    for (const std::string& warning : file->warnings) {
      std::cerr << "rigforge: warning: " << options.armature << ":" << warning << "\n";
    }
    armature = std::move(file->armature);
  }
  const std::optional<SolverKind> kind = parseSolverKind(options.solver);
  if (!kind)
    return makeError(ErrorCode::kUsage, "--solver: expected a solver name, found '" + options.solver + "'");
  if (!options.effectors.empty() && options.effectors.size() != options.chains.size()) {
    return makeError(ErrorCode::kUsage,
                     "expected one --to EFFECTOR per --chain ROOT (" + std::to_string(options.chains.size()) +
                         "), found " + std::to_string(options.effectors.size()),
                     options.input, "--to");
  }
  for (size_t c = 0; c < options.chains.size(); ++c) {
    Result<JointPair> pair = chainJoints(options, skeleton, c);
    if (!pair) return pair.error();
    Result<IkChain> chain = makeChain(skeleton, pair->root, pair->effector);
    if (!chain) {
      Error error = chain.error();
      error.file = options.input;
      error.location = "--chain";
      return error;
    }
    chain->solver = *kind;
    armature.chains.push_back({std::move(*chain), 0});
  }
  if (armature.chains.empty()) {
    return makeError(ErrorCode::kUsage, "expected --chain ROOT:EFFECTOR or --armature FILE, found neither");
  }
  for (const std::string& parameter : options.parameters) {
    const size_t equals = parameter.find('=');
    if (equals == std::string::npos) {
      return makeError(ErrorCode::kUsage, "--param: expected NAME=VALUE, found '" + parameter + "'");
    }
    for (ArmatureChain& entry : armature.chains) {
      Status status =
          setSolverParameter(entry.chain.settings, parameter.substr(0, equals), parameter.substr(equals + 1));
      if (!status)
        return makeError(ErrorCode::kUsage, "--param: " + status.error().message, {},
                         status.error().location);
    }
  }
  if (!options.mode.empty()) {
    const std::optional<ArmatureMode> mode = parseArmatureMode(options.mode);
    if (!mode)
      return makeError(
          ErrorCode::kUsage,
          "--mode: expected sequential, multi-fabrik, jacobian or priority, found '" + options.mode + "'");
    armature.mode = *mode;
  }
  return armature;
}

Result<Pose> startPose(const IkOptions& options, const Character& character, int& skeletonIndex) {
  skeletonIndex = 0;
  if (options.clip.empty()) return Pose::rest(character.skeletons[0]);
  const int clip = character.findClip(options.clip);
  if (clip < 0) {
    std::string available;
    for (const AnimationClip& each : character.clips)
      available += (available.empty() ? "" : ", ") + each.name;
    return makeError(ErrorCode::kUsage,
                     "--clip: expected one of [" + available + "], found '" + options.clip + "'",
                     options.input);
  }
  const AnimationClip& animation = character.clips[clip];
  skeletonIndex = animation.skeleton;
  const float fps = animation.estimatedFps();
  const int frames = fps > 0.0f ? static_cast<int>(std::lround(animation.duration() * fps)) + 1 : 1;
  if (options.frame < 0 || options.frame >= frames) {
    return makeError(ErrorCode::kUsage,
                     "--frame: expected a frame in [0, " + std::to_string(frames - 1) + "], found " +
                         std::to_string(options.frame),
                     options.input);
  }
  const float time = animation.startTime() + (fps > 0.0f ? static_cast<float>(options.frame) / fps : 0.0f);
  return samplePose(character.skeletons[skeletonIndex], animation, time);
}

Status runIk(const IkOptions& options) {
  Result<ImportOptions> importOptions = options.import.toOptions();
  if (!importOptions) return importOptions.error();
  Result<Character> loaded = loadCharacter(options.input, *importOptions);
  if (!loaded) return loaded.error();
  Character& character = *loaded;
  if (character.skeletons.empty() || character.skeletons[0].empty()) {
    return makeError(ErrorCode::kUsage, "expected a character with a skeleton, found none", options.input);
  }
  int skeletonIndex = 0;
  Result<Pose> pose = startPose(options, character, skeletonIndex);
  if (!pose) return pose.error();
  const Skeleton& skeleton = character.skeletons[skeletonIndex];
  Result<IkArmature> armature = armatureFromFlags(options, skeleton);
  if (!armature) return armature.error();
  const size_t chains = armature->chains.size();
  if (options.targets.size() != chains) {
    return makeError(ErrorCode::kUsage, "--target: expected " + std::to_string(chains) +
                                            " targets (one per chain, in order), found " +
                                            std::to_string(options.targets.size()));
  }
  std::vector<IkTarget> targets(chains);
  for (size_t c = 0; c < chains; ++c) {
    Result<Vec3> position = parseTarget(options.targets[c], c);
    if (!position) return position.error();
    targets[c].position = *position;
  }
  ArmatureSolver solver;
  if (Status status = solver.bind(skeleton, *armature); !status) return status;
  SolveParameters parameters;
  parameters.maxIterations = options.iterations;
  parameters.tolerance = options.tolerance;
  std::vector<SolveResult> results(chains);
  Result<ArmatureSolveSummary> summary = solver.solve(*pose, targets, parameters, results);
  if (!summary) return summary.error();

  for (size_t c = 0; c < chains; ++c) {
    const SolveResult& r = results[c];
    std::printf("chain %s (%s): %s, %d iterations, position error %.6f m%s%s\n",
                armature->chains[c].chain.name.c_str(), toString(armature->chains[c].chain.solver),
                r.converged ? "converged" : "not converged", r.iterations, r.positionError,
                targets[c].orientation
                    ? (", orientation error " + std::to_string(r.orientationError) + " rad").c_str()
                    : "",
                r.reachable ? "" : ", target out of reach");
  }
  std::printf("armature (%s): %s after %d %s\n", toString(armature->mode),
              summary->converged ? "converged" : "not converged", summary->iterations,
              armature->mode == ArmatureMode::kSequential || armature->mode == ArmatureMode::kPriority
                  ? "passes"
                  : "iterations");
  character.clips.clear();
  // The solved pose as the character's only clip: one key per joint at time 0.
  const std::vector<float> time = {0.0f};
  character.clips.push_back(bakeClip(skeleton, pose->local, time, "ik", skeletonIndex, BakedTracks::kEvery));
  if (Status status = saveCharacter(character, options.output); !status) return status;
  std::printf("wrote %s\n", options.output.c_str());
  return {};
}

}  // namespace

VerbAction addIkVerb(CLI::App& app) {
  auto options = std::make_shared<IkOptions>();
  app.footer(
      "Solves one pose (the rest pose, or --frame N of --clip NAME) and writes the character with the solved "
      "pose as its only clip, a one-frame clip named \"ik\" (rest pose and skins unchanged, so viewers show "
      "the pose when they play the clip and the rest pose stays available). Targets are model-space "
      "positions in metres, one --target per chain in order. Several --chain flags (or --armature FILE) are "
      "solved together in --mode.");
  app.add_option("CHARACTER", options->input, "Character or motion file (glTF, GLB, BVH, FBX, …)")
      ->required();
  app.add_option("-o,--output", options->output, "Output file: .glb, .gltf or .bvh")->required();
  options->import.addTo(app);
  app.add_option("--chain", options->chains,
                 "Chain ROOT:EFFECTOR by joint names (repeatable); names may contain ':', the split that "
                 "names two joints is used")
      ->type_name("ROOT:EFFECTOR");
  app.add_option("--to", options->effectors,
                 "Effector of each --chain, which then names the root alone (one --to per --chain, in order)")
      ->type_name("EFFECTOR");
  app.add_option("--target", options->targets, "Effector target x,y,z in model space, metres (one per chain)")
      ->type_name("X,Y,Z");
  app.add_option("--solver", options->solver,
                 "Solver of the --chain chains: jacobian-transpose, pseudo-inverse, dls, sdls, ccd-backward, "
                 "ccd-forward, fabrik, two-bone, hybrid")
      ->type_name("NAME");
  app.add_option("--param", options->parameters, "Solver parameter NAME=VALUE for every chain (repeatable)")
      ->type_name("NAME=VALUE");
  app.add_option("--armature", options->armature, "IK armature file (JSON, kind ik-armature)")
      ->type_name("FILE");
  app.add_option("--mode", options->mode, "Armature mode: sequential, multi-fabrik, jacobian, priority")
      ->type_name("MODE");
  app.add_option("--clip", options->clip, "Start from a frame of this clip instead of the rest pose")
      ->type_name("NAME");
  app.add_option("--frame", options->frame, "Frame of --clip to start from (0-based)")->type_name("N");
  app.add_option("--iterations", options->iterations, "Iterations at most")
      ->type_name("N")
      ->check(CLI::PositiveNumber);
  app.add_option("--tolerance", options->tolerance, "Position tolerance, metres")
      ->type_name("M")
      ->check(CLI::PositiveNumber);
  return [options] { return runIk(*options); };
}

}  // namespace rigforge::cli
