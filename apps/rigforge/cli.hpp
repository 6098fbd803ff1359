#pragma once

#include <CLI/CLI.hpp>

#include <functional>
#include <string>

#include "rigforge/core/result.hpp"

namespace rigforge::cli {

// Exit codes shared by every verb.
inline constexpr int kExitSuccess = 0;
inline constexpr int kExitBadInput = 1;
inline constexpr int kExitBadUsage = 2;

// Runs the `rigforge` command line: parses the verb and its options, runs it, prints errors on stderr as
// one line, and returns the exit code.
int run(int argc, char** argv);

// A verb registers its options on its CLI11 subcommand and returns the action to run once parsing succeeded.
// The action returns a Status; its error becomes the one-line message and the exit code.
using VerbAction = std::function<Status()>;

VerbAction addInfoVerb(CLI::App& app);
VerbAction addConvertVerb(CLI::App& app);
VerbAction addDemoVerb(CLI::App& app);

// Prints an error the way every verb does: `rigforge: <file>:<place>: <message>` on stderr.
void printError(const Error& error);

}  // namespace rigforge::cli
