// forced.cpp: the analyses of sinusoidally driven runs, as result summaries, claims and tables.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <numbers>
#include <numeric>

#include "analysis/bifurcation.hpp"
#include "analysis/claims.hpp"
#include "analysis/differentiate.hpp"
#include "analysis/harmonic_balance.hpp"
#include "analysis/lyapunov.hpp"
#include "analysis/spectrum.hpp"
#include "analysis/strobe.hpp"
#include "cli/analysis_output.hpp"
#include "io/encoder_log.hpp"
#include "rig/virtual_rig.hpp"

namespace magpend {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
// |λ| below this (s⁻¹) is "zero" when the exponent is compared with the period code: periodic
// responses must have λ < +kLyapunovZero, responses of code 11 λ > −kLyapunovZero. Periodic orbits
// of the pendulum contract at about −(β+χMs)/(2J) ≈ −2 s⁻¹, far below.
constexpr double kLyapunovZero = 0.02;

bool LyapunovAgreesWithPeriod(int code, double lambda) {
  if (std::isnan(lambda) || code < 0) return true;  // nothing to compare
  return code <= 10 ? lambda < kLyapunovZero : lambda > -kLyapunovZero;
}

const SineDrive& Sine(const Pendulum& p) { return dynamic_cast<const SineDrive&>(p.drive()); }

// Descriptor of a strobe cloud for telling attractors apart.
struct Cloud {
  int code;
  double mean_theta, mean_v, sd_theta, sd_v;
  std::vector<std::array<double, 2>> points;
};

Cloud Describe(const StrobeResult& st) {
  Cloud c{st.period_code, 0, 0, 0, 0, st.strobe};
  const double n = std::max<std::size_t>(1, st.strobe.size());
  for (const auto& q : st.strobe) c.mean_theta += q[0] / n, c.mean_v += q[1] / n;
  for (const auto& q : st.strobe)
    c.sd_theta += (q[0] - c.mean_theta) * (q[0] - c.mean_theta) / n,
        c.sd_v += (q[1] - c.mean_v) * (q[1] - c.mean_v) / n;
  c.sd_theta = std::sqrt(c.sd_theta), c.sd_v = std::sqrt(c.sd_v);
  return c;
}

// Same attractor: periodic responses of one code whose strobe points coincide (each point of one
// within 10 tolerances of a point of the other); code-11 responses whose strobe clouds have means
// within a quarter of their spread and spreads within 25 %.
bool SameAttractor(const Cloud& a, const Cloud& b, const StrobeOptions& o) {
  if (a.code != b.code) return false;
  auto d = [&](const std::array<double, 2>& p, const std::array<double, 2>& q) {
    return std::hypot(p[0] - q[0], o.velocity_scale_s * (p[1] - q[1]));
  };
  if (a.code >= 0 && a.code <= 10) {
    for (const auto& p : a.points) {
      double best = INFINITY;
      for (const auto& q : b.points) best = std::min(best, d(p, q));
      if (best > 10 * o.tolerance_rad) return false;
    }
    return true;
  }
  const double st = 0.5 * (a.sd_theta + b.sd_theta), sv = 0.5 * (a.sd_v + b.sd_v);
  return std::abs(a.mean_theta - b.mean_theta) <= 0.25 * st &&
         std::abs(a.mean_v - b.mean_v) <= 0.25 * sv &&
         std::abs(a.sd_theta - b.sd_theta) <= 0.25 * st && std::abs(a.sd_v - b.sd_v) <= 0.25 * sv;
}

// The tables of a forced response (one schema for simulated runs and logs alike), the spectra's
// rows, and the grouping of responses into attractors.
struct ResponseTables {
  Table portrait{"portrait", {"ic", "t_s", "theta_rad", "velocity_rad_per_s"}, {}};
  Table strobe{"strobe", {"ic", "k", "t_s", "theta_rad", "velocity_rad_per_s"}, {}};
  Table spectrum{"spectrum", {"ic", "frequency_hz", "amplitude_rad"}, {}};
  Table peaks{"peaks", {"ic", "frequency_hz", "amplitude_rad", "numerator", "denominator"}, {}};
  Table responses{"responses",
                  {"ic", "theta0_rad", "velocity0_rad_per_s", "period_code", "amplitude_rad",
                   "lyapunov_per_s", "attractor"},
                  {}};
  std::vector<Cloud> clouds;
  std::vector<int> attractor;

  // The spectrum's bins and peaks for initial state ic; returns the peaks as JSON.
  nlohmann::json AddSpectrum(double ic, const SpectrumResult& sp) {
    for (std::size_t j = 0; j < sp.frequency_hz.size(); ++j)
      spectrum.AddRow({ic, sp.frequency_hz[j], sp.amplitude[j]});
    nlohmann::json pk = nlohmann::json::array();
    for (const auto& q : sp.peaks) {
      peaks.AddRow({ic, q.frequency_hz, q.amplitude_rad, static_cast<double>(q.numerator),
                    static_cast<double>(q.denominator)});
      pk.push_back({{"frequency_hz", q.frequency_hz},
                    {"amplitude_rad", q.amplitude_rad},
                    {"label", q.label}});
    }
    return pk;
  }
  // The attractor of a response: that of an earlier one it matches (when `group`), else a new one.
  int AddAttractor(const StrobeResult& st, const StrobeOptions& so, bool group = true) {
    const Cloud c = Describe(st);
    int id = -1;
    for (std::size_t j = 0; group && j < clouds.size() && id < 0; ++j)
      if (SameAttractor(c, clouds[j], so)) id = attractor[j];
    if (id < 0) id = clouds.empty() ? 0 : *std::max_element(attractor.begin(), attractor.end()) + 1;
    clouds.push_back(c);
    attractor.push_back(id);
    return id;
  }
  [[nodiscard]] int Distinct() const {
    return attractor.empty() ? 0 : *std::max_element(attractor.begin(), attractor.end()) + 1;
  }
  void MoveInto(AnalysisOutput* out) {
    out->tables = {std::move(portrait), std::move(strobe), std::move(spectrum), std::move(peaks),
                   std::move(responses)};
  }
};

}  // namespace

AnalysisOutput RunForcedResponse(const ForcedResponseAnalysis& a, const Pendulum& p,
                                 const ExperimentSpec& s) {
  AnalysisOutput out;
  const double f = Sine(p).frequency_hz(), T = 1.0 / f;
  StrobeOptions so = a.strobe;
  so.solver = s.solver;
  ResponseTables tables;
  nlohmann::json list = nlohmann::json::array();
  std::vector<double> lambdas;
  std::vector<SpectrumResult> spectra;
  for (std::size_t k = 0; k < a.initial_states.size(); ++k) {
    const StrobeResult st = Stroboscope(p, T, 0.0, a.initial_states[k], so);
    if (!st.ok) {
      out.ok = false;
      out.message = "initial state " + std::to_string(k) + ": " + st.message;
      return out;
    }
    const double ic = static_cast<double>(k);
    for (std::size_t j = 0; j < st.times_s.size(); ++j)
      tables.portrait.AddRow({ic, st.times_s[j], st.states[j][0], st.states[j][1]});
    for (std::size_t j = 0; j < st.strobe.size(); ++j)
      tables.strobe.AddRow(
          {ic, static_cast<double>(j), st.strobe_times_s[j], st.strobe[j][0], st.strobe[j][1]});
    SpectrumResult sp = SpectrumOfWindow(st, T, so.samples_per_period, a.spectrum);
    if (!sp.ok) {
      out.ok = false;
      out.message = "spectrum: " + sp.message;
      return out;
    }
    const nlohmann::json pk = tables.AddSpectrum(ic, sp);
    double lambda = kNaN, convergence = kNaN;
    if (a.lyapunov) {
      const LyapunovResult ly = LyapunovAfterStrobe(p, st, T, a.lyapunov_periods, s.solver);
      if (!ly.ok) {
        out.ok = false;
        out.message = "Lyapunov exponent: " + ly.message;
        return out;
      }
      lambda = ly.exponent_per_s;
      convergence = ly.convergence_per_s;
    }
    const int id = tables.AddAttractor(st, so);
    lambdas.push_back(lambda);
    tables.responses.AddRow({ic, a.initial_states[k][0], a.initial_states[k][1],
                             static_cast<double>(st.period_code), st.amplitude_rad, lambda,
                             static_cast<double>(id)});
    nlohmann::json strobe_json = nlohmann::json::array();
    for (std::size_t j = 0; j < std::min<std::size_t>(st.strobe.size(), 12); ++j)
      strobe_json.push_back({st.strobe[j][0], st.strobe[j][1]});
    list.push_back(
        {{"initial_state", {a.initial_states[k][0], a.initial_states[k][1]}},
         {"period_code", st.period_code},
         {"period", PeriodCodeName(st.period_code)},
         {"closure_rad", st.closure_rad},
         {"amplitude_rad", st.amplitude_rad},
         {"lyapunov_per_s", std::isnan(lambda) ? nlohmann::json(nullptr) : nlohmann::json(lambda)},
         {"lyapunov_convergence_per_s",
          std::isnan(convergence) ? nlohmann::json(nullptr) : nlohmann::json(convergence)},
         {"lyapunov_agrees_with_period", LyapunovAgreesWithPeriod(st.period_code, lambda)},
         {"attractor", std::string(1, static_cast<char>('A' + std::min(id, 25)))},
         {"strobe_first", strobe_json},
         {"spectrum_peaks", pk},
         {"spectrum_resolution_hz", sp.resolution_hz}});
    spectra.push_back(std::move(sp));
  }
  const int distinct = tables.Distinct();
  out.summary = {{"frequency_hz", f},
                 {"drive_period_s", T},
                 {"responses", list},
                 {"distinct_attractors", distinct},
                 {"method",
                  {{"transient_periods", so.transient_periods},
                   {"sample_periods", so.sample_periods},
                   {"samples_per_period", so.samples_per_period},
                   {"tolerance_rad", so.tolerance_rad},
                   {"still_threshold_rad", so.still_threshold_rad},
                   {"spectrum_window", a.spectrum.window},
                   {"lyapunov_periods", a.lyapunov ? a.lyapunov_periods : 0},
                   {"lyapunov_convention",
                    "largest exponent of the flow of the non-autonomous system "
                    "in its 2-D state space (time is not a state), 1/s"},
                   {"attractors_told_apart_by",
                    "strobe points (periodic) or strobe-cloud mean and "
                    "spread (period > 10 or chaotic)"}}}};
  if (!a.expected_peaks.empty()) {
    // Claim 10: the paper's named components are the largest peaks of the first response.
    Claim c;
    c.number = 10;
    c.statement = "the spectrum's dominant components are those the paper names";
    std::vector<SpectralPeak> byamp = spectra.front().peaks;
    std::sort(byamp.begin(), byamp.end(),
              [](auto& x, auto& y) { return x.amplitude_rad > y.amplitude_rad; });
    std::vector<std::string> top, all;
    for (std::size_t j = 0; j < byamp.size(); ++j) {
      all.push_back(byamp[j].label);
      if (j < a.expected_peaks.size()) top.push_back(byamp[j].label);
    }
    auto contains = [](const std::vector<std::string>& v, const std::string& x) {
      return std::find(v.begin(), v.end(), x) != v.end();
    };
    int in_top = 0, anywhere = 0;
    for (const auto& e : a.expected_peaks) in_top += contains(top, e), anywhere += contains(all, e);
    const int n = static_cast<int>(a.expected_peaks.size());
    c.verdict = in_top == n ? "holds" : anywhere > 0 ? "partly" : "does not hold";
    c.evidence = {{"expected", a.expected_peaks},
                  {"largest_peaks", top},
                  {"all_peaks_by_amplitude", all},
                  {"period", PeriodCodeName(tables.clouds.front().code)}};
    out.claims.push_back(c.ToJson());
  }
  if (a.expected_chaotic_attractors > 0) {
    Claim c;
    c.number = 9;
    c.statement = "coexisting chaotic attractors from the paper's initial states";
    int chaotic = 0;
    std::vector<bool> counted(distinct, false);
    for (std::size_t k = 0; k < tables.clouds.size(); ++k)
      if (tables.clouds[k].code == 11 && lambdas[k] > kLyapunovZero &&
          !counted[tables.attractor[k]])
        counted[tables.attractor[k]] = true, ++chaotic;
    c.verdict = distinct == a.expected_chaotic_attractors && chaotic == distinct ? "holds"
                : (chaotic > 0 || distinct > 1)                                  ? "partly"
                                                                                 : "does not hold";
    c.evidence = {{"expected", a.expected_chaotic_attractors},
                  {"distinct_attractors", distinct},
                  {"chaotic_distinct_attractors", chaotic},
                  {"lyapunov_zero_per_s", kLyapunovZero}};
    out.claims.push_back(c.ToJson());
  }
  tables.MoveInto(&out);
  return out;
}

namespace {

// y at tq by linear interpolation of samples (t increasing); *at is a cursor for increasing tq.
double Interpolate(const std::vector<double>& t, const std::vector<double>& y, double tq,
                   std::size_t* at) {
  while (*at + 2 < t.size() && t[*at + 1] < tq) ++*at;
  const std::size_t k = *at;
  const double u = (tq - t[k]) / (t[k + 1] - t[k]);
  return y[k] + std::clamp(u, 0.0, 1.0) * (y[k + 1] - y[k]);
}

}  // namespace

namespace {

// Logs analysed as a measurement (LogResponseOptions): one response per log, with the tables of
// a forced response. initial_states[k] labels log k. `source` says where the logs come from.
AnalysisOutput AnalyseLogResponses(const std::vector<EncoderLog>& logs,
                                   const std::vector<std::array<double, 2>>& initial_states,
                                   const LogResponseOptions& o, const ExperimentSpec& s,
                                   const std::string& source) {
  AnalysisOutput out;
  const bool sine = s.drive.kind == DriveSpec::Kind::kSine;
  const double f = sine ? s.drive.frequency_hz : 0.0, T = sine ? 1.0 / f : 0.0;
  StrobeOptions so;
  so.tolerance_rad = o.tolerance_rad;
  // Quantisation is 1.57e-3 rad a count: "still" means within a few counts.
  so.still_threshold_rad = 5e-3;
  ResponseTables tables;
  nlohmann::json runs = nlohmann::json::array();
  for (std::size_t k = 0; k < logs.size(); ++k) {
    const EncoderLog& log = logs[k];
    if (sine && log.drive == "sine" &&
        std::abs(log.drive_frequency_hz - f) > 1e-9 * std::max(1.0, f)) {
      out.ok = false;
      out.message = log.source.string() + ": the log's drive is " +
                    std::to_string(log.drive_frequency_hz) + " Hz, the spec's " +
                    std::to_string(f) + " Hz";
      return out;
    }
    // θ at the centre of each count, θ̇ by Savitzky–Golay.
    const double q = 2 * std::numbers::pi / log.counts_per_rev;
    std::vector<double> theta(log.counts.size());
    for (std::size_t j = 0; j < theta.size(); ++j) theta[j] = (log.counts[j] + 0.5) * q;
    if (static_cast<int>(theta.size()) < 2 * o.velocity_half_window + 2 ||
        !(log.t_s.back() > o.transient_s + T)) {
      out.ok = false;
      out.message = log.source.string() + ": too short for the window from transient_s = " +
                    std::to_string(o.transient_s) + " s";
      return out;
    }
    const std::vector<double> v =
        SavitzkyGolayDerivative(theta, 1.0 / log.sample_rate_hz, o.velocity_half_window, 3);
    const double ic = static_cast<double>(k);
    const double t0 = o.transient_s;
    std::size_t cursor = 0, cursor_v = 0;
    StrobeResult st;  // what Stroboscope would report, from the log
    std::vector<double> uniform;
    double lo = INFINITY, hi = -INFINITY;
    nlohmann::json pk = nlohmann::json::array();
    if (sine) {
      const int periods = static_cast<int>(std::floor((log.t_s.back() - t0) / T + 1e-9));
      const int per = o.samples_per_period;
      for (int i = 0; i <= periods * per; ++i) {
        const double t = t0 + i * T / per;
        const double th = Interpolate(log.t_s, theta, t, &cursor);
        const double om = Interpolate(log.t_s, v, t, &cursor_v);
        if (i < periods * per) uniform.push_back(th);
        tables.portrait.AddRow({ic, t, th, om});
        lo = std::min(lo, th), hi = std::max(hi, th);
        if (i % per == 0) {
          tables.strobe.AddRow({ic, static_cast<double>(i / per), t, th, om});
          st.strobe.push_back({th, om});
          st.strobe_times_s.push_back(t);
        }
      }
      st.amplitude_rad = 0.5 * (hi - lo);
      st.period_code = ClassifyStrobe(st.strobe, st.amplitude_rad, so, &st.closure_rad);
      const SpectrumResult sp = AmplitudeSpectrum(uniform, T / per, f, o.spectrum);
      if (!sp.ok) {
        out.ok = false;
        out.message = "spectrum of log " + std::to_string(k) + ": " + sp.message;
        return out;
      }
      pk = tables.AddSpectrum(ic, sp);
    } else {
      // Free decays and ramps: the record at 200 Hz, no strobe.
      for (double t = t0; t <= log.t_s.back(); t += 5e-3) {
        const double th = Interpolate(log.t_s, theta, t, &cursor);
        tables.portrait.AddRow({ic, t, th, Interpolate(log.t_s, v, t, &cursor_v)});
        lo = std::min(lo, th), hi = std::max(hi, th);
      }
      st.amplitude_rad = 0.5 * (hi - lo);
      st.period_code = -1;
    }
    const int id = tables.AddAttractor(st, so, sine);
    const std::array<double, 2> y0 =
        k < initial_states.size() ? initial_states[k] : std::array<double, 2>{theta[0], v[0]};
    tables.responses.AddRow({ic, y0[0], y0[1], static_cast<double>(st.period_code),
                             st.amplitude_rad, kNaN, static_cast<double>(id)});
    runs.push_back({{"initial_state", {y0[0], y0[1]}},
                    {"log", log.source.string()},
                    {"samples", log.t_s.size()},
                    {"period_code", st.period_code},
                    {"period", sine ? PeriodCodeName(st.period_code) : "not driven"},
                    {"amplitude_rad", st.amplitude_rad},
                    {"attractor", std::string(1, static_cast<char>('A' + std::min(id, 25)))},
                    {"spectrum_peaks", pk},
                    {"notes", log.notes}});
  }
  const int distinct = tables.Distinct();
  out.summary = {
      {"source", source},
      {"frequency_hz", f},
      {"drive_period_s", T},
      {"drive", sine ? "sine" : "none"},
      {"responses", runs},
      {"distinct_attractors", sine ? distinct : 0},
      {"method",
       {{"transient_s", o.transient_s},
        {"theta", "(counts + 1/2) 2 pi / counts_per_rev"},
        {"velocity", "Savitzky-Golay derivative, order 3, " +
                         std::to_string(2 * o.velocity_half_window + 1) + " samples"},
        {"samples_per_period", o.samples_per_period},
        {"tolerance_rad", so.tolerance_rad},
        {"still_threshold_rad", so.still_threshold_rad},
        {"velocity_scale_s", so.velocity_scale_s},
        {"attractors_told_apart_by",
         "strobe points (periodic) or strobe-cloud mean and spread (period > 10 or chaotic)"}}}};
  tables.MoveInto(&out);
  return out;
}

}  // namespace

AnalysisOutput RunRig(const RigAnalysis& a, const Pendulum& p, const ExperimentSpec& s) {
  const bool sine = s.drive.kind == DriveSpec::Kind::kSine;
  RigBuild b;
  b.pendulum = p.parameters();
  b.bearing_friction_scale = a.bearing_friction_scale;
  std::vector<EncoderLog> logs;
  std::vector<std::pair<std::string, std::string>> files;
  nlohmann::json truths = nlohmann::json::array();
  for (std::size_t k = 0; k < a.initial_states.size(); ++k) {
    RigRun r;
    r.drive = sine ? "sine" : (a.ramp ? "ramp" : "none");
    r.frequency_hz = sine ? s.drive.frequency_hz : 1.0;
    r.amplitude_1_a = s.drive.amplitude_1_a;
    r.amplitude_2_a = s.drive.amplitude_2_a;
    r.phase_rad = s.drive.phase_rad;
    r.ramp_from_a = a.ramp_from_a;
    r.ramp_to_a = a.ramp_to_a;
    r.duration_s = a.duration_s;
    r.initial_state = a.initial_states[k];
    b.seed = a.seed + k;
    nlohmann::json truth;
    try {
      logs.push_back(SimulateRig(b, r, &truth));
    } catch (const std::exception& e) {
      AnalysisOutput failed;
      failed.ok = false;
      failed.message = "rig run " + std::to_string(k) + ": " + e.what();
      return failed;
    }
    EncoderLog& log = logs.back();
    log.metadata["experiment"] = s.id;
    log.metadata["run"] = std::to_string(k);
    const std::string stem = "logs/run_" + std::to_string(k);
    log.source = stem + ".csv";
    files.emplace_back(stem + ".csv", FormatEncoderLog(log));
    if (a.write_lvm) files.emplace_back(stem + ".lvm", FormatLvm(log));
    truth["log"] = stem + ".csv";
    truths.push_back(truth);
  }
  files.emplace_back("logs/truth.json", nlohmann::json({{"runs", truths}}).dump(2) + "\n");
  AnalysisOutput out = AnalyseLogResponses(logs, a.initial_states, a.response, s,
                                           "virtual rig (simulated; NOTES §6), not a measurement");
  out.files = std::move(files);
  out.summary["drive"] = sine ? "sine" : (a.ramp ? "ramp" : "none");
  out.summary["ramp"] = a.ramp ? nlohmann::json({{"from_a", a.ramp_from_a}, {"to_a", a.ramp_to_a}})
                               : nlohmann::json(nullptr);
  out.summary["truth"] = "logs/truth.json";
  out.summary["method"]["duration_s"] = a.duration_s;
  out.summary["method"]["bearing_friction_scale"] = a.bearing_friction_scale;
  for (std::size_t k = 0; k < out.summary["responses"].size(); ++k) {
    out.summary["responses"][k]["seed"] = a.seed + k;
    out.summary["responses"][k]["lvm"] =
        a.write_lvm ? nlohmann::json("logs/run_" + std::to_string(k) + ".lvm") : nullptr;
  }
  return out;
}

AnalysisOutput RunLogs(const LogsAnalysis& a, const ExperimentSpec& s,
                       const std::filesystem::path& out_root) {
  std::vector<EncoderLog> logs;
  std::vector<nlohmann::json> truths;
  nlohmann::json sources;
  std::string why;
  if (!LoadLogSources(a.logs, out_root, &logs, &truths, &sources, &why)) {
    AnalysisOutput failed;
    failed.ok = false;
    failed.message = why;
    return failed;
  }
  AnalysisOutput out = AnalyseLogResponses(logs, {}, a.response, s, "logs");
  out.summary["logs"] = sources;
  return out;
}

AnalysisOutput RunBifurcation(const BifurcationAnalysis& a, const Pendulum& p,
                              const ExperimentSpec& s) {
  AnalysisOutput out;
  const auto start = std::chrono::steady_clock::now();
  const SineDrive& d = Sine(p);
  const double im1 = d.amplitude_1_a(), im2 = d.amplitude_2_a(), f0 = d.frequency_hz(),
               phase = d.phase_rad();
  const bool by_frequency = a.parameter == "frequency_hz";
  const ModelKind kind = p.kind();
  const PendulumParameters params = p.parameters();
  const SystemAt at = [&](double v) {
    const double f = by_frequency ? v : f0;
    auto drive =
        std::make_shared<SineDrive>(by_frequency ? im1 : v, by_frequency ? im2 : v, f, phase);
    return SweptSystem{std::make_shared<Pendulum>(kind, params, drive), 1.0 / f};
  };
  BifurcationOptions o = a.options;
  o.strobe.solver = s.solver;
  o.strobe.samples_per_period = 0;
  const BifurcationResult r = Bifurcation(at, o);
  if (!r.ok) {
    out.ok = false;
    out.message = r.message;
    return out;
  }
  const std::string column = by_frequency ? "frequency_hz" : "amplitude_a";
  Table maxima{"maxima", {"branch", column, "theta_max_rad"}, {}};
  Table points{
      "points", {"branch", column, "period_code", "amplitude_rad", "lyapunov_per_s", "ok"}, {}};
  nlohmann::json branches = nlohmann::json::array();
  const BifurcationBranch* fixed = nullptr;
  const BifurcationBranch* up = nullptr;
  int agree = 0, compared = 0;
  for (std::size_t b = 0; b < r.branches.size(); ++b) {
    const BifurcationBranch& br = r.branches[b];
    const double code = br.mode == "fixed" ? 0 : br.mode == "up" ? 1 : 2;
    if (br.mode == "fixed") fixed = &br;
    if (br.mode == "up") up = &br;
    std::array<int, 12> histogram{};
    for (const BifurcationPoint& q : br.points) {
      for (double m : q.maxima_rad) maxima.AddRow({code, q.value, m});
      points.AddRow({code, q.value, static_cast<double>(q.period_code), q.amplitude_rad,
                     q.lyapunov_per_s, q.ok ? 1.0 : 0.0});
      if (q.ok && q.period_code >= 0) ++histogram[q.period_code];
      if (q.ok && !std::isnan(q.lyapunov_per_s)) {
        ++compared;
        agree += LyapunovAgreesWithPeriod(q.period_code, q.lyapunov_per_s);
      }
    }
    branches.push_back({{"mode", br.mode}, {"period_code_counts", histogram}});
  }
  int differ = 0, both = 0;
  if (fixed && up) {
    for (std::size_t k = 0; k < fixed->points.size(); ++k) {
      const auto& x = fixed->points[k];
      const auto& y = up->points[k];
      if (!x.ok || !y.ok) continue;
      ++both;
      const bool amp_differs = std::abs(x.amplitude_rad - y.amplitude_rad) >
                               0.05 * std::max(x.amplitude_rad, y.amplitude_rad) + 1e-3;
      differ += x.period_code != y.period_code || amp_differs;
    }
  }
  out.summary = {{"parameter", a.parameter},
                 {"from", o.from},
                 {"to", o.to},
                 {"count", o.count},
                 {"branches", branches},
                 {"failed_points", r.failed_points},
                 {"values_where_fixed_and_continued_differ", differ},
                 {"values_compared", both},
                 {"lyapunov_agrees_with_period", agree},
                 {"lyapunov_compared", compared},
                 {"lyapunov_zero_per_s", kLyapunovZero},
                 {"run_time_s",
                  std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count()},
                 {"method",
                  {{"transient_periods", o.strobe.transient_periods},
                   {"sample_periods", o.strobe.sample_periods},
                   {"tolerance_rad", o.strobe.tolerance_rad},
                   {"lyapunov_periods", o.lyapunov ? o.lyapunov_periods : 0},
                   {"maxima", "events of the integrator: theta-dot crossing zero downwards"}}}};
  if (fixed && up && o.lyapunov && compared > 0) {
    Claim c;
    c.number = 8;
    c.statement =
        "fixed-IC and continued-IC diagrams differ (multistability); the Lyapunov exponent agrees "
        "with the diagram";
    const double share = static_cast<double>(agree) / compared;
    const bool multistable = differ > 0;
    c.verdict = multistable && share >= 0.9     ? "holds"
                : (multistable || share >= 0.9) ? "partly"
                                                : "does not hold";
    c.evidence = {{"values_where_fixed_and_continued_differ", differ},
                  {"values_compared", both},
                  {"lyapunov_agreement_share", share},
                  {"agreement_rule",
                   "period code 0-10 with lambda < 0.02 1/s, code 11 with lambda > -0.02 1/s"}};
    out.claims.push_back(c.ToJson());
  }
  out.tables = {std::move(maxima), std::move(points)};
  return out;
}

AnalysisOutput RunHarmonicBalance(const HarmonicBalanceAnalysis& a, const Pendulum& p,
                                  const ExperimentSpec& s) {
  AnalysisOutput out;
  const double f = Sine(p).frequency_hz(), phase = Sine(p).phase_rad();
  std::vector<double> currents(a.count);
  for (int k = 0; k < a.count; ++k)
    currents[k] = a.from_a + (a.to_a - a.from_a) * k / (a.count - 1);
  HbSweepOptions so = a.sweep;
  so.simulation.solver = s.solver;
  const HbSweepResult r = SweepHarmonicBalance(p.parameters(), f, phase, currents, so);
  if (!r.ok) {
    out.ok = false;
    out.message = r.message;
    return out;
  }
  // balance: kind 0 = our branch (stable 0/1), 1 = a root of the paper's EQUAT16 (stable NaN).
  Table balance{"balance", {"amplitude_a", "kind", "theta_m_rad", "stable"}, {}};
  // simulated: model 0 = approximate (hb), 1 = model 1, 2 = model 2; NaN amplitude when escaped.
  Table simulated{"simulated", {"amplitude_a", "model", "theta_m_rad", "escaped"}, {}};
  int above = 0, paper_agrees = 0, ours_agrees = 0;
  nlohmann::json points = nlohmann::json::array();
  for (const HbSweepPoint& q : r.points) {
    const double im = q.current_amplitude_a;
    for (const HbBranch& b : q.balance.branches)
      if (!b.trivial) balance.AddRow({im, 0, b.amplitude_rad, b.stable ? 1.0 : 0.0});
    for (double root : q.balance.paper_roots_rad) balance.AddRow({im, 1, root, kNaN});
    double model1 = kNaN;
    for (std::size_t m = 0; m < q.simulated.size(); ++m) {
      const SubharmonicAmplitude& sa = q.simulated[m];
      const ModelKind mk = so.simulated_models[m];
      const double code = mk == ModelKind::kCharges ? 1 : mk == ModelKind::kFitted ? 2 : 0;
      simulated.AddRow({im, code, sa.ok ? sa.amplitude_rad : kNaN, sa.escaped ? 1.0 : 0.0});
      if (mk == ModelKind::kCharges && sa.ok) model1 = sa.amplitude_rad;
    }
    points.push_back({{"amplitude_a", im},
                      {"paper_roots_rad", q.balance.paper_roots_rad},
                      {"branches", q.balance.branches.size()},
                      {"comparison", q.balance.comparison},
                      {"max_disagreement_relative", q.balance.max_disagreement_relative}});
    if (a.claim_above_a >= 0 && im > a.claim_above_a && !std::isnan(model1)) {
      ++above;
      auto close = [&](double x) { return std::abs(x - model1) <= a.claim_tolerance * model1; };
      paper_agrees +=
          std::any_of(q.balance.paper_roots_rad.begin(), q.balance.paper_roots_rad.end(), close);
      ours_agrees +=
          std::any_of(q.balance.branches.begin(), q.balance.branches.end(),
                      [&](const HbBranch& b) { return !b.trivial && close(b.amplitude_rad); });
    }
  }
  out.summary = {
      {"frequency_hz", f},
      {"phase_rad", phase},
      {"from_a", a.from_a},
      {"to_a", a.to_a},
      {"count", a.count},
      {"points", points},
      {"method",
       {{"ansatz", "theta = A cos(wt/2) + B sin(wt/2) (EQUAT15)"},
        {"quadrature_points", so.balance.quadrature_points},
        {"newton_starts", so.balance.start_amplitudes * so.balance.start_phases + 1},
        {"stability", "Floquet multipliers of the approximate model about the ansatz orbit"},
        {"simulation", "f/2 component of theta after the transient"},
        {"transient_periods", so.simulation.transient_drive_periods},
        {"sample_response_periods", so.simulation.sample_response_periods}}}};
  if (a.claim_above_a >= 0) {
    Claim c;
    c.number = 11;
    c.statement = "harmonic balance agrees with simulation above the paper's current threshold";
    c.verdict = above == 0              ? "not computed"
                : paper_agrees == above ? "holds"
                : paper_agrees > 0      ? "partly"
                                        : "does not hold";
    c.evidence = {{"threshold_a", a.claim_above_a},
                  {"points_above", above},
                  {"paper_polynomial_within_tolerance", paper_agrees},
                  {"our_balance_within_tolerance", ours_agrees},
                  {"tolerance_relative", a.claim_tolerance},
                  {"simulated_reference", "model 1, f/2 amplitude"}};
    out.claims.push_back(c.ToJson());
  }
  out.tables = {std::move(balance), std::move(simulated)};
  return out;
}

}  // namespace magpend
