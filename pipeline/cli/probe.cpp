#include "pipeline/cli/probe.hpp"

#include <algorithm>
#include <cmath>
#include <memory>
#include <stdexcept>

#include "core/analysis/equilibria.hpp"
#include "core/analysis/lyapunov.hpp"
#include "core/analysis/periodic_orbit.hpp"
#include "core/analysis/spectrum.hpp"
#include "core/analysis/strobe.hpp"
#include "core/io/format.hpp"
#include "pipeline/cli/runner.hpp"

namespace magpend {
namespace {

// The request's parameters with σ resolved, and where σ came from ("fit", "given", "unused").
struct ResolvedParameters {
  PendulumParameters params;
  std::string sigma_source;
};

ResolvedParameters Resolve(const ProbeRequest& q) {
  ResolvedParameters r;
  r.params =
      ResolveCliParameters(q.model, q.overrides, q.alpha_rad, q.sigma_nm_per_a, &r.sigma_source);
  return r;
}

}  // namespace

PendulumParameters ResolveCliParameters(ModelKind model,
                                        const std::map<std::string, double>& overrides,
                                        std::optional<double> alpha_rad,
                                        std::optional<double> sigma_nm_per_a,
                                        std::string* sigma_source) {
  ExperimentSpec spec;
  spec.model = model;
  spec.parameters = PaperParameters();
  for (const auto& [key, value] : overrides) {
    bool found = false;
    for (const ParameterField& f : ParameterFields()) {
      if (key == f.key) {
        spec.parameters.*(f.member) = value;
        found = true;
      }
    }
    if (!found) {
      std::vector<std::string> keys;
      for (const ParameterField& f : ParameterFields()) keys.push_back(f.key);
      const std::string hint = DidYouMean(key, keys);
      std::string message = "unknown parameter '";
      message.append(key).append("'");
      if (!hint.empty()) message.append(" (did you mean '").append(hint).append("'?)");
      throw std::invalid_argument(message);
    }
  }
  if (alpha_rad) spec.parameters.alpha_rad = *alpha_rad;
  if (sigma_nm_per_a) spec.parameters.sigma_nm_per_a = *sigma_nm_per_a;
  spec.sigma_from_fit = !spec.parameters.HasSigma();
  std::string why;
  if (!spec.parameters.IsValid(&why)) throw std::invalid_argument(why);
  PendulumParameters out;
  nlohmann::json stage;
  if (!ResolveSigma(spec, &out, &stage, &why)) throw std::runtime_error(why);
  if (sigma_source)
    *sigma_source = !ModelNeedsSigma(model) ? "unused" : (stage.is_null() ? "given" : "fit");
  return out;
}

namespace {

void AddCommon(const ProbeRequest& q, const ResolvedParameters& r, nlohmann::json* j) {
  (*j)["model"] = ModelName(q.model);
  (*j)["alpha_rad"] = r.params.alpha_rad;
  (*j)["sigma_nm_per_a"] =
      r.params.HasSigma() ? nlohmann::json(r.params.sigma_nm_per_a) : nlohmann::json(nullptr);
  (*j)["sigma_source"] = r.sigma_source;
}

nlohmann::json ProbeConstant(const ProbeRequest& q) {
  const ResolvedParameters r = Resolve(q);
  const Pendulum p(q.model, r.params, std::make_shared<ConstantDrive>(q.currents));
  const EquilibriaResult e = FindEquilibria(p, q.currents, EquilibriaOptions{});
  if (!e.ok) throw std::runtime_error(e.message);
  nlohmann::json j = EquilibriaToJson(e);
  AddCommon(q, r, &j);
  j["currents_a"] = {q.currents.i1_a, q.currents.i2_a};
  j["stable_count"] = e.StableCount();
  return j;
}

void CheckAc(const AcDrive& d, const AcSettings& s) {
  const auto fail = [](const std::string& what) { throw std::invalid_argument(what); };
  // The bounds of a spec's drive (pipeline/spec/spec.cpp): currents within ±10 A, frequencies in
  // (0, 1000] Hz; beyond them the model is far outside what the rig (or any coil) can do and the
  // integrator fails on the stiffness instead.
  for (const double a : {d.amplitude_1_a, d.amplitude_2_a})
    if (!(std::abs(a) <= 10.0))
      fail("amplitude = " + FormatNumber(a) + " A violates -10 <= amplitude <= 10 (A)");
  if (!(d.frequency_hz > 0 && d.frequency_hz <= 1e3))
    fail("frequency = " + FormatNumber(d.frequency_hz) + " Hz violates 0 < frequency <= 1000");
  if (!std::isfinite(d.phase_rad)) fail("phase must be finite");
  if (!std::isfinite(d.initial_state[0]) || !std::isfinite(d.initial_state[1]))
    fail("initial state must be finite");
  if (s.transient_periods < 0)
    fail("transient-periods = " + std::to_string(s.transient_periods) + " must be >= 0");
  if (s.sample_periods <= 10)
    fail("sample-periods = " + std::to_string(s.sample_periods) +
         " must exceed 10 (the longest period named)");
  if (s.samples_per_period < 2)
    fail("samples-per-period = " + std::to_string(s.samples_per_period) + " must be >= 2");
  if (!(s.tolerance_rad > 0 && std::isfinite(s.tolerance_rad)))
    fail("tolerance = " + FormatNumber(s.tolerance_rad) + " rad must be finite and > 0");
  // The exponent's convergence measure compares the run with its first half: two periods at least.
  if (s.lyapunov_periods < 2)
    fail("lyapunov-periods = " + std::to_string(s.lyapunov_periods) + " must be >= 2");
  // Below 1e-13 (a few hundred ulps) SUNDIALS cannot meet the tolerance in double precision.
  if (!(s.rtol >= 1e-13 && s.rtol <= 1e-2))
    fail("rtol = " + FormatNumber(s.rtol) +
         " violates 1e-13 <= rtol <= 1e-2 (below 1e-13 double precision cannot deliver it)");
}

// The orbit of the window: close returns of its strobe points shot at their periods, the orbit
// with a strobe point nearest the window's last one.
nlohmann::json ProbeOrbit(const Pendulum& p, double period_s, const StrobeResult& st,
                          const IntegratorOptions& solver) {
  std::vector<std::vector<double>> seq;
  for (const auto& y : st.strobe) seq.push_back({y[0], y[1]});
  ShootingOptions sh;
  sh.solver.method = solver.method;
  sh.solver.rtol = std::min(solver.rtol, 1e-10);
  sh.solver.atol = std::min(solver.atol, 1e-12);
  sh.samples_per_period = 2;
  const std::vector<OrbitGuess> guesses =
      CloseReturns(seq, std::min(kMaxOrbitPeriod, int(seq.size()) - 1), 0.5, 20);
  const std::vector<PeriodicOrbit> found = OrbitsFromGuesses(p, period_s, 0.0, guesses, sh);
  const NearestOrbit near = OrbitNearest(found, seq.back());
  const PeriodicOrbit* best = near.orbit;
  nlohmann::json orbit = {
      {"found", best != nullptr}, {"guesses", guesses.size()}, {"orbits", found.size()}};
  if (best) {
    orbit["period"] = best->period;
    orbit["stable"] = best->stable;
    orbit["residual"] = best->residual;
    orbit["distance"] = near.distance;
    orbit["multipliers"] = nlohmann::json::array();
    for (const auto& m : best->multipliers) orbit["multipliers"].push_back({m.real(), m.imag()});
    orbit["strobe"] = nlohmann::json::array();
    for (const auto& x : best->strobe) orbit["strobe"].push_back({x[0], x[1]});
  }
  return orbit;
}

nlohmann::json AcSettingsJson(const AcSettings& s, const StrobeOptions& so,
                              const SpectrumResult& sp, double period_s,
                              const IntegratorOptions& solver) {
  return {{"transient_periods", s.transient_periods},
          {"sample_periods", s.sample_periods},
          {"samples_per_period", s.samples_per_period},
          {"tolerance_rad", s.tolerance_rad},
          {"velocity_scale_s", so.velocity_scale_s},
          {"still_threshold_rad", so.still_threshold_rad},
          {"max_period", so.max_period},
          {"lyapunov_periods", s.lyapunov_periods},
          {"lyapunov_renormalization_s", period_s},
          {"spectrum_window", sp.window},
          {"method", MethodName(s.method)},
          {"rtol", solver.rtol},
          {"atol", solver.atol}};
}

nlohmann::json ProbeAc(const ProbeRequest& q) {
  const AcDrive& d = *q.ac;
  const AcSettings& s = q.ac_settings;
  CheckAc(d, s);
  const ResolvedParameters r = Resolve(q);
  const auto drive =
      std::make_shared<SineDrive>(d.amplitude_1_a, d.amplitude_2_a, d.frequency_hz, d.phase_rad);
  const Pendulum p(q.model, r.params, drive);
  const double period_s = 1.0 / d.frequency_hz;

  IntegratorOptions solver;
  solver.method = s.method;
  solver.rtol = s.rtol;
  solver.atol = s.rtol * 1e-2;

  StrobeOptions so;
  so.transient_periods = s.transient_periods;
  so.sample_periods = s.sample_periods;
  so.samples_per_period = s.samples_per_period;
  so.tolerance_rad = s.tolerance_rad;
  so.solver = solver;
  std::string why;
  if (!so.IsValid(&why)) throw std::invalid_argument(why);
  const StrobeResult st = Stroboscope(p, period_s, 0.0, d.initial_state, so);
  if (!st.ok) throw std::runtime_error("stroboscope: " + st.message);

  const SpectrumResult sp = SpectrumOfWindow(st, period_s, s.samples_per_period, SpectrumOptions{});
  if (!sp.ok) throw std::runtime_error("spectrum: " + sp.message);

  const LyapunovResult ly = LyapunovAfterStrobe(p, st, period_s, s.lyapunov_periods, solver);
  if (!ly.ok) throw std::runtime_error("lyapunov exponent: " + ly.message);

  nlohmann::json j;
  AddCommon(q, r, &j);
  if (s.orbit) j["orbit"] = ProbeOrbit(p, period_s, st, solver);
  j["drive"] = {{"kind", "sine"},
                {"amplitudes_a", {d.amplitude_1_a, d.amplitude_2_a}},
                {"frequency_hz", d.frequency_hz},
                {"period_s", period_s},
                {"phase_rad", d.phase_rad}};
  j["initial_state"] = {d.initial_state[0], d.initial_state[1]};
  j["period"] = st.period_code;
  j["period_name"] = PeriodCodeName(st.period_code);
  j["closure_rad"] = st.closure_rad;
  j["strobe"] = nlohmann::json::array();
  for (const auto& y : st.strobe) j["strobe"].push_back({y[0], y[1]});
  j["amplitude_rad"] = st.amplitude_rad;
  j["amplitude_from_events"] = st.amplitude_from_events;
  j["extrema"] = {{"maxima", st.maxima_rad.size()}, {"minima", st.minima_rad.size()}};
  j["lyapunov_per_s"] = ly.exponent_per_s;
  j["lyapunov_convergence_per_s"] = ly.convergence_per_s;
  j["lyapunov_per_period"] = ly.exponent_per_s * period_s;
  j["spectrum_resolution_hz"] = sp.resolution_hz;
  j["spectrum_peaks_hz"] = nlohmann::json::array();
  j["spectrum_peaks"] = nlohmann::json::array();
  for (const SpectralPeak& pk : sp.peaks) {
    j["spectrum_peaks_hz"].push_back(pk.frequency_hz);
    j["spectrum_peaks"].push_back({{"frequency_hz", pk.frequency_hz},
                                   {"amplitude_rad", pk.amplitude_rad},
                                   {"label", pk.label}});
  }
  j["window_end_state"] = {st.final_state[0], st.final_state[1]};
  j["t_window_end_s"] = st.t_final_s;
  j["solver_steps"] = st.stats.steps;
  j["settings"] = AcSettingsJson(s, so, sp, period_s, solver);
  return j;
}

// A number of the probe's JSON as %.<significant>g (Num) and %+.<significant>g (Signed) print it.
std::string Num(const nlohmann::json& v, int significant = 6) {
  return FormatNumber(v.get<double>(), significant);
}
std::string Signed(const nlohmann::json& v, int significant) {
  return FormatNumber(v.get<double>(), significant, Sign::kAlways);
}
// ... and as %+.<decimals>f.
std::string SignedFixed(const nlohmann::json& v, int decimals) {
  return FormatFixed(v.get<double>(), decimals, Sign::kAlways);
}

std::string FormatConstant(const nlohmann::json& j) {
  std::string out = "model " + j["model"].get<std::string>() + ", alpha = " + Num(j["alpha_rad"]) +
                    " rad, I1 = " + Num(j["currents_a"][0]) +
                    " A, I2 = " + Num(j["currents_a"][1]) + " A\n";
  out += "  theta_rad      stable  type             eigenvalues (1/s)\n";
  for (const auto& e : j["equilibria"]) {
    const auto& ev = e["eigenvalues"];
    out += "  " + SignedFixed(e["theta_rad"], 9) + "  " +
           PadRight(e["stable"].get<bool>() ? "yes" : "no", 6) + "  " +
           PadRight(e["type"].get<std::string>(), 15) + "  " + Signed(ev[0][0], 4) +
           Signed(ev[0][1], 4) + "i, " + Signed(ev[1][0], 4) + Signed(ev[1][1], 4) + "i  " +
           e["label"].get<std::string>() + "\n";
  }
  return out;
}

std::string FormatAc(const nlohmann::json& j) {
  const auto& d = j["drive"];
  const auto& s = j["settings"];
  std::string out = "model " + j["model"].get<std::string>() + ", alpha = " + Num(j["alpha_rad"]) +
                    " rad, Im1 = " + Num(d["amplitudes_a"][0]) +
                    " A, Im2 = " + Num(d["amplitudes_a"][1]) + " A, f = " + Num(d["frequency_hz"]) +
                    " Hz, phi = " + Num(d["phase_rad"]) + " rad, IC (" +
                    Num(j["initial_state"][0]) + ", " + Num(j["initial_state"][1]) + ")\n";
  const int code = j["period"].get<int>();
  out += "  class      " + j["period_name"].get<std::string>() + " (code " + std::to_string(code) +
         "; closure " + Num(j["closure_rad"], 3) + " rad, tolerance " + Num(s["tolerance_rad"]) +
         " rad)\n";
  out += "  amplitude  " + Num(j["amplitude_rad"]) + " rad (half peak-to-peak, " +
         (j["amplitude_from_events"].get<bool>() ? "from theta-dot = 0 events"
                                                 : "from the strobe points") +
         ")\n";
  out += "  lyapunov   " + Signed(j["lyapunov_per_s"], 4) + " 1/s (convergence " +
         Num(j["lyapunov_convergence_per_s"], 2) + " 1/s, " +
         std::to_string(s["lyapunov_periods"].get<int>()) + " periods)\n";
  out += "  spectrum  ";
  if (code == kPeriodStill)
    out += " - (no oscillation: the peaks are at round-off level)";
  else if (j["spectrum_peaks"].empty())
    out += " no peaks";
  for (const auto& p : code == kPeriodStill ? nlohmann::json::array() : j["spectrum_peaks"]) {
    const std::string label = p["label"].get<std::string>();
    out += " " + Num(p["frequency_hz"], 4) + " Hz (" + (label.empty() ? "?" : label) + ") " +
           Num(p["amplitude_rad"], 3) + " rad;";
  }
  if (out.back() == ';') out.pop_back();
  out += "\n";
  // The distinct strobe points of a periodic response (its first n), else the count.
  const auto& strobe = j["strobe"];
  const std::size_t shown =
      code >= 1 && code <= 10 ? std::min<std::size_t>(code, strobe.size()) : 0;
  out += "  strobe     " + std::to_string(strobe.size()) + " points over " +
         std::to_string(s["sample_periods"].get<int>()) + " periods after " +
         std::to_string(s["transient_periods"].get<int>()) + " transient" +
         (shown > 0 ? "; distinct (theta rad, theta-dot rad/s):" : "") + "\n";
  for (std::size_t k = 0; k < shown; ++k)
    out += "             (" + SignedFixed(strobe[k][0], 6) + ", " + SignedFixed(strobe[k][1], 6) +
           ")\n";
  if (j.contains("orbit")) {
    const auto& o = j["orbit"];
    if (!o["found"].get<bool>()) {
      out += "  orbit      none converged from " + std::to_string(o["guesses"].get<int>()) +
             " close returns of the window\n";
    } else {
      const int n = o["period"].get<int>();
      std::string mu;
      for (const auto& m : o["multipliers"])
        mu += (mu.empty() ? "" : ", ") + Num(m[0], 4) + (m[1].get<double>() < 0 ? " - " : " + ") +
              Num(std::abs(m[1].get<double>()), 4) + "i";
      out += "  orbit      period " + std::to_string(n) + ", " +
             (o["stable"].get<bool>() ? "stable" : "unstable") + ", multipliers " + mu +
             "; residual " + Num(o["residual"], 2) + ", " + Num(o["distance"], 2) +
             " from the last strobe point; strobe:\n";
      for (const auto& x : o["strobe"])
        out += "             (" + SignedFixed(x[0], 6) + ", " + SignedFixed(x[1], 6) + ")\n";
    }
  }
  out += "  solver     " + s["method"].get<std::string>() + ", rtol " + Num(s["rtol"]) +
         "; sigma " + (j["sigma_nm_per_a"].is_null() ? "-" : Num(j["sigma_nm_per_a"])) +
         " N m/A (" + j["sigma_source"].get<std::string>() + ")\n";
  return out;
}

}  // namespace

nlohmann::json Probe(const ProbeRequest& q) { return q.ac ? ProbeAc(q) : ProbeConstant(q); }

std::string FormatProbe(const nlohmann::json& j) {
  return j.contains("period") ? FormatAc(j) : FormatConstant(j);
}

}  // namespace magpend
