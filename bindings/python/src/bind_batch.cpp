#include <pybind11/functional.h>
#include <pybind11/stl.h>

#include <optional>
#include <string>
#include <variant>

#include "bindings.hpp"
#include "errors.hpp"
#include "json_values.hpp"
#include "progress.hpp"
#include "rigforge/batch/batch_plan.hpp"
#include "rigforge/batch/batch_run.hpp"
#include "rigforge/batch/batch_status.hpp"

namespace py = pybind11;

namespace rigforge::python {
namespace {

nlohmann::json jobJson(const BatchPlan& plan, const BatchJob& job) {
  nlohmann::json entry = {
      {"name", job.name},           {"group", plan.manifest.groups[static_cast<size_t>(job.group)].name},
      {"kind", toString(job.kind)}, {"input", job.input},
      {"output", job.output},       {"stage", job.stage},
      {"depends_on", job.dependsOn}};
  if (!job.character.empty()) entry["character"] = job.character;
  if (!job.clip.empty()) entry["clip"] = job.clip;
  if (!job.report.empty()) entry["report"] = job.report;
  return entry;
}

nlohmann::json summaryJson(const BatchPlan& plan, const BatchRunSummary& summary) {
  nlohmann::json results = nlohmann::json::array();
  for (const BatchJobResult& result : summary.results) {
    nlohmann::json entry = {{"name", plan.jobs[static_cast<size_t>(result.job)].name},
                            {"state", toString(result.state)},
                            {"key", result.hash},
                            {"seconds", result.seconds},
                            {"metrics", result.metrics},
                            {"warnings", result.warnings},
                            {"error", result.error}};
    results.push_back(entry);
  }
  return {{"done", summary.done},       {"skipped", summary.skipped}, {"failed", summary.failed},
          {"seconds", summary.seconds}, {"log", summary.log},         {"results", results}};
}

nlohmann::json statusJson(const BatchPlan& plan, const BatchStatusReport& report) {
  nlohmann::json jobs = nlohmann::json::array();
  for (const BatchJobReport& job : report.jobs) {
    jobs.push_back({{"name", plan.jobs[static_cast<size_t>(job.job)].name},
                    {"status", toString(job.status)},
                    {"error", job.error},
                    {"finished", job.finished}});
  }
  return {{"done", report.done},       {"stale", report.stale},         {"failed", report.failed},
          {"missing", report.missing}, {"complete", report.complete()}, {"jobs", jobs}};
}

using ShardChoice = std::variant<std::string, std::pair<int, int>>;

BatchShard shardOf(const std::optional<ShardChoice>& choice) {
  if (!choice) return {};
  if (const auto* text = std::get_if<std::string>(&*choice)) return unwrap(parseBatchShard(*text));
  const auto [index, count] = std::get<std::pair<int, int>>(*choice);
  return unwrap(parseBatchShard(std::to_string(index) + "/" + std::to_string(count)));
}

}  // namespace

void bindBatch(py::module_& module) {
  py::class_<BatchPlan>(module, "BatchPlan",
                        "A batch manifest with its jobs, as `rigforge batch` plans it (README, \"Batches\").")
      .def_property_readonly(
          "name", [](const BatchPlan& p) { return p.manifest.name; }, "str")
      .def_property_readonly(
          "file", [](const BatchPlan& p) { return p.manifest.file; }, "str: the manifest")
      .def_property_readonly(
          "state", [](const BatchPlan& p) { return p.manifest.state; },
          "str: the batch's own folder (logs, Slurm scripts)")
      .def_readonly("stages", &BatchPlan::stages, "int: jobs of stage s use outputs of earlier stages")
      .def_property_readonly(
          "jobs",
          [](const BatchPlan& p) {
            py::list out;
            for (const BatchJob& job : p.jobs) out.append(pythonOf(jobJson(p, job)));
            return out;
          },
          "list[dict]: each job's name, group, kind, input, character, clip, output, report, stage, "
          "depends_on")
      .def("__len__", [](const BatchPlan& p) { return p.jobs.size(); })
      .def("__repr__", [](const BatchPlan& p) {
        return "<rigforge.BatchPlan '" + p.manifest.name + "': " + std::to_string(p.jobs.size()) +
               " jobs in " + std::to_string(p.stages) + " stages>";
      });
  module.def(
      "load_batch",
      [](const std::string& path, std::optional<std::string> models) {
        BatchPaths paths;
        if (models) paths.models = *models;
        return unwrap(loadBatch(path, paths));
      },
      py::arg("path"), py::kw_only(), py::arg("models") = py::none(),
      "Reads a batch manifest and plans its jobs (inputs expanded, outputs named, dependencies in stages). "
      "models: what {models} stands for (default $RIGFORGE_MODELS_DIR or /usr/share/assimp/models). Raises "
      "rigforge.Error with the JSON path of a wrong key, a missing input, or two jobs writing one file.");
  module.def(
      "run_batch",
      [](const BatchPlan& plan, int jobs, bool force, std::optional<ShardChoice> shard, int stage,
         const std::string& log, py::object progress) {
        BatchRunOptions options;
        options.jobs = jobs;
        options.force = force;
        options.shard = shardOf(shard);
        options.stage = stage;
        options.log = log;
        PythonProgress reporter(progress);
        const ProgressCallback callback = reporter.callback();
        if (callback) {
          options.progress = [&callback, &plan](const BatchProgress& counts, const BatchJobResult& result) {
            const int finished = counts.done + counts.skipped + counts.failed;
            return callback(
                counts.total > 0 ? static_cast<float>(finished) / static_cast<float>(counts.total) : 1.0f,
                plan.jobs[static_cast<size_t>(result.job)].name);
          };
        }
        Result<BatchRunSummary> summary = withoutGil([&] { return runBatch(plan, options); });
        reporter.rethrowIfRaised();
        return pythonOf(summaryJson(plan, unwrap(std::move(summary))));
      },
      py::arg("plan"), py::kw_only(), py::arg("jobs") = 0, py::arg("force") = false,
      py::arg("shard") = py::none(), py::arg("stage") = -1, py::arg("log") = "",
      py::arg("progress") = py::none(),
      "Runs the plan like `rigforge batch`: jobs at once (0: one per core), force: redo up-to-date jobs, "
      "shard: 'I/N' or (I, N), stage: only this stage (-1: all in order), log: the JSON-lines log (default "
      "in "
      "the state folder), progress: callable(fraction, job name) -> bool | None after each job (False stops "
      "starting jobs and raises rigforge.CancelledError; what finished is kept). Returns a dict with 'done', "
      "'skipped', 'failed', 'seconds', 'log' and 'results' (each job's name, state, key, seconds, metrics, "
      "warnings, error). A failed job is a result with state 'failed', not an exception.");
  module.def(
      "batch_status",
      [](const BatchPlan& plan) { return pythonOf(statusJson(plan, unwrap(batchStatus(plan)))); },
      py::arg("plan"),
      "What the batch has done, as `rigforge batch --status` reads it: a dict with 'done', 'stale', "
      "'failed', "
      "'missing', 'complete' and 'jobs' (each one's name, status, error, finished).");
}

}  // namespace rigforge::python
