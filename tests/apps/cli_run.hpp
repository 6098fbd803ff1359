#pragma once

#include <gtest/gtest.h>

#include <cstdio>
#include <string>
#include <vector>

#include "cli.hpp"
#include "rigforge/core/math.hpp"

namespace rigforge::testing {

// What one `rigforge` invocation did: its exit code and what it printed.
struct CliRun {
  int exitCode = -1;
  std::string out;  // captured stdout
  std::string err;  // captured stderr
};

// Runs the CLI in-process with `arguments` (without the program name), capturing both streams.
inline CliRun runCli(std::vector<std::string> arguments) {
  arguments.insert(arguments.begin(), "rigforge");
  std::vector<char*> argv;
  for (std::string& argument : arguments) argv.push_back(argument.data());
  ::testing::internal::CaptureStdout();
  ::testing::internal::CaptureStderr();
  CliRun run;
  run.exitCode = cli::run(static_cast<int>(argv.size()), argv.data());
  run.out = ::testing::internal::GetCapturedStdout();
  run.err = ::testing::internal::GetCapturedStderr();
  return run;
}

// A position as the CLI takes it (--target x,y,z), in metres to the micrometre.
inline std::string coordinates(const Vec3& v) {
  char text[96];
  std::snprintf(text, sizeof text, "%.6f,%.6f,%.6f", v.x(), v.y(), v.z());
  return text;
}

}  // namespace rigforge::testing
