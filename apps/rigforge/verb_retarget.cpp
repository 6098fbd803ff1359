#include <algorithm>
#include <atomic>
#include <chrono>
#include <filesystem>
#include <iomanip>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <numbers>
#include <optional>
#include <sstream>
#include <thread>

#include "cli.hpp"
#include "import_flags.hpp"
#include "progress_line.hpp"
#include "rigforge/armature/chain_map_file.hpp"
#include "rigforge/batch/file_jobs.hpp"
#include "verbs.hpp"

namespace rigforge::cli {

namespace {

struct RetargetVerbOptions {
  std::vector<std::string> sources;
  std::string clip;
  std::string target;
  std::string output;
  std::string map;
  std::string solver;
  std::string indexing = "arc-length";
  std::string sourcePose = "auto";
  std::string targetPose = "auto";
  float limbScale = 1.0f;
  float rootScale = 1.0f;
  bool inPlace = false;
  bool noContacts = false;
  bool smooth = false;
  float fps = 0.0f;
  bool json = false;
  int jobs = 0;
  ImportFlags import;
};

// One source's outcome, printed in source order once every job is done.
struct SourceOutcome {
  std::string source;
  std::string output;
  std::string clip;
  Status status;
  RetargetMetrics metrics;
  ReferencePoseInfo sourceReference;
  ReferencePoseInfo targetReference;
  double seconds = 0.0;  // load + retarget + write, seconds
};

// Where the result of source `index` goes: OUT itself for one source; otherwise OUT with "{}" replaced by the
// source's file stem, or OUT/<stem>.glb when OUT is a folder (a path without an extension).
std::string outputPathFor(const RetargetVerbOptions& options, size_t index) {
  if (options.sources.size() == 1) return options.output;
  const std::string stem = std::filesystem::path(options.sources[index]).stem().string();
  std::string pattern = options.output;
  if (const size_t at = pattern.find("{}"); at != std::string::npos) return pattern.replace(at, 2, stem);
  return (std::filesystem::path(options.output) / (stem + ".glb")).string();
}

Result<ReferencePoseChoice> referencePoseArgument(const std::string& text, const std::string& argument) {
  if (const std::optional<ReferencePoseChoice> choice = parseReferencePoseChoice(text)) return *choice;
  return makeError(ErrorCode::kUsage,
                   argument + ": expected auto, rest, first or a frame number, found '" + text + "'");
}

Result<RetargetOptions> toRetargetOptions(const RetargetVerbOptions& options) {
  RetargetOptions result;
  if (!options.solver.empty()) {
    const std::optional<SolverKind> kind = parseSolverKind(options.solver);
    if (!kind)
      return makeError(
          ErrorCode::kUsage,
          "--solver: expected a solver name (two-bone, fabrik, dls, ccd, …), found '" + options.solver + "'");
    result.ik.solver = kind;
  }
  const std::optional<JointIndexing> indexing = parseJointIndexing(options.indexing);
  if (!indexing) {
    return makeError(ErrorCode::kUsage,
                     "--indexing: expected index, arc-length or nearest, found '" + options.indexing + "'");
  }
  result.indexing = *indexing;
  for (const auto& [name, value] :
       {std::pair{"--limb-scale", options.limbScale}, std::pair{"--root-scale", options.rootScale}}) {
    if (!std::isfinite(value))
      return makeError(ErrorCode::kUsage,
                       std::string(name) + ": expected a finite number, found " + std::to_string(value));
  }
  result.limbScale = options.limbScale;
  result.root.rootScale = options.rootScale;
  result.root.inPlace = options.inPlace;
  result.contacts.enabled = !options.noContacts;
  result.smoothing.enabled = options.smooth;
  result.bake.fps = options.fps;
  return result;
}

SourceOutcome retargetOne(const RetargetVerbOptions& options, const ImportOptions& importOptions,
                          const RetargetOptions& retargetOptions, const RetargetTarget& target,
                          size_t index) {
  const auto started = std::chrono::steady_clock::now();
  SourceOutcome outcome;
  outcome.source = options.sources[index];
  outcome.output = outputPathFor(options, index);
  RetargetFileJob job;
  job.source = outcome.source;
  job.clip = options.clip;
  job.output = outcome.output;
  job.import = importOptions;
  job.options.retarget = retargetOptions;
  job.save.bvh.fps = options.fps;
  Result<ReferencePoseChoice> sourcePose = referencePoseArgument(options.sourcePose, "--source-pose");
  if (!sourcePose) {
    outcome.status = sourcePose.error();
    return outcome;
  }
  job.options.sourcePose = *sourcePose;
  if (!options.map.empty()) {
    Result<ChainMapFile> loaded = loadChainMap(options.map);
    if (!loaded) {
      outcome.status = loaded.error();
      return outcome;
    }
    job.options.map = std::move(loaded->map);
    job.options.mapName = options.map;
  }
  // A line for a single source only: sources retargeted in parallel would overwrite each other's.
  std::optional<ProgressLine> progress;
  if (options.sources.size() == 1) {
    progress.emplace("retargeting " + outcome.source);
    job.options.progress = progress->callback();
  }
  Result<RetargetFileOutcome> retargeted = retargetFile(job, target);
  if (!retargeted) {
    outcome.status = retargeted.error();
    return outcome;
  }
  outcome.clip = retargeted->clip;
  outcome.sourceReference = retargeted->sourceReference;
  outcome.targetReference = retargeted->targetReference;
  outcome.metrics = retargeted->metrics;
  outcome.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  return outcome;
}

void printReport(const std::vector<SourceOutcome>& outcomes, bool json) {
  if (json) {
    nlohmann::json report = nlohmann::json::array();
    for (const SourceOutcome& outcome : outcomes) {
      nlohmann::json entry = {{"source", outcome.source},
                              {"output", outcome.output},
                              {"clip", outcome.clip},
                              {"ok", outcome.status.ok()},
                              {"seconds", outcome.seconds}};
      if (outcome.status.ok()) {
        entry["metrics"] = toJson(outcome.metrics);
        entry["sourcePose"] = {{"frame", outcome.sourceReference.frame},
                               {"reason", outcome.sourceReference.reason}};
        entry["targetPose"] = {{"frame", outcome.targetReference.frame},
                               {"reason", outcome.targetReference.reason}};
      } else {
        entry["error"] = outcome.status.error().toString();
      }
      report.push_back(entry);
    }
    std::cout << report.dump(2) << "\n";
    return;
  }
  for (const SourceOutcome& outcome : outcomes) {
    if (!outcome.status.ok()) continue;
    const RetargetMetrics& m = outcome.metrics;
    std::ostringstream line;
    line << std::fixed << std::setprecision(2);
    line << outcome.source << " [" << outcome.clip << "] -> " << outcome.output << "\n"
         << "  source pose: " << outcome.sourceReference.reason << "\n"
         << "  target pose: " << outcome.targetReference.reason << "\n"
         << "  frames " << m.frames << ", " << std::setprecision(1) << 1e6 * m.secondsPerFrame
         << " us/frame, " << std::setprecision(2) << outcome.seconds << " s in all\n"
         << "  effector error mean " << 100.0 * m.effectorErrorMean << " cm, max "
         << 100.0 * m.effectorErrorMax << " cm (feet max " << 100.0 * m.footErrorMax << " cm)\n"
         << "  foot sliding " << m.footSlidingBeforeCm << " cm/contact frame before contacts, "
         << m.footSlidingAfterCm << " after (" << m.contactFrames << " contact frames)\n"
         << "  planted feet on the floor within " << 100.0 * m.plantedFootGapMedian << " cm (median), "
         << 100.0 * m.plantedFootGapMax << " cm (max); hands on the floor " << m.handContactFrames
         << " frames; body raised up to " << 100.0 * m.liftMax << " cm, resting on the floor "
         << m.bodyRestFrames << " frames\n"
         << "  limbs turned to stay above the floor in " << m.limbSwivelFrames << " frames (up to "
         << std::setprecision(0) << m.limbSwivelMax * 180.0 / std::numbers::pi << " deg)\n"
         << std::setprecision(2) << "  floor penetration (whole body) max " << 100.0 * m.floorPenetrationMax
         << " cm, bone length change max " << std::scientific << std::setprecision(1) << m.boneLengthChangeMax
         << " m\n";
    std::cout << line.str();
  }
}

Status runRetarget(const RetargetVerbOptions& options) {
  Result<ImportOptions> importOptions = options.import.toOptions();
  if (!importOptions) return importOptions.error();
  Result<RetargetOptions> retargetOptions = toRetargetOptions(options);
  if (!retargetOptions) return retargetOptions.error();
  if (options.sources.size() > 1 && options.output.find("{}") == std::string::npos) {
    std::error_code ignored;
    std::filesystem::create_directories(options.output, ignored);
  }

  Result<ReferencePoseChoice> targetPose = referencePoseArgument(options.targetPose, "--target-pose");
  if (!targetPose) return targetPose.error();
  Result<RetargetTarget> target = loadRetargetTarget(options.target, *importOptions, *targetPose);
  if (!target) return target.error();

  // Sources run in parallel, one per core (or --jobs), each on its own thread with its own Retargeter run.
  std::vector<SourceOutcome> outcomes(options.sources.size());
  const unsigned cores = std::max(1u, std::thread::hardware_concurrency());
  const size_t workers =
      std::min(options.sources.size(),
               static_cast<size_t>(options.jobs > 0 ? static_cast<unsigned>(options.jobs) : cores));
  std::atomic<size_t> next{0};
  const auto work = [&] {
    for (size_t i = next++; i < options.sources.size(); i = next++)
      outcomes[i] = retargetOne(options, *importOptions, *retargetOptions, *target, i);
  };
  std::vector<std::thread> threads;
  for (size_t w = 1; w < workers; ++w) threads.emplace_back(work);
  work();
  for (std::thread& thread : threads) thread.join();

  printReport(outcomes, options.json);
  for (const SourceOutcome& outcome : outcomes) {
    if (!outcome.status.ok()) return outcome.status;
  }
  return {};
}

}  // namespace

VerbAction addRetargetVerb(CLI::App& app) {
  auto options = std::make_shared<RetargetVerbOptions>();
  app.add_option("--source", options->sources,
                 "Motion file (BVH, glTF, FBX, …); repeat for several, run in parallel")
      ->required()
      ->type_name("MOTION");
  app.add_option("--clip", options->clip, "Clip of each source to use (default: the first)")
      ->type_name("NAME");
  app.add_option("--target", options->target, "Character to put the motion on")
      ->required()
      ->type_name("CHARACTER");
  app.add_option(
         "-o,--output", options->output,
         "Output .glb/.gltf/.bvh; with several sources a folder (one <stem>.glb each) or a pattern with {} "
         "for the source's stem (out/{}.bvh)")
      ->required()
      ->type_name("OUT");
  app.add_option("--map", options->map, "Chain map JSON (from `rigforge match -o`); default: automatic")
      ->type_name("FILE");
  app.add_option("--solver", options->solver,
                 "IK solver for every chain (default: two-bone for arms and legs, fabrik otherwise)")
      ->type_name("NAME");
  app.add_option("--source-pose", options->sourcePose,
                 "Source reference pose: auto (default: the rest pose when it stands, else the most T- or "
                 "A-like standing frame), rest, first or a frame number")
      ->type_name("POSE");
  app.add_option("--target-pose", options->targetPose,
                 "Target reference pose, as --source-pose (frames of the target's own first clip)")
      ->type_name("POSE");
  app.add_option("--indexing", options->indexing, "Joint indexing: index, arc-length (default) or nearest")
      ->type_name("MODE");
  app.add_option("--limb-scale", options->limbScale,
                 "Effector targets: 0 source lengths, 1 rescaled to the target (default)")
      ->type_name("X");
  app.add_option("--root-scale", options->rootScale,
                 "Root translation: 0 source metres, 1 scaled by hip height (default)")
      ->type_name("X");
  app.add_flag("--in-place", options->inPlace, "Remove the horizontal root motion");
  app.add_flag("--no-contacts", options->noContacts, "Do not pin planted feet");
  app.add_flag("--smooth", options->smooth, "Smooth the IK corrections over time");
  app.add_option("--fps", options->fps,
                 "Resample the output at this frame rate (default: the source's frames)")
      ->type_name("N")
      ->check(CLI::PositiveNumber);
  app.add_option("--jobs", options->jobs, "Sources retargeted at once (default: one per core)")
      ->type_name("N");
  app.add_flag("--json", options->json, "Print the report as JSON");
  options->import.addTo(app);
  return [options] { return runRetarget(*options); };
}

}  // namespace rigforge::cli
