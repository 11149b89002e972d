// magpend: the command-line entry point. Exit codes: 0 ok, 1 a computation failed, 2 bad input.
#include <algorithm>
#include <cstdio>
#include <iostream>
#include <set>
#include <sstream>

#include <CLI/CLI.hpp>

#include "cli/fit_command.hpp"
#include "cli/make_rules.hpp"
#include "cli/probe.hpp"
#include "cli/runner.hpp"
#include "io/atomic_file.hpp"
#include "io/csv.hpp"
#include "model/expression.hpp"
#include "reports/index.hpp"
#include "reports/report.hpp"
#include "spec/profile.hpp"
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
  std::string profile = "full";
  run->add_option("--profile", profile, "full, or quick: every spec at reduced resolution")
      ->check(CLI::IsMember(magpend::ProfileNames()))
      ->capture_default_str();

  std::vector<std::string> deps_files;
  std::string deps_out = "build/out", deps_profile = "full", deps_makefile, deps_binary;
  auto* deps = app.add_subcommand(
      "deps", "Write a makefile that reruns each spec when it, its inputs or magpend change");
  deps->add_option("specs", deps_files, "spec files (YAML)")->required()->check(CLI::ExistingFile);
  deps->add_option("--out", deps_out, "output folder of the runs")->capture_default_str();
  deps->add_option("--profile", deps_profile, "profile of the runs")
      ->check(CLI::IsMember(magpend::ProfileNames()))
      ->capture_default_str();
  deps->add_option("--makefile", deps_makefile, "file to write (rewritten only when it changes)")
      ->required();
  deps->add_option("--magpend", deps_binary, "the binary the rules run (default: this one)");

  std::vector<std::string> validate_files;
  auto* validate = app.add_subcommand("validate", "Check specs without running them");
  validate->add_option("specs", validate_files, "spec files (YAML)")
      ->required()
      ->check(CLI::ExistingFile);

  std::string index_dir = "build/out";
  auto* index = app.add_subcommand(
      "index", "Write <dir>/index.json and index.html from the results in <dir>");
  index->add_option("dir", index_dir, "output folder")->capture_default_str();

  std::string report_out = "build/out", report_dir = "build/report";
  bool report_no_pdf = false;
  auto* report = app.add_subcommand(
      "report", "Write the report (index.html, report.pdf, manifest.json) from the results");
  report->add_option("--out", report_out, "output folder of the runs")->capture_default_str();
  report->add_option("--report", report_dir, "report folder to write")->capture_default_str();
  report->add_flag("--no-pdf", report_no_pdf, "skip report.pdf");

  std::string model = "1", alpha, currents = "0,0", sigma;
  std::vector<std::string> sets;
  bool json = false;
  std::string amplitude, amplitudes, frequency, phase = "0", ic = "0.57,5.0";
  std::string transient_periods = "300", sample_periods = "64", samples_per_period = "64",
              tolerance = "1e-3", lyapunov_periods = "128", rtol = "1e-8", method = "arkode-erk";
  auto* probe = app.add_subcommand(
      "probe",
      "One parameter point: equilibria and stability (constant currents), or with --frequency "
      "the AC response: period class, strobe points, amplitude, spectrum, Lyapunov exponent");
  probe->add_option("--model", model, "1, 2 or hb")
      ->check(CLI::IsMember({"1", "2", "hb"}))
      ->capture_default_str();
  probe->add_option("--alpha", alpha, "coil angle in rad, e.g. pi/6 (default: preset)");
  auto* currents_opt =
      probe->add_option("--currents", currents, "constant currents I1,I2 in A, e.g. 1,-1")
          ->capture_default_str();
  probe->add_option("--sigma", sigma, "model 1 strength in N m/A (default: fit to model 2)");
  probe->add_option("--set", sets,
                    "override a parameter, key=value (repeatable), e.g. j_kg_m2=7e-4");
  probe->add_flag("--json", json, "print JSON");
  // AC drive: i1 = Im1 sin(2 pi f t), i2 = Im2 sin(2 pi f t - phase). Selected by --frequency.
  const std::string ac = "AC drive (with --frequency)";
  auto* frequency_opt =
      probe->add_option("--frequency", frequency, "drive frequency f in Hz; selects the AC drive")
          ->group(ac);
  std::vector<CLI::Option*> ac_opts;
  ac_opts.push_back(
      probe->add_option("--amplitude", amplitude, "current amplitude Im1 = Im2 in A")->group(ac));
  ac_opts.push_back(
      probe->add_option("--amplitudes", amplitudes, "current amplitudes Im1,Im2 in A")->group(ac));
  // Every remaining AC setting is a string option with its default shown in --help.
  const auto ac_setting = [&](const char* name, std::string& value, const char* help) {
    ac_opts.push_back(probe->add_option(name, value, help)->capture_default_str()->group(ac));
    return ac_opts.back();
  };
  ac_setting("--phase", phase, "phase of coil 2 in rad, e.g. pi");
  ac_setting("--ic", ic, "initial state theta rad,theta-dot rad/s");
  ac_setting("--transient-periods", transient_periods, "drive periods discarded before the window");
  ac_setting("--sample-periods", sample_periods, "strobe points in the window (> 10)");
  ac_setting("--samples-per-period", samples_per_period,
             "theta samples per period for the spectrum");
  ac_setting("--tolerance", tolerance, "strobe points closer than this are one, rad");
  ac_setting("--lyapunov-periods", lyapunov_periods,
             "periods of the Lyapunov exponent, after the window");
  ac_setting("--rtol", rtol, "relative tolerance (absolute: rtol*1e-2)");
  ac_setting("--method", method, "integrator")
      ->check(CLI::IsMember({"arkode-erk", "cvode-adams", "cvode-bdf"}));

  auto* fit =
      app.add_subcommand("fit", "Fit model 1 or 2 to encoder logs (magpend CSV or LabVIEW LVM)");
  std::string fit_model = "2", fit_free, fit_sigma, fit_window, fit_trace;
  std::vector<std::string> fit_logs, fit_sets;
  double fit_segment = magpend::TrajectoryFitOptions{}.segment_s;
  bool fit_json = false;
  magpend::LvmChannels lvm;
  fit->add_option("--model", fit_model, "1 or 2")
      ->check(CLI::IsMember({"1", "2"}))
      ->capture_default_str();
  fit->add_option("--log", fit_logs, "log file(s): .csv (magpend log v1) or .lvm")
      ->required()
      ->check(CLI::ExistingFile);
  fit->add_option("--free", fit_free,
                  "parameters to fit, comma-separated: J, beta, C, gamma, Mc, Ms, vs, chi, alpha, "
                  "and a, b (model 2) or sigma, epsilon (model 1)")
      ->required();
  fit->add_option("--set", fit_sets, "start value of a parameter, key=value (spec keys)");
  fit->add_option("--sigma", fit_sigma, "model 1 start sigma in N m/A (default: fit to model 2)");
  fit->add_option("--segment", fit_segment, "shooting segment length, s")->capture_default_str();
  fit->add_option("--window", fit_window, "fitted time window from,to in s (default: all)");
  fit->add_option("--trace", fit_trace, "write data and fitted theta to this CSV");
  fit->add_flag("--json", fit_json, "print JSON");
  fit->add_option("--lvm-angle", lvm.angle, "LVM: the angle channel's name");
  fit->add_option("--lvm-angle-unit", lvm.angle_unit, "LVM: counts, deg or rad")
      ->check(CLI::IsMember({"counts", "deg", "rad"}))
      ->capture_default_str();
  fit->add_option("--lvm-current-1", lvm.current_1, "LVM: coil 1 current channel (A)");
  fit->add_option("--lvm-current-2", lvm.current_2, "LVM: coil 2 current channel (A)");
  fit->add_option("--lvm-counts-per-rev", lvm.counts_per_rev, "LVM: encoder counts per revolution")
      ->capture_default_str();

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
      for (auto& s : specs) magpend::ApplyProfile(profile, &s, nullptr);
      // Specs read other experiments' outputs (composite panels, fits' logs, from_fit): run
      // what they read first.
      std::string cycle;
      specs = magpend::OrderByDependencies(std::move(specs), &cycle);
      if (!cycle.empty()) {
        std::cerr << "magpend: specs depend on each other in a cycle: " << cycle << "\n";
        return kBadInput;
      }
      int failed = 0;
      for (const auto& s : specs) {
        const magpend::RunOutcome o = magpend::RunExperiment(s, out_dir);
        if (!o.ok) ++failed;
        if (!o.ok)
          std::cerr << s.id << ": FAILED: " << o.message << "\n";
        else if (!quiet)  // flushed per spec: a long run (minutes of sweeps) shows its progress
          std::cout << s.id << ": ok -> " << (o.directory / "result.json").string() << std::endl;
      }
      return failed ? kComputationFailed : kOk;
    }
    if (*deps) {
      std::vector<magpend::ExperimentSpec> specs;
      if (!LoadAll(deps_files, &specs)) return kBadInput;
      std::string why;
      const std::string mk =
          magpend::MakeRules(specs, deps_files, deps_out, deps_profile,
                             deps_binary.empty() ? std::string(argv[0]) : deps_binary, &why);
      if (mk.empty()) {
        std::cerr << "magpend deps: " << why << "\n";
        return kBadInput;
      }
      std::string old;
      try {
        old = magpend::ReadFile(deps_makefile);
      } catch (const std::exception&) {
      }
      if (old != mk) magpend::WriteFileAtomically(deps_makefile, mk);
      return kOk;
    }
    if (*report) {
      const magpend::ReportSummary s = magpend::WriteReport(
          {.out_dir = report_out, .report_dir = report_dir, .pdf = !report_no_pdf});
      std::cout << report_dir << "/index.html: " << s.experiments << " experiments, " << s.failed
                << " failed, " << s.missing << " missing, " << s.claims << " of 12 claims computed";
      if (!report_no_pdf) std::cout << "; report.pdf: " << s.pdf_pages << " pages";
      std::cout << "\n";
      return s.failed || s.missing ? kComputationFailed : kOk;
    }
    if (*index) {
      const magpend::IndexSummary s = magpend::WriteIndex(index_dir);
      std::cout << index_dir << "/index.json: " << s.experiments << " experiments, " << s.failed
                << " failed, " << s.incomplete << " incomplete\n";
      return s.failed || s.incomplete ? kComputationFailed : kOk;
    }
    if (*fit) {
      magpend::FitLogRequest q;
      magpend::ParseModel(fit_model, &q.model);
      for (const auto& f : fit_logs) q.logs.emplace_back(f);
      q.lvm = lvm;
      std::stringstream names(fit_free);
      for (std::string name; std::getline(names, name, ',');)
        if (!name.empty()) q.options.free.push_back(name);
      for (const auto& kv : fit_sets) {
        const auto eq = kv.find('=');
        if (eq == std::string::npos)
          throw CLI::ValidationError("--set", "expected key=value, got '" + kv + "'");
        q.overrides[kv.substr(0, eq)] = ParseNumber("--set", kv.substr(eq + 1));
      }
      if (!fit_sigma.empty()) q.sigma_nm_per_a = ParseNumber("--sigma", fit_sigma);
      q.options.segment_s = fit_segment;
      if (!fit_window.empty()) {
        const auto comma = fit_window.find(',');
        if (comma == std::string::npos)
          throw CLI::ValidationError("--window", "expected from,to in s, e.g. 2,20");
        q.options.from_s = ParseNumber("--window", fit_window.substr(0, comma));
        q.options.to_s = ParseNumber("--window", fit_window.substr(comma + 1));
      }
      const magpend::TrajectoryFitResult r = magpend::FitLogs(q);
      if (!fit_trace.empty() && !r.traces.empty())
        magpend::WriteCsv(magpend::FitTraceTable(r, 1), fit_trace);
      std::cout << (fit_json ? r.ToJson().dump(2) + "\n" : magpend::FormatFit(r));
      if (!r.ok) std::cerr << "magpend: the fit failed: " << r.message << "\n";
      return r.ok ? kOk : kComputationFailed;
    }
    if (*probe) {
      magpend::ProbeRequest q;
      magpend::ParseModel(model, &q.model);
      if (!alpha.empty()) q.alpha_rad = ParseNumber("--alpha", alpha);
      const auto pair = [](const std::string& option, const std::string& text,
                           const std::string& example) {
        const auto comma = text.find(',');
        if (comma == std::string::npos)
          throw CLI::ValidationError(option, std::string("expected ").append(example));
        return std::array<double, 2>{ParseNumber(option, text.substr(0, comma)),
                                     ParseNumber(option, text.substr(comma + 1))};
      };
      const auto whole = [](const std::string& option, const std::string& text) {
        const double x = ParseNumber(option, text);
        if (!(x > -1e9 && x < 1e9 && static_cast<double>(static_cast<int>(x)) == x))
          throw CLI::ValidationError(option,
                                     std::string("expected a whole number, got ").append(text));
        return static_cast<int>(x);
      };
      if (frequency_opt->count() == 0) {
        for (const CLI::Option* o : ac_opts)
          if (o->count() > 0)
            throw CLI::ValidationError(o->get_name(),
                                       "is an AC drive option: it needs --frequency");
        const auto c = pair("--currents", currents, "I1,I2, e.g. 1,-1");
        q.currents = {c[0], c[1]};
      } else {
        if (currents_opt->count() > 0)
          throw CLI::ValidationError(
              "--currents",
              "gives constant currents and --frequency an AC drive: use one or the other");
        const bool one = ac_opts[0]->count() > 0, two = ac_opts[1]->count() > 0;
        if (one == two)
          throw CLI::ValidationError("--frequency",
                                     "needs exactly one of --amplitude Im or --amplitudes Im1,Im2");
        magpend::AcDrive d;
        if (one) {
          d.amplitude_1_a = d.amplitude_2_a = ParseNumber("--amplitude", amplitude);
        } else {
          const auto a = pair("--amplitudes", amplitudes, "Im1,Im2, e.g. 1,0.5");
          d.amplitude_1_a = a[0];
          d.amplitude_2_a = a[1];
        }
        d.frequency_hz = ParseNumber("--frequency", frequency);
        d.phase_rad = ParseNumber("--phase", phase);
        d.initial_state = pair("--ic", ic, "theta,theta-dot, e.g. 0.57,5.0");
        q.ac = d;
        magpend::AcSettings& s = q.ac_settings;
        s.transient_periods = whole("--transient-periods", transient_periods);
        s.sample_periods = whole("--sample-periods", sample_periods);
        s.samples_per_period = whole("--samples-per-period", samples_per_period);
        s.tolerance_rad = ParseNumber("--tolerance", tolerance);
        s.lyapunov_periods = whole("--lyapunov-periods", lyapunov_periods);
        s.rtol = ParseNumber("--rtol", rtol);
        magpend::ParseMethod(method, &s.method);
      }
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
  } catch (const magpend::LogError& e) {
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
