// `magpend probe`: one parameter point from the command line (Probe, probe.hpp).
#include <algorithm>
#include <array>
#include <cmath>
#include <iostream>
#include <memory>

#include "core/io/format.hpp"
#include "pipeline/cli/commands.hpp"
#include "pipeline/cli/probe.hpp"
#include "pipeline/spec/limits.hpp"

namespace magpend::cli {
namespace {

// The option values, typed (number options take expressions, AddNumber); the options themselves
// where the action asks whether one was given.
struct ProbeArgs {
  std::string model = "1", method = "arkode-erk";
  double alpha_rad = 0, sigma_nm_per_a = 0, frequency_hz = 0, amplitude_a = 0, phase_rad = 0;
  std::vector<double> currents_a = {0, 0}, amplitudes_a, ic = {0.57, 5.0};
  AcSettings settings;  // the AC settings' options write here (the method as text, above)
  std::vector<std::string> sets;
  bool json = false;
  CLI::Option* alpha_option = nullptr;
  CLI::Option* sigma_option = nullptr;
  CLI::Option* frequency_option = nullptr;
  CLI::Option* amplitude_option = nullptr;
};

// The AC drive and its settings from the options (--frequency given; CLI11 has checked that no
// constant-current option is given with it, and no AC option without it).
void ParseAc(const ProbeArgs& o, ProbeRequest* q) {
  if ((o.amplitude_option->count() > 0) == !o.amplitudes_a.empty())
    throw CLI::ValidationError("--frequency",
                               "needs exactly one of --amplitude Im or --amplitudes Im1,Im2");
  AcDrive d;
  if (o.amplitude_option->count() > 0) {
    d.amplitude_1_a = d.amplitude_2_a = o.amplitude_a;
  } else {
    const auto a = NumberPair("--amplitudes", o.amplitudes_a, "Im1,Im2, e.g. 1,0.5");
    d.amplitude_1_a = a[0];
    d.amplitude_2_a = a[1];
  }
  d.frequency_hz = o.frequency_hz;
  d.phase_rad = o.phase_rad;
  d.initial_state = NumberPair("--ic", o.ic, "theta,theta-dot, e.g. 0.57,5.0");
  q->ac = d;
  AcSettings& s = q->ac_settings;
  s = o.settings;
  ParseMethod(o.method, &s.method);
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
  if (o.alpha_option->count() > 0) q.alpha_rad = o.alpha_rad;
  if (o.frequency_option->count() == 0) {
    const auto c = NumberPair("--currents", o.currents_a, "I1,I2, e.g. 1,-1");
    for (const double i : c)
      if (!(std::abs(i) <= 10.0))
        throw CLI::ValidationError("--currents", FormatNumber(i) +
                                                     " A violates -10 <= current <= 10 (A), the "
                                                     "bound of a spec's drive");
    q.currents = {c[0], c[1]};
  } else {
    ParseAc(o, &q);
  }
  if (o.sigma_option->count() > 0) q.sigma_nm_per_a = o.sigma_nm_per_a;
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
  o->alpha_option =
      AddNumber(probe, "--alpha", &o->alpha_rad, "coil angle in rad, e.g. pi/6 (default: preset)");
  CLI::Option* currents =
      AddNumbers(probe, "--currents", &o->currents_a, "constant currents I1,I2 in A, e.g. 1,-1")
          ->capture_default_str();
  o->sigma_option = AddNumber(probe, "--sigma", &o->sigma_nm_per_a,
                              "model 1 strength in N m/A (default: fit to model 2)");
  probe->add_option("--set", o->sets,
                    "override a parameter, key=value (repeatable), e.g. j_kg_m2=7e-4");
  probe->add_flag("--json", o->json, "print JSON");
  // AC drive: i1 = Im1 sin(2 pi f t), i2 = Im2 sin(2 pi f t - phase). Selected by --frequency;
  // every other AC option needs it, and it excludes --currents.
  const std::string ac = "AC drive (with --frequency)";
  o->frequency_option = AddNumber(probe, "--frequency", &o->frequency_hz,
                                  "drive frequency f in Hz; selects the AC drive")
                            ->group(ac)
                            ->excludes(currents);
  o->amplitude_option =
      AddNumber(probe, "--amplitude", &o->amplitude_a, "current amplitude Im1 = Im2 in A")
          ->group(ac)
          ->needs(o->frequency_option);
  AddNumbers(probe, "--amplitudes", &o->amplitudes_a, "current amplitudes Im1,Im2 in A")
      ->group(ac)
      ->needs(o->frequency_option)
      ->excludes(o->amplitude_option);
  // The remaining AC settings, with their defaults shown in --help.
  const auto ac_setting = [&](CLI::Option* option) {
    return option->capture_default_str()->group(ac)->needs(o->frequency_option);
  };
  ac_setting(AddNumber(probe, "--phase", &o->phase_rad, "phase of coil 2 in rad, e.g. pi"));
  ac_setting(AddNumbers(probe, "--ic", &o->ic, "initial state theta rad,theta-dot rad/s"));
  ac_setting(AddWhole(probe, "--transient-periods", &o->settings.transient_periods,
                      "drive periods discarded before the window"));
  ac_setting(AddWhole(probe, "--sample-periods", &o->settings.sample_periods,
                      "strobe points in the window (> 10)"));
  ac_setting(AddWhole(probe, "--samples-per-period", &o->settings.samples_per_period,
                      "theta samples per period for the spectrum"));
  ac_setting(AddNumber(probe, "--tolerance", &o->settings.tolerance_rad,
                       "strobe points closer than this are one, rad"));
  ac_setting(AddWhole(probe, "--lyapunov-periods", &o->settings.lyapunov_periods,
                      "periods of the Lyapunov exponent, after the window"));
  ac_setting(
      AddNumber(probe, "--rtol", &o->settings.rtol, "relative tolerance (absolute: rtol*1e-2)"));
  probe
      ->add_flag("--orbit", o->settings.orbit,
                 "also find the periodic orbit (period 1-10, Newton shooting) nearest the "
                 "window's last strobe point")
      ->group(ac)
      ->needs(o->frequency_option);
  ac_setting(probe->add_option("--method", o->method, "integrator")
                 ->check(CLI::IsMember({"arkode-erk", "cvode-adams", "cvode-bdf"})));
  return {probe, [o] { return RunProbe(*o); }};
}

}  // namespace magpend::cli
