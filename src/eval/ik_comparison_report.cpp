#include <cstdio>
#include <nlohmann/json.hpp>

#include "rigforge/eval/ik_comparison.hpp"

namespace rigforge {

IkComparisonOptions IkComparisonOptions::quick() {
  IkComparisonOptions options;
  options.chainLengths = {3, 10};
  options.casesPerSet = 20;
  options.measure.repetitions = 1;
  return options;
}

IkComparison runIkComparison(const IkComparisonOptions& options) {
  IkComparison comparison;
  comparison.options = options;
  for (const IkTargetSet set : {IkTargetSet::kReachable, IkTargetSet::kUnreachable, IkTargetSet::kTracking}) {
    for (const int joints : options.chainLengths) {
      // The same chain and the same targets for every solver of this row group.
      const IkBenchChain chain = makeBenchChain(joints, options.seed + static_cast<unsigned>(joints));
      const std::vector<IkBenchCase> cases =
          makeBenchCases(chain, set, options.casesPerSet, options.seed * 31u + static_cast<unsigned>(joints));
      const size_t first = comparison.rows.size();
      double kdlMicroseconds = 0.0;
      if (options.includeKdl) {
        for (const KdlSolver kdl : {KdlSolver::kLma, KdlSolver::kNrJl}) {
          Result<IkSolverStats> stats = measureKdl(kdl, chain, set, cases, options.measure);
          if (!stats) continue;
          if (kdl == KdlSolver::kLma) kdlMicroseconds = stats->microsecondsPerSolve;
          comparison.rows.push_back(*stats);
        }
      }
      for (const SolverKind kind : allSolverKinds()) {
        Result<IkSolverStats> stats = measureSolver(kind, chain, set, cases, options.measure);
        if (!stats) {
          if (set == IkTargetSet::kReachable) {
            comparison.skipped.push_back(std::string(toString(kind)) + " on " + std::to_string(joints) +
                                         " joints: " + stats.error().message);
          }
          continue;
        }
        comparison.rows.push_back(*stats);
      }
      for (size_t r = first; r < comparison.rows.size(); ++r) {
        IkSolverStats& row = comparison.rows[r];
        if (kdlMicroseconds > 0.0 && row.microsecondsPerSolve > 0.0) {
          row.ratioToKdlLma = kdlMicroseconds / row.microsecondsPerSolve;
        }
      }
    }
  }
  return comparison;
}

std::string ikComparisonToTable(const IkComparison& comparison) {
  std::string text;
  char line[384];
  std::snprintf(line, sizeof line, "%-11s %6s  %-18s %8s %9s %8s %11s %10s %10s %10s %9s\n", "set", "joints",
                "solver", "success", "mean it", "p95 it", "µs/solve", "err p50 m", "err p95 m", "err max m",
                "×KDL LMA");
  text += line;
  for (const IkSolverStats& row : comparison.rows) {
    std::snprintf(line, sizeof line,
                  "%-11s %6d  %-18s %7.1f%% %9.1f %8.0f %11.2f %10.1e %10.1e %10.1e %9.1f\n",
                  toString(row.set), row.joints, row.solver.c_str(), 100.0 * row.successRate,
                  row.meanIterations, row.p95Iterations, row.microsecondsPerSolve, row.medianError,
                  row.p95Error, row.maxError, row.ratioToKdlLma);
    text += line;
  }
  std::snprintf(line, sizeof line,
                "tolerance %.0e × chain reach for every solver (KDL's included), %d iterations at most (KDL "
                "LMA 500, NR_JL "
                "100), %d cases per set, time of the fastest of %d repetitions; err = final effector "
                "distance to the target "
                "(unreachable: beyond the closest point); ×KDL LMA = KDL LMA's µs ÷ the row's µs\n",
                comparison.options.measure.toleranceFraction, comparison.options.measure.maxIterations,
                comparison.options.casesPerSet, comparison.options.measure.repetitions);
  text += line;
  for (const std::string& skipped : comparison.skipped) text += "skipped: " + skipped + "\n";
  return text;
}

std::string ikComparisonToJson(const IkComparison& comparison) {
  nlohmann::json rows = nlohmann::json::array();
  for (const IkSolverStats& row : comparison.rows) {
    rows.push_back({{"solver", row.solver},
                    {"set", toString(row.set)},
                    {"joints", row.joints},
                    {"solves", row.solves},
                    {"successRate", row.successRate},
                    {"meanIterations", row.meanIterations},
                    {"p95Iterations", row.p95Iterations},
                    {"microsecondsPerSolve", row.microsecondsPerSolve},
                    {"meanError", row.meanError},
                    {"medianError", row.medianError},
                    {"p95Error", row.p95Error},
                    {"maxError", row.maxError},
                    {"ratioToKdlLma", row.ratioToKdlLma}});
  }
  const IkComparisonOptions& options = comparison.options;
  const nlohmann::json document = {{"options",
                                    {{"chainLengths", options.chainLengths},
                                     {"casesPerSet", options.casesPerSet},
                                     {"toleranceFraction", options.measure.toleranceFraction},
                                     {"maxIterations", options.measure.maxIterations},
                                     {"repetitions", options.measure.repetitions},
                                     {"includeKdl", options.includeKdl},
                                     {"seed", options.seed}}},
                                   {"rows", rows},
                                   {"skipped", comparison.skipped}};
  return document.dump(2) + "\n";
}

}  // namespace rigforge
