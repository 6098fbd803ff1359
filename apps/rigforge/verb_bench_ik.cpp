#include <iostream>
#include <memory>

#include "rigforge/eval/ik_comparison.hpp"
#include "verbs.hpp"

namespace rigforge::cli {

namespace {

struct BenchIkOptions {
  bool json = false;
  bool quick = false;
  bool noKdl = false;
  int cases = 0;
  int repetitions = 0;
};

Status runBenchIk(const BenchIkOptions& options) {
  IkComparisonOptions comparison = options.quick ? IkComparisonOptions::quick() : IkComparisonOptions{};
  comparison.includeKdl = !options.noKdl;
  if (options.cases > 0) comparison.casesPerSet = options.cases;
  if (options.repetitions > 0) comparison.measure.repetitions = options.repetitions;
  const IkComparison result = runIkComparison(comparison);
  std::cout << (options.json ? ikComparisonToJson(result) : ikComparisonToTable(result));
  return {};
}

}  // namespace

VerbAction addBenchIkVerb(CLI::App& app) {
  auto options = std::make_shared<BenchIkOptions>();
  app.footer(
      "Runs every IK solver and orocos KDL (ChainIkSolverPos_LMA, ChainIkSolverPos_NR_JL) on the same seeded "
      "chains of 2, 3, 5, 10 and 30 joints: random reachable targets and the same directions out of reach "
      "(cold start from a bent pose), and a drifting target (warm start). Prints success rate, mean and p95 "
      "iterations, µs per solve, final error and the speed ratio to KDL LMA. Single thread; times vary "
      "with the machine's load.");
  app.add_flag("--json", options->json, "Print JSON instead of a table");
  app.add_flag("--quick", options->quick, "Chains of 3 and 10 joints, 20 targets per set, one repetition");
  app.add_flag("--no-kdl", options->noKdl, "Leave out the KDL solvers");
  app.add_option("--cases", options->cases, "Targets per set (tracking: frames)")
      ->type_name("N")
      ->check(CLI::PositiveNumber);
  app.add_option("--repetitions", options->repetitions, "Timing repetitions over each set")
      ->type_name("N")
      ->check(CLI::PositiveNumber);
  return [options] { return runBenchIk(*options); };
}

}  // namespace rigforge::cli
