// magpend: the command-line entry point. Exit codes: 0 ok, 1 a computation failed, 2 bad input.
#include <algorithm>
#include <cstdio>
#include <iostream>
#include <set>
#include <sstream>

#include <CLI/CLI.hpp>

#include "cli/probe.hpp"
#include "cli/runner.hpp"
#include "io/atomic_file.hpp"
#include "model/expression.hpp"
#include "reports/index.hpp"
#include "spec/spec.hpp"
#include "version.hpp"

namespace {

constexpr int kOk = 0, kComputationFailed = 1, kBadInput = 2;

// Loads every spec; prints all diagnostics. Returns false when any spec is invalid.
bool LoadAll(const std::vector<std::string>& files, std::vector<magpend::ExperimentSpec>* specs) {
  bool ok = true;
  std::set<std::string> ids;
  for (const auto& f : files) {
    try {
      specs->push_back(magpend::LoadSpec(f));
      if (!ids.insert(specs->back().id).second) {
        std::cerr << f << ": id: '" << specs->back().id
                  << "' is used by another spec of this run\n";
        ok = false;
      }
    } catch (const std::runtime_error& e) {  // SpecError (all diagnostics) or FileError
      std::cerr << e.what() << "\n";
      ok = false;
    }
  }
  return ok;
}

double ParseNumber(const std::string& option, const std::string& text) {
  try {
    return magpend::EvaluateExpression(text);
  } catch (const magpend::ExpressionError& e) {
    throw CLI::ValidationError(option, e.what());
  }
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{
      "magpend: the two-coil magnetic pendulum study, from YAML experiment specs to data.\n"
      "Exit codes: 0 ok, 1 a computation failed, 2 bad input (spec, option or file)."};
  app.set_version_flag("--version", std::string("magpend ") + magpend::kVersion + " (" +
                                        magpend::kGitRevision + ")");
  app.require_subcommand(1);

  std::vector<std::string> run_files;
  std::string out_dir = "build/out";
  bool quiet = false;
  auto* run = app.add_subcommand(
      "run", "Run experiment specs; write <out>/<id>/result.json and data/*.csv");
  run->add_option("specs", run_files, "spec files (YAML)")->required()->check(CLI::ExistingFile);
  run->add_option("--out", out_dir, "output folder")->capture_default_str();
  run->add_flag("-q,--quiet", quiet, "print only failures");

  std::vector<std::string> validate_files;
  auto* validate = app.add_subcommand("validate", "Check specs without running them");
  validate->add_option("specs", validate_files, "spec files (YAML)")
      ->required()
      ->check(CLI::ExistingFile);

  std::string index_dir = "build/out";
  auto* index = app.add_subcommand(
      "index", "Write <dir>/index.json and index.html from the results in <dir>");
  index->add_option("dir", index_dir, "output folder")->capture_default_str();

  std::string model = "1", alpha, currents = "0,0", sigma;
  std::vector<std::string> sets;
  bool json = false;
  auto* probe = app.add_subcommand("probe", "Equilibria and stability at one parameter point");
  probe->add_option("--model", model, "1, 2 or hb")
      ->check(CLI::IsMember({"1", "2", "hb"}))
      ->capture_default_str();
  probe->add_option("--alpha", alpha, "coil angle in rad, e.g. pi/6 (default: preset)");
  probe->add_option("--currents", currents, "constant currents I1,I2 in A, e.g. 1,-1")
      ->capture_default_str();
  probe->add_option("--sigma", sigma, "model 1 strength in N m/A (default: fit to model 2)");
  probe->add_option("--set", sets,
                    "override a parameter, key=value (repeatable), e.g. j_kg_m2=7e-4");
  probe->add_flag("--json", json, "print JSON");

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

  try {
    if (*validate) {
      std::vector<magpend::ExperimentSpec> specs;
      if (!LoadAll(validate_files, &specs)) return kBadInput;
      for (const auto& s : specs) std::cout << s.source_file.string() << ": ok (" << s.id << ")\n";
      return kOk;
    }
    if (*run) {
      std::vector<magpend::ExperimentSpec> specs;
      if (!LoadAll(run_files, &specs)) return kBadInput;
      // Composite figures read other experiments' outputs: run them last.
      std::stable_partition(specs.begin(), specs.end(), [](const auto& s) { return !s.composite; });
      int failed = 0;
      for (const auto& s : specs) {
        const magpend::RunOutcome o = magpend::RunExperiment(s, out_dir);
        if (!o.ok) ++failed;
        if (!o.ok)
          std::cerr << s.id << ": FAILED: " << o.message << "\n";
        else if (!quiet)
          std::cout << s.id << ": ok -> " << (o.directory / "result.json").string() << "\n";
      }
      return failed ? kComputationFailed : kOk;
    }
    if (*index) {
      const magpend::IndexSummary s = magpend::WriteIndex(index_dir);
      std::cout << index_dir << "/index.json: " << s.experiments << " experiments, " << s.failed
                << " failed, " << s.incomplete << " incomplete\n";
      return s.failed || s.incomplete ? kComputationFailed : kOk;
    }
    if (*probe) {
      magpend::ProbeRequest q;
      magpend::ParseModel(model, &q.model);
      if (!alpha.empty()) q.alpha_rad = ParseNumber("--alpha", alpha);
      const auto comma = currents.find(',');
      if (comma == std::string::npos)
        throw CLI::ValidationError("--currents", "expected I1,I2, e.g. 1,-1");
      q.currents = {ParseNumber("--currents", currents.substr(0, comma)),
                    ParseNumber("--currents", currents.substr(comma + 1))};
      if (!sigma.empty()) q.sigma_nm_per_a = ParseNumber("--sigma", sigma);
      for (const auto& kv : sets) {
        const auto eq = kv.find('=');
        if (eq == std::string::npos)
          throw CLI::ValidationError("--set", "expected key=value, got '" + kv + "'");
        q.overrides[kv.substr(0, eq)] = ParseNumber("--set", kv.substr(eq + 1));
      }
      const nlohmann::json j = magpend::Probe(q);
      std::cout << (json ? j.dump(2) + "\n" : magpend::FormatProbe(j));
      return kOk;
    }
  } catch (const CLI::ValidationError& e) {
    std::cerr << "magpend: " << e.what() << "\n";
    return kBadInput;
  } catch (const std::invalid_argument& e) {
    std::cerr << "magpend: " << e.what() << "\n";
    return kBadInput;
  } catch (const magpend::FileError& e) {
    std::cerr << "magpend: " << e.what() << "\n";
    return kBadInput;
  } catch (const std::exception& e) {
    std::cerr << "magpend: " << e.what() << "\n";
    return kComputationFailed;
  }
  return kOk;
}
