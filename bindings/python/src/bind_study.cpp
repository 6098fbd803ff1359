#include <pybind11/functional.h>
#include <pybind11/stl.h>

#include <optional>
#include <string>

#include "bindings.hpp"
#include "errors.hpp"
#include "json_values.hpp"
#include "progress.hpp"
#include "render_worker.hpp"
#include "rigforge/study/study_definition.hpp"
#include "rigforge/study/study_report.hpp"
#include "rigforge/study/study_run.hpp"

namespace py = pybind11;

namespace rigforge::python {
namespace {

// Draws a study's sheets on the module's render thread, which owns the process's OpenGL context.
Status drawOnRenderThread(const std::function<Status()>& draw) {
  Result<RgbaImage> drawn = RenderWorker::instance().run([&draw]() -> Result<RgbaImage> {
    if (Status status = draw(); !status) return status.error();
    return RgbaImage{};
  });
  if (!drawn) return drawn.error();
  return {};
}

void bindStudyDefinition(py::module_& module) {
  py::class_<StudyMethod>(module, "StudyMethod", "One named method of a study.")
      .def_readonly("name", &StudyMethod::name, "str")
      .def_property_readonly(
          "external", [](const StudyMethod& m) { return m.command.has_value(); }, "bool: an external command")
      .def_property_readonly(
          "options", [](const StudyMethod& m) { return pythonOf(m.canonical); },
          "dict: the method as parsed, every default filled in (what the cells' cache keys hash)");
  py::class_<StudyDefinition>(module, "StudyDefinition",
                              "A study file as read by load_study: its inputs (paths resolved) and methods.")
      .def_readonly("file", &StudyDefinition::file, "str")
      .def_readonly("name", &StudyDefinition::name, "str")
      .def_readonly("description", &StudyDefinition::description, "str")
      .def_property_readonly(
          "kind", [](const StudyDefinition& s) { return std::string(toString(s.kind)); },
          "str: retarget or rig")
      .def_property_readonly(
          "motions",
          [](const StudyDefinition& s) {
            py::list out;
            for (const StudyMotion& m : s.motions) out.append(py::make_tuple(m.path, m.clip, m.name));
            return out;
          },
          "list[tuple[str, str, str]]: (path, clip, name) of each motion")
      .def_property_readonly(
          "characters",
          [](const StudyDefinition& s) {
            py::list out;
            for (const StudyCharacter& c : s.characters) out.append(py::make_tuple(c.path, c.name, c.rig));
            return out;
          },
          "list[tuple[str, str, bool]]: (path, name, rigged by RigForge first) of each character")
      .def_property_readonly(
          "meshes",
          [](const StudyDefinition& s) {
            py::list out;
            for (const StudyMesh& m : s.meshes) out.append(m.name);
            return out;
          },
          "list[str]: the names of a rig study's meshes ('seed 3', 'BCN_Epileptic.X')")
      .def_readonly("methods", &StudyDefinition::methods, "list[StudyMethod]")
      .def("__repr__", [](const StudyDefinition& s) {
        return "<rigforge.StudyDefinition '" + s.name + "': " + toString(s.kind) + ", " +
               std::to_string(s.methods.size()) + " methods>";
      });
}

}  // namespace

void bindStudy(py::module_& module) {
  bindStudyDefinition(module);
  module.def(
      "load_study",
      [](const std::string& path, std::optional<std::string> models) {
        StudyPaths paths;
        if (models) paths.models = *models;
        return unwrap(loadStudy(path, paths));
      },
      py::arg("path"), py::kw_only(), py::arg("models") = py::none(),
      "Reads a study file (docs/EVALUATION.md). models: what {models} stands for (default Debian's "
      "/usr/share/assimp/models). Raises rigforge.Error with the JSON path of a wrong key.");
  module.def(
      "run_study",
      [](const StudyDefinition& study, const std::string& folder, int jobs, bool reuse, bool sheets,
         py::object progress) {
        StudyRunOptions options;
        options.reportFolder = folder;
        options.jobs = jobs;
        options.reuse = reuse;
        options.sheets = sheets;
        options.renderOnContext = drawOnRenderThread;
        PythonProgress reporter(progress);
        const ProgressCallback callback = reporter.callback();
        if (callback) {
          options.progress = [&callback](int done, int total, const std::string& next) {
            callback(total > 0 ? static_cast<float>(done) / static_cast<float>(total) : 1.0f, next);
          };
        }
        Result<StudyResults> results = withoutGil([&] { return runStudy(study, options); });
        reporter.rethrowIfRaised();
        return pythonOf(toJson(unwrap(std::move(results))));
      },
      py::arg("study"), py::arg("report_folder"), py::kw_only(), py::arg("jobs") = 0, py::arg("reuse") = true,
      py::arg("sheets") = true, py::arg("progress") = py::none(),
      "Runs every cell of `study` like `rigforge study` and writes the report folder (index.html, "
      "results.csv, "
      "results.json, cells/). Returns the results as results.json holds them: a dict with 'info', 'columns', "
      "'primaryMetric', 'timeMetric', 'methods' and 'cells' (each with 'input', 'method', 'ok', 'error', "
      "'metrics', 'curves', 'sheet', 'output'). A failed cell is a cell with ok False, not an exception. "
      "jobs: cells at once (0: one per core); reuse: read back cached cells; progress: callable(fraction, "
      "next) -> None, called before each cell and then each contact sheet (the fraction counts each phase; "
      "the "
      "return value is ignored: a study is not cancelled).");
  module.def(
      "load_study_results",
      [](const std::string& path) { return pythonOf(toJson(unwrap(loadStudyResults(path)))); },
      py::arg("path"), "Reads a study's results.json into the dict run_study returns.");
}

}  // namespace rigforge::python
