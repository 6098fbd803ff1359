#pragma once

#include <optional>
#include <string>
#include <string_view>

#include "errors.hpp"

namespace rigforge::python {

// Options that choose among named alternatives (solvers, weight methods, indexing, …) take the names the CLI
// uses, as str in Python. This is the value `parse` finds for `text`, or a usage error
// "`what`: expected `expected`, found 'text'".
template <typename Parse>
auto parseName(const std::string& text, Parse parse, const std::string& what, const std::string& expected) {
  const auto parsed = parse(std::string_view(text));
  if (!parsed) throwUsage(what + ": expected " + expected + ", found '" + text + "'");
  return *parsed;
}

}  // namespace rigforge::python
