#include "rigforge/study/study_run.hpp"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <filesystem>
#include <mutex>
#include <optional>
#include <thread>

#include "rigforge/document/atomic_file.hpp"
#include "rigforge/io/character_file.hpp"
#include "rigforge/render/headless_context.hpp"
#include "rigforge/rig/character_rigging.hpp"
#include "rigforge/rig/native_rigger.hpp"
#include "study_cell.hpp"
#include "study_cells.hpp"
#include "study_columns.hpp"
#include "study_machine.hpp"
#include "study_sheets.hpp"

namespace rigforge {
namespace {

using study::CellPlan;

// One input file loaded once for every cell that uses it, or why it could not be.
struct LoadedInput {
  std::optional<Character> character;
  int clip = 0;  // motions: the clip's index
  std::string error;
};

LoadedInput loadInput(const std::string& path, const std::string& clip, bool needsClip, bool rig) {
  LoadedInput input;
  Result<Character> loaded = loadCharacter(path);
  if (loaded && rig) {
    NativeHumanoidRigger rigger;
    Result<CharacterRig> rigged = rigCharacter(*loaded, rigger);
    loaded = rigged ? Result<Character>(std::move(rigged->character)) : Result<Character>(rigged.error());
  }
  if (!loaded) {
    input.error = loaded.error().toString();
    return input;
  }
  if (needsClip) {
    if (loaded->clips.empty()) {
      input.error =
          makeError(ErrorCode::kInvalidData, "expected a motion with a clip, found none", path).toString();
      return input;
    }
    input.clip = clip.empty() ? 0 : loaded->findClip(clip);
    if (input.clip < 0) {
      input.error =
          makeError(ErrorCode::kUsage, "expected a clip named '" + clip + "', found none", path).toString();
      return input;
    }
  }
  input.character = std::move(*loaded);
  return input;
}

// The inputs of a retarget study, loaded on `workers` threads.
struct RetargetInputs {
  std::vector<LoadedInput> motions;
  std::vector<LoadedInput> characters;
};

RetargetInputs loadRetargetInputs(const StudyDefinition& study, size_t workers) {
  RetargetInputs inputs;
  inputs.motions.resize(study.motions.size());
  inputs.characters.resize(study.characters.size());
  const size_t total = study.motions.size() + study.characters.size();
  std::atomic<size_t> next{0};
  const auto work = [&] {
    for (size_t i = next++; i < total; i = next++) {
      if (i < study.motions.size()) {
        inputs.motions[i] = loadInput(study.motions[i].path, study.motions[i].clip, true, false);
      } else {
        const size_t c = i - study.motions.size();
        inputs.characters[c] = loadInput(study.characters[c].path, "", false, study.characters[c].rig);
      }
    }
  };
  std::vector<std::thread> threads;
  for (size_t w = 1; w < std::min(workers, total); ++w) threads.emplace_back(work);
  work();
  for (std::thread& thread : threads) thread.join();
  return inputs;
}

std::optional<StudyCellResult> cachedCell(const std::string& folder, const std::string& id) {
  const std::string path = (std::filesystem::path(folder) / "cell.json").string();
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec)) return std::nullopt;
  Result<std::string> text = readFileText(path);
  if (!text) return std::nullopt;
  const nlohmann::json parsed = nlohmann::json::parse(*text, nullptr, false);
  if (parsed.is_discarded()) return std::nullopt;
  Result<StudyCellResult> cell = cellResultFromJson(parsed, path);
  if (!cell || !cell->ok || cell->id != id) return std::nullopt;
  cell->cached = true;
  return std::move(*cell);
}

Status saveCell(const StudyCellResult& cell, const std::string& folder) {
  StudyCellResult saved = cell;
  saved.cached = false;
  return writeFileAtomically((std::filesystem::path(folder) / "cell.json").string(),
                             toJson(saved).dump(2, ' ', false, nlohmann::json::error_handler_t::replace));
}

bool hasColumn(const std::vector<StudyMetricColumn>& columns, const std::string& key) {
  return std::any_of(columns.begin(), columns.end(),
                     [&](const StudyMetricColumn& c) { return c.key == key; });
}

std::string seedList(const StudyDefinition& study) {
  std::string seeds;
  for (const StudyMesh& mesh : study.meshes) {
    if (mesh.source == StudyMesh::Source::kSynthetic)
      seeds += (seeds.empty() ? "" : ", ") + std::to_string(mesh.seed);
  }
  return seeds;
}

// The primary and time metrics must be columns of the study's kind.
Status checkMetricKeys(const StudyDefinition& study, const StudyResults& results) {
  for (const std::string* key : {&results.primaryMetric, &results.timeMetric}) {
    if (hasColumn(results.columns, *key)) continue;
    std::string known;
    for (const StudyMetricColumn& column : results.columns) known += (known.empty() ? "" : ", ") + column.key;
    return makeError(ErrorCode::kInvalidData, "expected one of " + known + ", found '" + *key + "'",
                     study.file,
                     key == &results.primaryMetric ? "/report/primaryMetric" : "/report/timeMetric");
  }
  return {};
}

// What every phase of one run shares: the study, its cells, the loaded inputs, the results so far and the
// progress (one report at a time, from any thread).
struct StudyRun {
  const StudyDefinition& study;
  const StudyRunOptions& options;
  std::filesystem::path report;
  std::vector<CellPlan> plans;
  RetargetInputs inputs;
  std::vector<StudyCellResult> cells;
  std::vector<size_t> pending;  // cells to compute: no cached result
  std::mutex progressMutex;
  int done = 0;

  void reportProgress(const std::string& next) {
    if (!options.progress) return;
    std::lock_guard lock(progressMutex);
    options.progress(done, static_cast<int>(plans.size()), next);
  }
};

// Reads back every cell whose folder holds a successful result of the same id; the rest are pending.
void readCache(StudyRun& run) {
  run.cells.resize(run.plans.size());
  for (size_t i = 0; i < run.plans.size(); ++i) {
    const std::string folder = (run.report / "cells" / run.plans[i].id).string();
    std::optional<StudyCellResult> cached =
        run.options.reuse ? cachedCell(folder, run.plans[i].id) : std::nullopt;
    if (cached) {
      run.cells[i] = std::move(*cached);
    } else {
      run.pending.push_back(i);
    }
  }
  run.done = static_cast<int>(run.plans.size() - run.pending.size());
}

// Computes cell `i` into its folder and its slot of run.cells.
void computeCell(StudyRun& run, size_t i) {
  const CellPlan& plan = run.plans[i];
  const StudyMethod& method = run.study.methods[static_cast<size_t>(plan.method)];
  run.reportProgress(plan.input + " · " + method.name);
  study::CellInputs inputs;
  inputs.study = &run.study;
  inputs.plan = &plan;
  inputs.relativeFolder = "cells/" + plan.id;
  inputs.folder = (run.report / inputs.relativeFolder).string();
  std::error_code created;
  std::filesystem::create_directories(inputs.folder, created);
  StudyCellResult& cell = run.cells[i];
  if (run.study.kind == StudyKind::kRig) {
    cell = study::runRigCell(inputs);
  } else {
    const LoadedInput& motion = run.inputs.motions[static_cast<size_t>(plan.motion)];
    const LoadedInput& target = run.inputs.characters[static_cast<size_t>(plan.character)];
    if (!motion.error.empty() || !target.error.empty()) {
      cell = study::startCell(inputs);
      cell.error = motion.error.empty() ? target.error : motion.error;
    } else {
      inputs.source = &*motion.character;
      inputs.sourceClip = motion.clip;
      inputs.target = &*target.character;
      cell = method.command ? study::runExternalRetargetCell(inputs) : study::runNativeRetargetCell(inputs);
    }
  }
  if (cell.ok) {
    if (Status saved = saveCell(cell, inputs.folder); !saved) {
      cell.ok = false;
      cell.error = saved.error().toString();
    }
  }
  std::lock_guard lock(run.progressMutex);
  ++run.done;
}

// The pending cells on `workers` threads; each writes only its own folder and slot.
void computePendingCells(StudyRun& run, size_t workers) {
  std::atomic<size_t> next{0};
  const auto work = [&] {
    for (size_t p = next++; p < run.pending.size(); p = next++) computeCell(run, run.pending[p]);
  };
  std::vector<std::thread> threads;
  for (size_t w = 1; w < std::min(workers, run.pending.size()); ++w) threads.emplace_back(work);
  work();
  for (std::thread& thread : threads) thread.join();
}

// The contact sheet and thumbnail of every successful cell that has none yet, drawn one at a time through
// the options' context or one of the run's own. A sheet that fails is noted in the run's settings.
Status drawSheets(StudyRun& run, StudyResults& results) {
  std::unique_ptr<HeadlessContext> context;
  const RenderOnContext ownContext = [&context](const std::function<Status()>& draw) -> Status {
    if (!context) {
      Result<std::unique_ptr<HeadlessContext>> created = HeadlessContext::create();
      if (!created) return created.error();
      context = std::move(*created);
    }
    return draw();
  };
  const RenderOnContext& render = run.options.renderOnContext ? run.options.renderOnContext : ownContext;
  std::error_code ec;
  std::vector<size_t> missing;
  for (size_t i = 0; i < run.plans.size(); ++i) {
    const StudyCellResult& cell = run.cells[i];
    if (!cell.ok || cell.output.empty()) continue;
    if (cell.thumbnail.empty() || !std::filesystem::is_regular_file(run.report / cell.thumbnail, ec))
      missing.push_back(i);
  }
  for (size_t k = 0; k < missing.size(); ++k) {
    const size_t i = missing[k];
    StudyCellResult& cell = run.cells[i];
    if (run.options.progress)
      run.options.progress(static_cast<int>(k), static_cast<int>(missing.size()),
                           "contact sheet of " + cell.input + " · " + cell.method);
    study::CellSheet sheet;
    if (run.plans[i].motion >= 0) {
      const LoadedInput& motion = run.inputs.motions[static_cast<size_t>(run.plans[i].motion)];
      sheet.source = &*motion.character;
      sheet.sourceClip = motion.character->clips[static_cast<size_t>(motion.clip)].name;
    }
    sheet.frames = run.study.sheetFrames;
    const Status drawn =
        render([&] { return study::renderCellSheet(sheet, run.options.reportFolder, cell); });
    if (!drawn) {
      results.info.settings["sheets"] = "not all drawn: " + drawn.error().toString();
      if (drawn.error().code == ErrorCode::kUnsupported) break;  // no OpenGL: none will draw
      continue;
    }
    if (Status saved = saveCell(cell, (run.report / "cells" / cell.id).string()); !saved) return saved;
  }
  return {};
}

// The run's header: the study, the machine, the settings a reader needs to repeat it.
void describeRun(const StudyRun& run, size_t workers, StudyResults& results) {
  const StudyDefinition& study = run.study;
  StudyRunInfo& info = results.info;
  info.name = study.name;
  info.description = study.description;
  info.kind = toString(study.kind);
  info.studyFile = study.file;
  info.rigforgeVersion = RIGFORGE_VERSION;
  info.jobs = static_cast<int>(std::min(workers, std::max<size_t>(run.pending.size(), 1)));
  info.machine = study::describeMachine();
  info.settings["cells"] = std::to_string(run.plans.size());
  info.settings["cells reused"] = std::to_string(run.plans.size() - run.pending.size());
  if (const std::string seeds = seedList(study); !seeds.empty()) info.settings["seeds"] = seeds;
  if (study.kind == StudyKind::kRig) {
    info.settings["skin motion"] = study.rigMotion;
    info.settings["skin frames"] = std::to_string(study.skinFrames);
  }
  info.settings["peak memory"] = std::to_string(static_cast<int>(study::peakMemoryMiB())) + " MiB";
}

}  // namespace

Result<StudyResults> runStudy(const StudyDefinition& study, const StudyRunOptions& options) {
  const auto started = std::chrono::steady_clock::now();
  StudyResults results;
  results.info.started = study::utcNow();
  results.columns = study::studyColumns(study.kind);
  results.primaryMetric =
      study.primaryMetric.empty() ? study::defaultPrimaryMetric(study.kind) : study.primaryMetric;
  results.timeMetric = study.timeMetric.empty() ? study::defaultTimeMetric(study.kind) : study.timeMetric;
  if (Status keys = checkMetricKeys(study, results); !keys) return keys.error();
  if (Status scripts = checkStudyReportScripts(options.report); !scripts) return scripts.error();
  std::error_code ec;
  std::filesystem::create_directories(options.reportFolder, ec);
  if (ec)
    return makeError(ErrorCode::kIo, "could not create the report folder: " + ec.message(),
                     options.reportFolder);
  Result<std::vector<CellPlan>> planned = study::planCells(study);
  if (!planned) return planned.error();

  StudyRun run{study, options, options.reportFolder, std::move(*planned), {}, {}, {}, {}, 0};
  const size_t workers = options.jobs > 0 ? static_cast<size_t>(options.jobs)
                                          : std::max(1u, std::thread::hardware_concurrency());
  if (study.kind == StudyKind::kRetarget) run.inputs = loadRetargetInputs(study, workers);
  readCache(run);
  computePendingCells(run, workers);
  if (options.sheets) {
    if (Status drawn = drawSheets(run, results); !drawn) return drawn.error();
  }
  describeRun(run, workers, results);
  for (const StudyMethod& method : study.methods) results.methods.push_back(method.name);
  results.cells = std::move(run.cells);
  results.info.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  if (Status written = writeStudyReport(results, options.reportFolder, options.report); !written)
    return written.error();
  if (options.progress)
    options.progress(static_cast<int>(run.plans.size()), static_cast<int>(run.plans.size()), "");
  return results;
}

}  // namespace rigforge
