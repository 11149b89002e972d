// completion.hpp: magpend's bash completion, generated from its command line: every subcommand,
// its options and the values each takes, read from the CLI11 definitions themselves (a flag takes
// none; a value of IsMember's {a,b} is one of those choices; a type or check naming DIR, FILE,
// PATH or SPEC completes folders, files, or spec files (*.yaml) and folders). `magpend completion`
// prints it; the build writes it beside the binary and installs it, so it cannot lag the options.
//
//   std::cout << BashCompletion(app);   // after every subcommand was added
#pragma once

#include <string>

#include <CLI/CLI.hpp>

#include "pipeline/cli/commands.hpp"

namespace magpend::cli {

std::string BashCompletion(const CLI::App& app);

// `magpend completion`: prints BashCompletion of `app` (its subcommands as they are when it runs).
Command AddCompletionCommand(CLI::App& app);

}  // namespace magpend::cli
