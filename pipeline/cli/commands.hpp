// commands.hpp: the subcommands of `magpend`, one function each that declares the subcommand's
// options and help on the app and returns its action.
//
// An action runs after the command line parsed, when its subcommand was chosen, and returns the
// exit code: kOk, kComputationFailed or kBadInput. It throws CLI::ValidationError for an option
// value that does not parse; RunAction turns that and the computation's exceptions into a message
// on stderr and an exit code.
//
//   CLI::App app{"magpend"};
//   const std::vector<Command> commands = {AddRunCommand(app), AddProbeCommand(app)};
//   app.parse(argc, argv);
//   for (const Command& c : commands) if (*c.subcommand) return RunAction(c.action);
#pragma once

#include <array>
#include <functional>
#include <map>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "pipeline/spec/spec.hpp"

namespace magpend::cli {

constexpr int kOk = 0, kComputationFailed = 1, kBadInput = 2;

struct Command {
  CLI::App* subcommand = nullptr;  // owned by the app
  std::function<int()> action;     // owns the storage the subcommand's options write
};

// `magpend run specs… [--out DIR] [-q] [--profile P]`.
Command AddRunCommand(CLI::App& app);
// `magpend deps specs… --makefile FILE [--out DIR] [--profile P] [--magpend BIN]`; the rules run
// `self` (argv[0]) unless --magpend names another binary.
Command AddDepsCommand(CLI::App& app, const std::string& self);
// `magpend validate specs…`.
Command AddValidateCommand(CLI::App& app);
// `magpend schema [--out DIR]`: JSON Schemas of specs, result.json and manifest.json.
Command AddSchemaCommand(CLI::App& app);
// `magpend index [DIR]`.
Command AddIndexCommand(CLI::App& app);
// `magpend report [--results DIR] [--report DIR] [--no-pdf]`.
Command AddReportCommand(CLI::App& app);
// `magpend probe …`: constant currents, or with --frequency an AC drive (probe_subcommand.cpp).
Command AddProbeCommand(CLI::App& app);
// `magpend fit --log FILE… --free NAMES …` (fit_subcommand.cpp).
Command AddFitCommand(CLI::App& app);
// `magpend identify LOG… [--out DIR]` (identify_subcommand.cpp).
Command AddIdentifyCommand(CLI::App& app);
// `magpend compare OLD NEW [--diff DIR] [--json]` (compare_subcommand.cpp).
Command AddCompareCommand(CLI::App& app);

// Runs an action: its exit code, or for an exception "magpend: <what>" on stderr and kBadInput
// (CLI::ValidationError, std::invalid_argument, LogError, FileError) or kComputationFailed (any
// other std::exception).
int RunAction(const std::function<int()>& action);

// Loads every spec; prints all diagnostics (and ids used twice) on stderr. Returns false when any
// spec is invalid.
bool LoadAll(const std::vector<std::string>& files, std::vector<ExperimentSpec>* specs);
// Specs given together are also checked against each other: a cycle of specs that read each
// other's results, an `over` experiment that writes no table the figure draws beneath it.
// "; reads X, Y, not among the specs given: ..." for the experiments `spec` reads that are not
// in `given` ("" when all are): what `validate` adds to a spec's ok line.
std::string ValidateNotes(const ExperimentSpec& spec, const std::vector<ExperimentSpec>& given);

// An option's value as a number expression ("pi/6", "7e-4"); throws CLI::ValidationError naming
// the option when it does not parse.
double ParseNumber(const std::string& option, const std::string& text);

// Typed options whose values may be number expressions: the transform evaluates "pi/6" or
// "2*pi/3" to the number's text before CLI11 converts it, so the option stores a double (FLOAT in
// --help) or an int (INT: the value must be whole), and a list option (delimiter ',') takes an
// expression per element. An expression that does not parse is the option's parse error.
CLI::Option* AddNumber(CLI::App* app, const std::string& name, double* value,
                       const std::string& help);
CLI::Option* AddWhole(CLI::App* app, const std::string& name, int* value, const std::string& help);
// "x,y": two numbers (FLOAT ... in --help); the action checks the count with NumberPair.
CLI::Option* AddNumbers(CLI::App* app, const std::string& name, std::vector<double>* values,
                        const std::string& help);
// The two values of an AddNumbers option, or a ValidationError "expected <example>".
std::array<double, 2> NumberPair(const std::string& option, const std::vector<double>& values,
                                 const std::string& example);

// "key=value" options (--set) into *overrides, each value a number expression; throws
// CLI::ValidationError for an entry without '='.
void ParseOverrides(const std::vector<std::string>& entries,
                    std::map<std::string, double>* overrides);

}  // namespace magpend::cli
