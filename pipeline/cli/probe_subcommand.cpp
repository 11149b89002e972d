// `magpend probe`: one parameter point from the command line (Probe, probe.hpp).
#include <algorithm>
#include <array>
#include <cmath>
#include <iostream>
#include <memory>

#include "pipeline/cli/commands.hpp"
#include "pipeline/cli/probe.hpp"
#include "pipeline/spec/limits.hpp"

namespace magpend::cli {
namespace {

// The option values as given (numbers are expressions, parsed by the action); the options
// themselves where the action asks whether one was given.
struct ProbeArgs {
  std::string model = "1", alpha, currents = "0,0", sigma;
  std::vector<std::string> sets;
  bool json = false;
  bool orbit = false;
  std::string amplitude, amplitudes, frequency, phase = "0", ic = "0.57,5.0";
  std::string transient_periods = "300", sample_periods = "64", samples_per_period = "64",
              tolerance = "1e-3", lyapunov_periods = "128", rtol = "1e-8", method = "arkode-erk";
  CLI::Option* currents_option = nullptr;
  CLI::Option* frequency_option = nullptr;
  std::vector<CLI::Option*> ac_options;  // --amplitude, --amplitudes, then the AC settings
};

// "x,y" as two numbers; `example` completes "expected " when there is no comma.
std::array<double, 2> ParsePair(const std::string& option, const std::string& text,
                                const std::string& example) {
  const auto comma = text.find(',');
  if (comma == std::string::npos)
    throw CLI::ValidationError(option, std::string("expected ").append(example));
  return {ParseNumber(option, text.substr(0, comma)), ParseNumber(option, text.substr(comma + 1))};
}

int ParseWhole(const std::string& option, const std::string& text) {
  const double x = ParseNumber(option, text);
  if (!(x > -1e9 && x < 1e9 && static_cast<double>(static_cast<int>(x)) == x))
    throw CLI::ValidationError(option, std::string("expected a whole number, got ").append(text));
  return static_cast<int>(x);
}

// The AC drive and its settings from the options (--frequency given).
void ParseAc(const ProbeArgs& o, ProbeRequest* q) {
  if (o.currents_option->count() > 0)
    throw CLI::ValidationError(
        "--currents", "gives constant currents and --frequency an AC drive: use one or the other");
  const bool one = o.ac_options[0]->count() > 0, two = o.ac_options[1]->count() > 0;
  if (one == two)
    throw CLI::ValidationError("--frequency",
                               "needs exactly one of --amplitude Im or --amplitudes Im1,Im2");
  AcDrive d;
  if (one) {
    d.amplitude_1_a = d.amplitude_2_a = ParseNumber("--amplitude", o.amplitude);
  } else {
    const auto a = ParsePair("--amplitudes", o.amplitudes, "Im1,Im2, e.g. 1,0.5");
    d.amplitude_1_a = a[0];
    d.amplitude_2_a = a[1];
  }
  d.frequency_hz = ParseNumber("--frequency", o.frequency);
  d.phase_rad = ParseNumber("--phase", o.phase);
  d.initial_state = ParsePair("--ic", o.ic, "theta,theta-dot, e.g. 0.57,5.0");
  q->ac = d;
  AcSettings& s = q->ac_settings;
  s.transient_periods = ParseWhole("--transient-periods", o.transient_periods);
  s.sample_periods = ParseWhole("--sample-periods", o.sample_periods);
  s.samples_per_period = ParseWhole("--samples-per-period", o.samples_per_period);
  s.tolerance_rad = ParseNumber("--tolerance", o.tolerance);
  s.lyapunov_periods = ParseWhole("--lyapunov-periods", o.lyapunov_periods);
  s.rtol = ParseNumber("--rtol", o.rtol);
  ParseMethod(o.method, &s.method);
  s.orbit = o.orbit;
  // The run's estimated cost against the environment's limits (pipeline/spec/limits.hpp), so that
  // 10^8 transient periods of a slow drive are refused instead of running for days.
  if (d.frequency_hz > 0 && std::isfinite(d.frequency_hz)) {
    const double periods =
        double(s.transient_periods) + s.sample_periods + 3.0 * s.lyapunov_periods;
    const double samples = double(s.sample_periods) * s.samples_per_period;
    Cost cost{.steps = Cost::AdaptiveSteps(periods / d.frequency_hz, samples),
              .bytes = 200.0 * std::max(samples, 0.0),
              .what = Cost::Num(periods) + " periods of " + Cost::Num(1.0 / d.frequency_hz) + " s"};
    std::vector<std::string> problems;
    const CostLimits limits = LimitsFromEnvironment(&problems);
    if (!problems.empty()) throw CLI::ValidationError("--frequency", problems.front());
    std::string part;
    if (const std::string why = CheckCost(cost, limits, &part); !why.empty())
      throw CLI::ValidationError("--transient-periods", why);
  }
}

int RunProbe(const ProbeArgs& o) {
  ProbeRequest q;
  ParseModel(o.model, &q.model);
  if (!o.alpha.empty()) q.alpha_rad = ParseNumber("--alpha", o.alpha);
  if (o.frequency_option->count() == 0) {
    for (const CLI::Option* a : o.ac_options)
      if (a->count() > 0)
        throw CLI::ValidationError(a->get_name(), "is an AC drive option: it needs --frequency");
    const auto c = ParsePair("--currents", o.currents, "I1,I2, e.g. 1,-1");
    q.currents = {c[0], c[1]};
  } else {
    ParseAc(o, &q);
  }
  if (!o.sigma.empty()) q.sigma_nm_per_a = ParseNumber("--sigma", o.sigma);
  ParseOverrides(o.sets, &q.overrides);
  const nlohmann::json j = Probe(q);
  std::cout << (o.json ? j.dump(2) + "\n" : FormatProbe(j));
  return kOk;
}

}  // namespace

Command AddProbeCommand(CLI::App& app) {
  auto o = std::make_shared<ProbeArgs>();
  CLI::App* probe = app.add_subcommand(
      "probe",
      "One parameter point: equilibria and stability (constant currents), or with --frequency "
      "the AC response: period class, strobe points, amplitude, spectrum, Lyapunov exponent");
  probe->add_option("--model", o->model, "1, 2 or hb")
      ->check(CLI::IsMember({"1", "2", "hb"}))
      ->capture_default_str();
  probe->add_option("--alpha", o->alpha, "coil angle in rad, e.g. pi/6 (default: preset)");
  o->currents_option =
      probe->add_option("--currents", o->currents, "constant currents I1,I2 in A, e.g. 1,-1")
          ->capture_default_str();
  probe->add_option("--sigma", o->sigma, "model 1 strength in N m/A (default: fit to model 2)");
  probe->add_option("--set", o->sets,
                    "override a parameter, key=value (repeatable), e.g. j_kg_m2=7e-4");
  probe->add_flag("--json", o->json, "print JSON");
  // AC drive: i1 = Im1 sin(2 pi f t), i2 = Im2 sin(2 pi f t - phase). Selected by --frequency.
  const std::string ac = "AC drive (with --frequency)";
  o->frequency_option =
      probe
          ->add_option("--frequency", o->frequency, "drive frequency f in Hz; selects the AC drive")
          ->group(ac);
  std::vector<CLI::Option*>& ac_opts = o->ac_options;
  ac_opts.push_back(
      probe->add_option("--amplitude", o->amplitude, "current amplitude Im1 = Im2 in A")
          ->group(ac));
  ac_opts.push_back(
      probe->add_option("--amplitudes", o->amplitudes, "current amplitudes Im1,Im2 in A")
          ->group(ac));
  // Every remaining AC setting is a string option with its default shown in --help.
  const auto ac_setting = [&](const char* name, std::string& value, const char* help) {
    ac_opts.push_back(probe->add_option(name, value, help)->capture_default_str()->group(ac));
    return ac_opts.back();
  };
  ac_setting("--phase", o->phase, "phase of coil 2 in rad, e.g. pi");
  ac_setting("--ic", o->ic, "initial state theta rad,theta-dot rad/s");
  ac_setting("--transient-periods", o->transient_periods,
             "drive periods discarded before the window");
  ac_setting("--sample-periods", o->sample_periods, "strobe points in the window (> 10)");
  ac_setting("--samples-per-period", o->samples_per_period,
             "theta samples per period for the spectrum");
  ac_setting("--tolerance", o->tolerance, "strobe points closer than this are one, rad");
  ac_setting("--lyapunov-periods", o->lyapunov_periods,
             "periods of the Lyapunov exponent, after the window");
  ac_setting("--rtol", o->rtol, "relative tolerance (absolute: rtol*1e-2)");
  ac_opts.push_back(probe
                        ->add_flag("--orbit", o->orbit,
                                   "also find the periodic orbit (period 1-10, Newton shooting) "
                                   "nearest the window's last strobe point")
                        ->group(ac));
  ac_setting("--method", o->method, "integrator")
      ->check(CLI::IsMember({"arkode-erk", "cvode-adams", "cvode-bdf"}));
  return {probe, [o] { return RunProbe(*o); }};
}

}  // namespace magpend::cli
