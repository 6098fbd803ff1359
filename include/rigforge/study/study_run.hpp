#pragma once

#include <functional>
#include <string>

#include "rigforge/core/result.hpp"
#include "rigforge/study/study_definition.hpp"
#include "rigforge/study/study_report.hpp"
#include "rigforge/study/study_results.hpp"

namespace rigforge {

// Runs `draw` where an OpenGL 3.3 context is current and returns what it returned.
using RenderOnContext = std::function<Status(const std::function<Status()>& draw)>;

// How a study runs: where its report goes, how many cells run at once, whether earlier results are reused.
struct StudyRunOptions {
  std::string reportFolder;  // created when missing; cells/<id>/ inside holds each cell's files
  int jobs = 0;              // cells at once; 0: one per core
  bool reuse = true;         // read back every cell whose cells/<id>/cell.json holds a successful result
  bool sheets = true;        // draw a contact sheet and thumbnail of each successful cell
  // Where the sheets are drawn. Empty: the run makes a HeadlessContext of its own on the calling thread. A
  // program that already owns a context (the Python module's render thread, an editor) passes a function that
  // runs the drawing there, since a process keeps one EGL display.
  RenderOnContext renderOnContext;
  StudyReportOptions report;
  // Called before each cell starts, then before each contact sheet (done and total count the sheets), and
  // once at the end with done == total; from any thread, one call at a time.
  std::function<void(int done, int total, const std::string& next)> progress;
};

// Runs every (input, method) cell of `study` (planCells' order) on `jobs` threads, reusing cached cells,
// draws the sheets on one render thread, and writes the report (writeStudyReport). A cell that fails (a
// file that does not load, a tool that exits non-zero or times out, a retarget the skeletons refuse) is a
// row with its error, not a failure of the run. Fails when the report scripts are missing (checked before
// any cell runs), an input file cannot be read, or the report folder cannot be written.
Result<StudyResults> runStudy(const StudyDefinition& study, const StudyRunOptions& options);

}  // namespace rigforge
