#pragma once

namespace rigforge::cli {

// Exit codes shared by every verb.
inline constexpr int kExitSuccess = 0;
inline constexpr int kExitBadInput = 1;
inline constexpr int kExitBadUsage = 2;

// Runs the `rigforge` command line: parses the verb and its options, runs it, prints errors on stderr as
// one line, and returns the exit code.
int run(int argc, char** argv);

}  // namespace rigforge::cli
