#pragma once

#include <CLI/CLI.hpp>
#include <string>

#include "rigforge/core/result.hpp"
#include "rigforge/io/options.hpp"

namespace rigforge::cli {

// The `--unit` and `--up` overrides that every verb reading a file accepts, and their conversion into
// ImportOptions. Units are names (m, cm, mm, inch, ft, cmu) or a number of metres per file unit.
struct ImportFlags {
  std::string unit;  // empty: detect
  std::string up;    // empty: detect; otherwise y, z, -z or x
  bool keepUnits = false;

  void addTo(CLI::App& command);
  Result<ImportOptions> toOptions() const;
};

}  // namespace rigforge::cli
