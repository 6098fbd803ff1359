#include <cstdlib>
#include <iomanip>
#include <iostream>
#include <map>
#include <memory>
#include <sstream>

#include "progress_line.hpp"
#include "rigforge/study/study_definition.hpp"
#include "rigforge/study/study_run.hpp"
#include "verbs.hpp"

namespace rigforge::cli {

namespace {

struct StudyVerbOptions {
  std::string study;
  std::string output;
  int jobs = 0;
  bool fresh = false;
  bool noSheets = false;
  bool strict = false;
  std::string models;
  std::string scripts;
};

// The per-method means of the primary and time metrics over the successful cells, and the failures.
void printSummary(const StudyResults& results, const std::string& folder) {
  std::map<std::string, std::pair<double, int>> primary;
  std::map<std::string, std::pair<double, int>> time;
  int failed = 0;
  for (const StudyCellResult& cell : results.cells) {
    if (!cell.ok) {
      ++failed;
      std::cerr << "rigforge: cell " << cell.input << " · " << cell.method << " failed: " << cell.error
                << "\n";
      continue;
    }
    for (auto [key, sums] :
         {std::pair{&results.primaryMetric, &primary}, std::pair{&results.timeMetric, &time}}) {
      if (const auto found = cell.metrics.find(*key); found != cell.metrics.end()) {
        (*sums)[cell.method].first += found->second;
        ++(*sums)[cell.method].second;
      }
    }
  }
  const auto mean = [](const std::map<std::string, std::pair<double, int>>& sums, const std::string& method) {
    const auto found = sums.find(method);
    if (found == sums.end() || found->second.second == 0) return std::string("–");
    std::ostringstream text;
    text << std::setprecision(3) << found->second.first / found->second.second;
    return text.str();
  };
  std::cerr << std::flush;
  std::cout << results.info.name << ": " << results.cells.size() << " cells ("
            << results.info.settings.at("cells reused") << " reused, " << failed << " failed) in "
            << std::fixed << std::setprecision(1) << results.info.seconds << " s\n";
  std::cout << "  method: mean " << results.primaryMetric << ", mean " << results.timeMetric << "\n";
  for (const std::string& method : results.methods)
    std::cout << "  " << method << ": " << mean(primary, method) << ", " << mean(time, method) << "\n";
  std::cout << "report: " << folder << "/index.html\n";
}

Status runStudyVerb(const StudyVerbOptions& options) {
  StudyPaths paths;
  paths.models = modelsFolder(options.models);
  Result<StudyDefinition> study = loadStudy(options.study, paths);
  if (!study) return study.error();
  StudyRunOptions run;
  run.reportFolder = options.output;
  run.jobs = options.jobs;
  run.reuse = !options.fresh;
  run.sheets = !options.noSheets;
  run.report.scriptsDir = options.scripts;
  std::unique_ptr<ProgressLine> progress;
  run.progress = [&progress](int done, int total, const std::string& next) {
    progress.reset();
    if (done < total)
      progress = std::make_unique<ProgressLine>("study " + std::to_string(done + 1) + "/" +
                                                std::to_string(total) + ": " + next);
  };
  Result<StudyResults> results = runStudy(*study, run);
  progress.reset();
  if (!results) return results.error();
  printSummary(*results, options.output);
  if (options.strict) {
    for (const StudyCellResult& cell : results->cells) {
      if (!cell.ok)
        return makeError(ErrorCode::kInvalidData,
                         "expected every cell to succeed (--strict), found a failed one", options.study);
    }
  }
  return {};
}

}  // namespace

VerbAction addStudyVerb(CLI::App& app) {
  auto options = std::make_shared<StudyVerbOptions>();
  app.add_option("study", options->study, "Study file (JSON, see docs/EVALUATION.md)")
      ->required()
      ->type_name("STUDY.json");
  app.add_option("-o,--output", options->output,
                 "Report folder: index.html, results.csv, results.json, cells/")
      ->required()
      ->type_name("DIR");
  app.add_option("--jobs", options->jobs, "Cells run at once (default: one per core)");
  app.add_flag("--fresh", options->fresh,
               "Run every cell again instead of reusing the folder's earlier results");
  app.add_flag("--no-sheets", options->noSheets, "Draw no contact sheets (faster)");
  app.add_flag("--strict", options->strict, "Exit 1 when any cell failed (the report is written either way)");
  app.add_option("--models", options->models,
                 "What {models} stands for in the study (default: $RIGFORGE_MODELS_DIR or "
                 "/usr/share/assimp/models)")
      ->type_name("DIR");
  app.add_option(
         "--scripts", options->scripts,
         "Folder of the report's chart scripts (npm vega, vega-lite, vega-embed; default: the build's)")
      ->type_name("DIR");
  return [options] { return runStudyVerb(*options); };
}

}  // namespace rigforge::cli
