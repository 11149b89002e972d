// magpend: the command-line entry point. Exit codes: 0 ok, 1 a computation failed, 2 bad input.
// Each subcommand declares its options and its action in commands.hpp; main builds the app, parses
// and runs the chosen subcommand's action.
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "core/version.hpp"
#include "pipeline/cli/commands.hpp"

int main(int argc, char** argv) {
  using namespace magpend::cli;
  CLI::App app{
      "magpend: the two-coil magnetic pendulum study, from YAML experiment specs to data.\n"
      "Exit codes: 0 ok, 1 a computation failed, 2 bad input (spec, option or file).\n"
      "Example specs: " +
      std::string(magpend::kDataDir) +
      "/experiments (installed) or experiments/ of a checkout; `magpend run` writes to "
      "./build/out unless --out names a folder."};
  app.set_version_flag("--version", std::string("magpend ") + magpend::kVersion + " (" +
                                        magpend::kGitRevision + ")");
  app.require_subcommand(1);
  const std::string self = argc > 0 && argv[0] ? argv[0] : "magpend";
  // In the order `magpend --help` lists them.
  const std::vector<Command> commands = {AddRunCommand(app),      AddDepsCommand(app, self),
                                         AddValidateCommand(app), AddIndexCommand(app),
                                         AddReportCommand(app),   AddProbeCommand(app),
                                         AddFitCommand(app),      AddCompareCommand(app)};

  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    app.exit(e);
    return kBadInput;
  }
  for (const Command& c : commands)
    if (*c.subcommand) return RunAction(c.action);
  return kOk;
}
