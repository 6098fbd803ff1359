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

}  // namespace

Result<StudyResults> runStudy(const StudyDefinition& study, const StudyRunOptions& options) {
  const auto started = std::chrono::steady_clock::now();
  StudyResults results;
  results.info.started = study::utcNow();
  results.columns = study::studyColumns(study.kind);
  results.primaryMetric =
      study.primaryMetric.empty() ? study::defaultPrimaryMetric(study.kind) : study.primaryMetric;
  results.timeMetric = study.timeMetric.empty() ? study::defaultTimeMetric(study.kind) : study.timeMetric;
  for (const std::string* key : {&results.primaryMetric, &results.timeMetric}) {
    if (!hasColumn(results.columns, *key)) {
      std::string known;
      for (const StudyMetricColumn& column : results.columns)
        known += (known.empty() ? "" : ", ") + column.key;
      return makeError(ErrorCode::kInvalidData, "expected one of " + known + ", found '" + *key + "'",
                       study.file,
                       key == &results.primaryMetric ? "/report/primaryMetric" : "/report/timeMetric");
    }
  }
  if (Status scripts = checkStudyReportScripts(options.report); !scripts) return scripts.error();
  std::error_code ec;
  std::filesystem::create_directories(options.reportFolder, ec);
  if (ec)
    return makeError(ErrorCode::kIo, "could not create the report folder: " + ec.message(),
                     options.reportFolder);
  Result<std::vector<CellPlan>> planned = study::planCells(study);
  if (!planned) return planned.error();
  const std::vector<CellPlan>& plans = *planned;

  const unsigned cores = std::max(1u, std::thread::hardware_concurrency());
  const size_t workers = options.jobs > 0 ? static_cast<size_t>(options.jobs) : cores;
  const RetargetInputs inputs =
      study.kind == StudyKind::kRetarget ? loadRetargetInputs(study, workers) : RetargetInputs{};

  const std::filesystem::path report(options.reportFolder);
  std::vector<StudyCellResult> cells(plans.size());
  std::vector<size_t> pending;
  for (size_t i = 0; i < plans.size(); ++i) {
    const std::string folder = (report / "cells" / plans[i].id).string();
    std::optional<StudyCellResult> cached = options.reuse ? cachedCell(folder, plans[i].id) : std::nullopt;
    if (cached) {
      cells[i] = std::move(*cached);
    } else {
      pending.push_back(i);
    }
  }

  std::mutex progressMutex;
  int done = static_cast<int>(plans.size() - pending.size());
  const int total = static_cast<int>(plans.size());
  const auto report_progress = [&](const std::string& next) {
    if (!options.progress) return;
    std::lock_guard lock(progressMutex);
    options.progress(done, total, next);
  };
  std::atomic<size_t> next{0};
  const auto work = [&] {
    for (size_t p = next++; p < pending.size(); p = next++) {
      const size_t i = pending[p];
      const CellPlan& plan = plans[i];
      const StudyMethod& method = study.methods[static_cast<size_t>(plan.method)];
      report_progress(plan.input + " · " + method.name);
      study::CellInputs cellInputs;
      cellInputs.study = &study;
      cellInputs.plan = &plan;
      cellInputs.relativeFolder = "cells/" + plan.id;
      cellInputs.folder = (report / cellInputs.relativeFolder).string();
      std::error_code created;
      std::filesystem::create_directories(cellInputs.folder, created);
      StudyCellResult& cell = cells[i];
      if (study.kind == StudyKind::kRig) {
        cell = study::runRigCell(cellInputs);
      } else {
        const LoadedInput& motion = inputs.motions[static_cast<size_t>(plan.motion)];
        const LoadedInput& target = inputs.characters[static_cast<size_t>(plan.character)];
        if (!motion.error.empty() || !target.error.empty()) {
          cell = study::startCell(cellInputs);
          cell.error = motion.error.empty() ? target.error : motion.error;
        } else {
          cellInputs.source = &*motion.character;
          cellInputs.sourceClip = motion.clip;
          cellInputs.target = &*target.character;
          cell = method.command ? study::runExternalRetargetCell(cellInputs)
                                : study::runNativeRetargetCell(cellInputs);
        }
      }
      if (cell.ok) {
        if (Status saved = saveCell(cell, cellInputs.folder); !saved) {
          cell.ok = false;
          cell.error = saved.error().toString();
        }
      }
      std::lock_guard lock(progressMutex);
      ++done;
    }
  };
  std::vector<std::thread> threads;
  for (size_t w = 1; w < std::min(workers, pending.size()); ++w) threads.emplace_back(work);
  work();
  for (std::thread& thread : threads) thread.join();

  if (options.sheets) {
    std::unique_ptr<HeadlessContext> context;
    const RenderOnContext ownContext = [&context](const std::function<Status()>& draw) -> Status {
      if (!context) {
        Result<std::unique_ptr<HeadlessContext>> created = HeadlessContext::create();
        if (!created) return created.error();
        context = std::move(*created);
      }
      return draw();
    };
    const RenderOnContext& render = options.renderOnContext ? options.renderOnContext : ownContext;
    for (size_t i = 0; i < plans.size(); ++i) {
      StudyCellResult& cell = cells[i];
      if (!cell.ok || cell.output.empty()) continue;
      if (!cell.thumbnail.empty() && std::filesystem::is_regular_file(report / cell.thumbnail, ec)) continue;
      report_progress("contact sheet of " + cell.input + " · " + cell.method);
      study::CellSheet sheet;
      if (plans[i].motion >= 0) {
        const LoadedInput& motion = inputs.motions[static_cast<size_t>(plans[i].motion)];
        sheet.source = &*motion.character;
        sheet.sourceClip = motion.character->clips[static_cast<size_t>(motion.clip)].name;
      }
      sheet.frames = study.sheetFrames;
      const Status drawn = render([&] { return study::renderCellSheet(sheet, options.reportFolder, cell); });
      if (!drawn) {
        results.info.settings["sheets"] = "not all drawn: " + drawn.error().toString();
        if (drawn.error().code == ErrorCode::kUnsupported) break;  // no OpenGL: none will draw
        continue;
      }
      if (Status saved = saveCell(cell, (report / "cells" / cell.id).string()); !saved) return saved.error();
    }
  }

  results.info.name = study.name;
  results.info.description = study.description;
  results.info.kind = toString(study.kind);
  results.info.studyFile = study.file;
  results.info.rigforgeVersion = RIGFORGE_VERSION;
  results.info.jobs = static_cast<int>(std::min(workers, std::max<size_t>(pending.size(), 1)));
  results.info.machine = study::describeMachine();
  results.info.settings["cells"] = std::to_string(plans.size());
  results.info.settings["cells reused"] = std::to_string(plans.size() - pending.size());
  if (const std::string seeds = seedList(study); !seeds.empty()) results.info.settings["seeds"] = seeds;
  if (study.kind == StudyKind::kRig) {
    results.info.settings["skin motion"] = study.rigMotion;
    results.info.settings["skin frames"] = std::to_string(study.skinFrames);
  }
  for (const StudyMethod& method : study.methods) results.methods.push_back(method.name);
  results.cells = std::move(cells);
  results.info.settings["peak memory"] = std::to_string(static_cast<int>(study::peakMemoryMiB())) + " MiB";
  results.info.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  if (Status written = writeStudyReport(results, options.reportFolder, options.report); !written)
    return written.error();
  if (options.progress) options.progress(total, total, "");
  return results;
}

}  // namespace rigforge
