#pragma once

#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "rigforge/armature/chain_map.hpp"
#include "rigforge/eval/retarget_metrics.hpp"
#include "rigforge/ik/solver_kind.hpp"
#include "rigforge/retarget/retarget_options.hpp"

namespace rigforge::editor {

// The retarget panel's choices for the primary (source) → secondary (target) pair, kept in the document so
// that every change is undone like any edit: the chain map as the user edited it (or none: the automatic
// match) and the pipeline options people change most.
struct RetargetSetup {
  std::optional<ChainMap> map;  // the edited chain map (names; joints resolved at the run); nullopt: match
  std::string mapOrigin;   // where `map` came from: "automatic", "edited", or the file it was loaded from
  float limbScale = 1.0f;  // RetargetOptions::limbScale, 0 (source positions) … 1 (target proportions)
  std::vector<std::pair<LimbLabel, float>> chainLimbScales;  // RetargetOptions::limbScaleByLabel
  float rootScale = 1.0f;  // RootMotionOptions::rootScale
  bool inPlace = false;    // RootMotionOptions::inPlace
  bool contacts = true;    // ContactOptions::enabled: pin planted feet
  bool ik = true;          // IkCleanupOptions::enabled
  std::optional<SolverKind> solver;  // one solver for every chain; nullopt: two-bone for limbs, FABRIK else
  bool smoothing = false;            // SmoothingOptions::enabled

  // The retargeter's options with these choices over the defaults.
  RetargetOptions options() const;
  // A short description for the results table: "auto map, two-bone+FABRIK, contacts".
  std::string describe() const;
};

// Where a retargeted character came from: which characters were the source and the target, with which
// setup, and the run's quality figures (eval's RetargetMetrics), for the comparison table.
struct RetargetProvenance {
  std::uint32_t source = 0;  // CharacterId of the source when it ran
  std::uint32_t target = 0;  // CharacterId of the target
  int run = 0;               // 1, 2, … in the order the results were made
  std::string label;         // RetargetSetup::describe() of the run
  RetargetMetrics metrics;
  double seconds = 0.0;  // wall time of the whole run
};

}  // namespace rigforge::editor
