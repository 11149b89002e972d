// magpend: the command-line entry point. Exit codes: 0 ok, 1 a computation failed on valid input,
// 2 bad input (the footer of --help says which is which).
// Each subcommand declares its options and its action in commands.hpp; main builds the app, parses
// and runs the chosen subcommand's action.
#include <cstdio>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "core/ensemble/distributed.hpp"
#include "core/io/atomic_file.hpp"
#include "core/version.hpp"
#include "pipeline/cli/commands.hpp"
#include "pipeline/cli/completion.hpp"

namespace {

// Under mpirun / srun every rank runs the command; only rank 0 writes files and prints. The
// others compute tiles of `magpend run` and do nothing for the other commands.
struct ClusterSession {
  ClusterSession(int* argc, char*** argv) {
    magpend::cluster::Init(argc, argv);
    if (magpend::cluster::Rank() == 0) return;
    magpend::SetOutputsWritten(false);
    if (std::freopen("/dev/null", "w", stdout) == nullptr ||
        std::freopen("/dev/null", "w", stderr) == nullptr)
      magpend::cluster::Abort("magpend: a rank cannot silence its output", 1);
  }
  ~ClusterSession() { magpend::cluster::Finalize(); }
};

}  // namespace

int main(int argc, char** argv) {
  using namespace magpend::cli;
  const ClusterSession session(&argc, &argv);
  CLI::App app{
      "magpend: the two-coil magnetic pendulum study, from YAML experiment specs to data.\n"
      "Example specs: " +
      std::string(magpend::kDataDir) +
      "/experiments (installed) or experiments/ of a checkout; `magpend run` writes to "
      "./build/out unless --out names a folder."};
  app.footer(R"(Exit codes:
  0  ok
  1  a computation failed on valid input (its result.json says why, with the solver's flag)
  2  bad input: a spec, option, log or other file that is malformed, missing, not a regular
     file, or whose estimated cost is above the limits; nothing of it is run.
  `magpend run` runs every valid spec even when one of them fails, and exits 2 when any failed
  for an input, else 1 when any failed.
Limits, checked against each spec's estimated cost before it runs: MAGPEND_MAX_STEPS (default
  2e11 integration steps), MAGPEND_MAX_MEMORY_MB (4096), MAGPEND_MAX_PIXELS (5e7); a spec may
  set its own in a `limits:` section.
)");
  app.set_version_flag("--version", std::string("magpend ") + magpend::kVersion + " (" +
                                        magpend::kGitRevision + ")");
  app.require_subcommand(1);
  // Errors of the command line as every other error of magpend: "magpend: <what>".
  app.failure_message([](const CLI::App* a, const CLI::Error& e) {
    return std::string("magpend: ").append(CLI::FailureMessage::simple(a, e));
  });
  const std::string self = argc > 0 && argv[0] ? argv[0] : "magpend";
  // In the order `magpend --help` lists them.
  const std::vector<Command> commands = {
      AddRunCommand(app),     AddDepsCommand(app, self), AddValidateCommand(app),
      AddSchemaCommand(app),  AddIndexCommand(app),      AddReportCommand(app),
      AddProbeCommand(app),   AddFitCommand(app),        AddIdentifyCommand(app),
      AddCompareCommand(app), AddCompletionCommand(app)};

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
  for (const Command& c : commands) {
    if (!*c.subcommand) continue;
    if (magpend::cluster::Rank() != 0 && c.subcommand->get_name() != "run") return kOk;
    return RunAction(c.action);
  }
  return kOk;
}
