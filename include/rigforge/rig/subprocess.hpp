#pragma once

#include <string>
#include <vector>

#include "rigforge/core/result.hpp"

namespace rigforge {

// How to run an external program: an argument vector (never a shell string, so paths with spaces or quotes
// are safe), the folder it runs in, a time limit and where its output streams go.
struct SubprocessSpec {
  std::vector<std::string> arguments;  // arguments[0] is the program, looked up on PATH when it has no '/'
  std::string workingDirectory;        // empty: the caller's working directory
  double timeoutSeconds = 600.0;       // > 0; the process group is killed when it runs longer
  std::string stdoutPath;              // file receiving the program's stdout; empty: /dev/null
  std::string stderrPath;              // file receiving the program's stderr; empty: /dev/null
};

// How a program ended.
struct SubprocessOutcome {
  int exitCode = 0;       // exit status, or 128 + signal number when killed by a signal
  bool timedOut = false;  // killed because it exceeded the time limit
  double seconds = 0.0;   // wall time
};

// Starts the program in its own process group and waits for it (or kills the group at the time limit).
// Errors: no arguments, a program that cannot be started (missing, not executable: the message names it and
// the reason), a working folder that does not exist. A non-zero exit is an outcome, not an error.
Result<SubprocessOutcome> runSubprocess(const SubprocessSpec& spec);

// What a tool's stderr adds to an error or report: "; its stderr: <its last `keptBytes`, trailing newlines
// removed>", or "" when it printed nothing.
std::string stderrNote(const std::string& stderrText, size_t keptBytes);

}  // namespace rigforge
