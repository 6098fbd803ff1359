#pragma once

#include <map>
#include <string>
#include <vector>

namespace rigforge {

// One column of a study's tables: a figure measured on every cell where it applies. `key` names it in
// results.csv and results.json; the report shows `label` with `unit`.
struct StudyMetricColumn {
  std::string key;            // e.g. "footSlidingCm"
  std::string label;          // e.g. "foot sliding"
  std::string unit;           // e.g. "cm per contact frame", "" for a count
  bool lowerIsBetter = true;  // how the report ranks methods on it
};

// A figure of one cell over its frames: an error curve of a retarget, drawn per input with one line per
// method.
struct StudyCurve {
  std::string key;            // e.g. "divergenceDeg"
  std::string label;          // e.g. "joint-angle divergence"
  std::string unit;           // e.g. "degrees"
  std::vector<float> times;   // seconds, clip time
  std::vector<float> values;  // one per time
};

// The outcome of one (input, method) cell. A failed cell keeps its error and has no metrics.
struct StudyCellResult {
  std::string id;      // hash of the cell's inputs, method and RigForge version (16 hex digits): the name of
                       // its folder under cells/ in the report folder and its cache key
  std::string input;   // what the cell ran on, for people: "01_01 → HUMAN", "seed 3"
  std::string motion;  // the motion's name (file stem and clip), "" for a rig cell
  std::string character;  // the character's or mesh's name
  std::string method;     // the method's name, as the study file gives it
  bool ok = false;
  std::string error;                      // why not, when not ok (the error's text, with file and place)
  bool cached = false;                    // read back from an earlier run rather than computed
  double seconds = 0.0;                   // wall time of the cell when it was computed
  std::map<std::string, double> metrics;  // by StudyMetricColumn::key; a key that does not apply is absent
  std::vector<StudyCurve> curves;
  std::string sheet;      // contact sheet of the result, path relative to the report folder; "" when none
  std::string thumbnail;  // its small version, relative path; "" when none
  std::string output;     // the cell's result file (GLB), relative path; "" when none
};

// Where and how a study ran: printed in the report's header and kept in results.json.
struct StudyRunInfo {
  std::string name;                             // the study's name
  std::string description;                      // one paragraph from the study file
  std::string kind;                             // "retarget" or "rig"
  std::string studyFile;                        // path as given
  std::string rigforgeVersion;                  // e.g. "0.1.0"
  std::string started;                          // UTC, ISO 8601
  double seconds = 0.0;                         // wall time of the whole run
  int jobs = 1;                                 // cells run at once
  std::map<std::string, std::string> machine;   // "cpu", "cores", "memory", "os", "compiler"
  std::map<std::string, std::string> settings;  // seeds and other fixed choices, e.g. "seeds": "1–8"
};

// Everything a study produced: the report writer turns it into index.html, results.csv and results.json.
// `primaryMetric` is the error the report plots against `timeMetric` and draws distributions of.
struct StudyResults {
  StudyRunInfo info;
  std::vector<StudyMetricColumn> columns;  // in the order the tables show them
  std::string primaryMetric;               // a key of `columns`
  std::string timeMetric;                  // a key of `columns`, the cost axis
  std::vector<std::string> methods;        // method names in the study file's order
  std::vector<StudyCellResult> cells;      // input-major, methods in order within each input
};

}  // namespace rigforge
