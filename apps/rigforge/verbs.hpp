#pragma once

#include <CLI/CLI.hpp>
#include <functional>
#include <string>
#include <vector>

#include "rigforge/core/result.hpp"

namespace rigforge::cli {

// A verb registers its options on its CLI11 subcommand and returns the action to run once parsing succeeded.
// The action returns a Status; its error becomes the one-line message and the exit code.
using VerbAction = std::function<Status()>;

// One registration function per verb, each in its own verb_<name>.cpp.
VerbAction addInfoVerb(CLI::App& app);
VerbAction addConvertVerb(CLI::App& app);
VerbAction addDemoVerb(CLI::App& app);
VerbAction addIkVerb(CLI::App& app);
VerbAction addBenchIkVerb(CLI::App& app);
VerbAction addMatchVerb(CLI::App& app);
VerbAction addRenderVerb(CLI::App& app);
VerbAction addWeightsVerb(CLI::App& app);
VerbAction addRetargetVerb(CLI::App& app);
VerbAction addRigVerb(CLI::App& app);
VerbAction addEvalRigVerb(CLI::App& app);
VerbAction addStudyVerb(CLI::App& app);
VerbAction addBatchVerb(CLI::App& app);
VerbAction addStudioVerb(CLI::App& app);
// Replaces this process with the editor, rigforge-studio, given `arguments`; returns only on failure.
Status launchStudio(const std::vector<std::string>& arguments);

// Prints an error the way every verb does: `rigforge: <file>:<place>: <message>` on stderr.
void printError(const Error& error);

}  // namespace rigforge::cli
