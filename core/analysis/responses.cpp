#include "core/analysis/responses.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

#include "core/analysis/differentiate.hpp"
#include "core/analysis/lyapunov_data.hpp"
#include "core/analysis/tables.hpp"

namespace magpend {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

StrobeCloud Describe(const StrobeResult& st) {
  StrobeCloud c{st.period_code, 0, 0, 0, 0, st.strobe};
  const double n = std::max<std::size_t>(1, st.strobe.size());
  for (const auto& q : st.strobe) c.mean_theta += q[0] / n, c.mean_v += q[1] / n;
  for (const auto& q : st.strobe)
    c.sd_theta += (q[0] - c.mean_theta) * (q[0] - c.mean_theta) / n,
        c.sd_v += (q[1] - c.mean_v) * (q[1] - c.mean_v) / n;
  c.sd_theta = std::sqrt(c.sd_theta), c.sd_v = std::sqrt(c.sd_v);
  return c;
}

bool SameAttractor(const StrobeCloud& a, const StrobeCloud& b, const StrobeOptions& o) {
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

// y at tq by linear interpolation of samples (t increasing); *at is a cursor for increasing tq.
double Interpolate(const std::vector<double>& t, const std::vector<double>& y, double tq,
                   std::size_t* at) {
  while (*at + 2 < t.size() && t[*at + 1] < tq) ++*at;
  const std::size_t k = *at;
  const double u = (tq - t[k]) / (t[k + 1] - t[k]);
  return y[k] + std::clamp(u, 0.0, 1.0) * (y[k + 1] - y[k]);
}

// One log's θ (counts · 2π/N, less the log's known offset) and θ̇ (Savitzky–Golay).
struct LogSignal {
  std::vector<double> theta, velocity;
};

LogSignal Signal(const EncoderLog& log, const LogResponseOptions& o) {
  LogSignal s;
  const double q = 2 * std::numbers::pi / log.counts_per_rev;
  s.theta.resize(log.counts.size());
  const double offset = log.known_offset_rad.value_or(0.0);
  for (std::size_t j = 0; j < s.theta.size(); ++j) s.theta[j] = log.counts[j] * q - offset;
  if (static_cast<int>(s.theta.size()) >= 2 * o.velocity_half_window + 2)
    s.velocity =
        SavitzkyGolayDerivative(s.theta, 1.0 / log.sample_rate_hz, o.velocity_half_window, 3);
  return s;
}

// λ from the window's states at o.lyapunov_phases phases a period (lyapunov_data.hpp); the
// states' resolution is 3 counts of the encoder.
DataLyapunovResult WindowLyapunov(const std::vector<std::vector<double>>& states, double T,
                                  int phases, double counts_per_rev, const LogResponseOptions& o) {
  DataLyapunovOptions lo;
  lo.horizon_s = o.lyapunov_horizon_periods * T;
  lo.min_distance = 3 * 2 * std::numbers::pi / counts_per_rev;
  return LyapunovFromSamples(states, T / phases, phases, lo);
}

nlohmann::json LyapunovJson(const DataLyapunovResult& r) {
  if (!r.ok) return {{"estimated", false}, {"why", r.message}};
  return {{"estimated", true},
          {"fit_from_s", r.fit_from_s},
          {"fit_to_s", r.fit_to_s},
          {"rise_e_folds", r.rise},
          {"initial_distance", r.initial_distance},
          {"pairs", r.pairs}};
}

// A sine run: the window resampled at samples_per_period, strobe points at t = kT, the class, the
// spectrum and λ from the states. Fills `st`, *sp, *ly and the tables; returns the peaks, or sets
// *why.
nlohmann::json DrivenResponse(const EncoderLog& log, const LogSignal& sig, double ic, double T,
                              double f, const LogResponseOptions& o, const StrobeOptions& so,
                              StrobeResult* st, SpectrumResult* spectrum, DataLyapunovResult* ly,
                              ResponseTables* tables, std::string* why) {
  const double t0 = o.transient_s;
  std::size_t cursor = 0, cursor_v = 0;
  std::vector<double> uniform;
  double lo = INFINITY, hi = -INFINITY;
  const int periods = static_cast<int>(std::floor((log.t_s.back() - t0) / T + 1e-9));
  const int per = o.samples_per_period;
  const int phases = per % o.lyapunov_phases == 0 ? o.lyapunov_phases : per;
  std::vector<std::vector<double>> states;
  for (int i = 0; i <= periods * per; ++i) {
    const double t = t0 + i * T / per;
    const double th = Interpolate(log.t_s, sig.theta, t, &cursor);
    const double om = Interpolate(log.t_s, sig.velocity, t, &cursor_v);
    if (i < periods * per) uniform.push_back(th);
    if (o.lyapunov && i % (per / phases) == 0) states.push_back({th, so.velocity_scale_s * om});
    tables->portrait.AddRow({ic, t, th, om});
    lo = std::min(lo, th), hi = std::max(hi, th);
    if (i % per == 0) {
      tables->strobe.AddRow({ic, static_cast<double>(i / per), t, th, om});
      st->strobe.push_back({th, om});
      st->strobe_times_s.push_back(t);
    }
  }
  st->amplitude_rad = 0.5 * (hi - lo);
  st->period_code = ClassifyStrobe(st->strobe, st->amplitude_rad, so, &st->closure_rad);
  if (o.lyapunov) *ly = WindowLyapunov(states, T, phases, log.counts_per_rev, o);
  *spectrum = AmplitudeSpectrum(uniform, T / per, f, o.spectrum);
  if (!spectrum->ok) {
    *why = spectrum->message;
    return nullptr;
  }
  return tables->AddSpectrum(ic, *spectrum);
}

// Free decays and ramps: the record at 200 Hz, no strobe.
void UndrivenResponse(const EncoderLog& log, const LogSignal& sig, double ic,
                      const LogResponseOptions& o, StrobeResult* st, ResponseTables* tables) {
  std::size_t cursor = 0, cursor_v = 0;
  double lo = INFINITY, hi = -INFINITY;
  for (double t = o.transient_s; t <= log.t_s.back(); t += 5e-3) {
    const double th = Interpolate(log.t_s, sig.theta, t, &cursor);
    tables->portrait.AddRow({ic, t, th, Interpolate(log.t_s, sig.velocity, t, &cursor_v)});
    lo = std::min(lo, th), hi = std::max(hi, th);
  }
  st->amplitude_rad = 0.5 * (hi - lo);
  st->period_code = -1;
}

nlohmann::json LogMethod(const LogResponseOptions& o, const StrobeOptions& so) {
  return {{"transient_s", o.transient_s},
          {"theta", "counts 2 pi / counts_per_rev - the log's known angle offset (0 if none)"},
          {"velocity", "Savitzky-Golay derivative, order 3, " +
                           std::to_string(2 * o.velocity_half_window + 1) + " samples"},
          {"samples_per_period", o.samples_per_period},
          {"tolerance_rad", so.tolerance_rad},
          {"still_threshold_rad", so.still_threshold_rad},
          {"velocity_scale_s", so.velocity_scale_s},
          {"attractors_told_apart_by",
           "strobe points (periodic) or strobe-cloud mean and spread (period > 10 or chaotic)"},
          {"lyapunov",
           o.lyapunov ? nlohmann::json({{"from",
                                         "the logged states alone: nearest neighbours of one drive "
                                         "phase, their mean log separation fitted over its growth "
                                         "(Rosenstein et al. 1993; no variational equation)"},
                                        {"phases_per_period", o.lyapunov_phases},
                                        {"horizon_periods", o.lyapunov_horizon_periods},
                                        {"resolution", "3 encoder counts"},
                                        {"unit", "1/s"}})
                      : nlohmann::json(nullptr)}};
}

}  // namespace

ResponseTables::ResponseTables()
    : portrait(tables::kPortrait.Make()),
      strobe(tables::kStrobe.Make()),
      spectrum(tables::kSpectrum.Make()),
      peaks(tables::kPeaks.Make()),
      responses(tables::kResponses.Make()) {}

nlohmann::json ResponseTables::AddSpectrum(double ic, const SpectrumResult& sp) {
  for (std::size_t j = 0; j < sp.frequency_hz.size(); ++j)
    spectrum.AddRow({ic, sp.frequency_hz[j], sp.amplitude[j]});
  nlohmann::json pk = nlohmann::json::array();
  for (const auto& q : sp.peaks) {
    peaks.AddRow({ic, q.frequency_hz, q.amplitude_rad, static_cast<double>(q.numerator),
                  static_cast<double>(q.denominator)});
    pk.push_back(
        {{"frequency_hz", q.frequency_hz}, {"amplitude_rad", q.amplitude_rad}, {"label", q.label}});
  }
  return pk;
}

int ResponseTables::AddAttractor(const StrobeResult& st, const StrobeOptions& so, bool group) {
  const StrobeCloud c = Describe(st);
  int id = -1;
  for (std::size_t j = 0; group && j < clouds.size() && id < 0; ++j)
    if (SameAttractor(c, clouds[j], so)) id = attractor[j];
  if (id < 0) id = clouds.empty() ? 0 : *std::max_element(attractor.begin(), attractor.end()) + 1;
  clouds.push_back(c);
  attractor.push_back(id);
  return id;
}

int ResponseTables::Distinct() const {
  return attractor.empty() ? 0 : *std::max_element(attractor.begin(), attractor.end()) + 1;
}

std::vector<Table> ResponseTables::Take() {
  return {std::move(portrait), std::move(strobe), std::move(spectrum), std::move(peaks),
          std::move(responses)};
}

std::string AttractorLetter(int id) {
  return std::string(1, static_cast<char>('A' + std::min(id, 25)));
}

LogResponses AnalyseLogResponses(const std::vector<EncoderLog>& logs,
                                 const std::vector<std::array<double, 2>>& initial_states,
                                 const LogResponseOptions& o, double frequency_hz,
                                 const std::string& source) {
  LogResponses out;
  const bool sine = frequency_hz > 0;
  const double f = sine ? frequency_hz : 0.0, T = sine ? 1.0 / f : 0.0;
  StrobeOptions so;
  so.tolerance_rad = o.tolerance_rad;
  // Quantisation is 1.57e-3 rad a count: "still" means within a few counts.
  so.still_threshold_rad = 5e-3;
  ResponseTables tables;
  nlohmann::json runs = nlohmann::json::array();
  auto fail = [&](std::string why, bool bad_input = false) {
    out.ok = false;
    out.bad_input = bad_input;
    out.message = std::move(why);
    return out;
  };
  for (std::size_t k = 0; k < logs.size(); ++k) {
    const EncoderLog& log = logs[k];
    if (sine && log.drive == "sine" &&
        std::abs(log.drive_frequency_hz - f) > 1e-9 * std::max(1.0, f))
      return fail(log.source.string() + ": the log's drive is " +
                      std::to_string(log.drive_frequency_hz) + " Hz, the spec's " +
                      std::to_string(f) + " Hz",
                  true);
    const LogSignal sig = Signal(log, o);
    if (sig.velocity.empty() || !(log.t_s.back() > o.transient_s + T))
      return fail(log.source.string() + ": too short for the window from transient_s = " +
                      std::to_string(o.transient_s) + " s",
                  true);
    const double ic = static_cast<double>(k);
    StrobeResult st;  // what Stroboscope would report, from the log
    SpectrumResult sp;
    DataLyapunovResult ly;
    ly.message = sine ? "lyapunov: false" : "not driven";
    nlohmann::json pk = nlohmann::json::array();
    std::string why;
    if (sine) {
      pk = DrivenResponse(log, sig, ic, T, f, o, so, &st, &sp, &ly, &tables, &why);
      if (!why.empty()) return fail("spectrum of log " + std::to_string(k) + ": " + why);
    } else {
      UndrivenResponse(log, sig, ic, o, &st, &tables);
    }
    const int id = tables.AddAttractor(st, so, sine);
    const std::array<double, 2> y0 = k < initial_states.size()
                                         ? initial_states[k]
                                         : std::array<double, 2>{sig.theta[0], sig.velocity[0]};
    const double lambda = ly.ok ? ly.exponent_per_s : kNaN;
    tables.responses.AddRow({ic, y0[0], y0[1], static_cast<double>(st.period_code),
                             st.amplitude_rad, lambda, static_cast<double>(id)});
    out.peaks.push_back(sp.peaks);
    out.codes.push_back(st.period_code);
    out.lambdas.push_back(lambda);
    out.attractors.push_back(id);
    runs.push_back({{"initial_state", {y0[0], y0[1]}},
                    {"log", log.source.string()},
                    {"samples", log.t_s.size()},
                    {"period_code", st.period_code},
                    {"period", sine ? PeriodCodeName(st.period_code) : "not driven"},
                    {"amplitude_rad", st.amplitude_rad},
                    {"attractor", AttractorLetter(id)},
                    {"spectrum_peaks", pk},
                    {"lyapunov_per_s", ly.ok ? nlohmann::json(lambda) : nlohmann::json(nullptr)},
                    {"lyapunov_estimate", LyapunovJson(ly)},
                    {"notes", log.notes}});
  }
  out.distinct = sine ? tables.Distinct() : 0;
  out.summary = {{"source", source},          {"frequency_hz", f},
                 {"drive_period_s", T},       {"drive", sine ? "sine" : "none"},
                 {"responses", runs},         {"distinct_attractors", out.distinct},
                 {"method", LogMethod(o, so)}};
  out.tables = tables.Take();
  return out;
}

}  // namespace magpend
