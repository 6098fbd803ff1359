#pragma once

#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "cli.hpp"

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

}  // namespace rigforge::testing
