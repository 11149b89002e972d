#include "core/analysis/stepped_sine.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>
#include <utility>

#include "core/analysis/differentiate.hpp"
#include "core/analysis/strobe.hpp"

namespace magpend {

namespace {

constexpr double kTwoPi = 2.0 * std::numbers::pi;

// Linear interpolation of y at x in the increasing samples xs (clamped at the ends).
double Interpolate(const std::vector<double>& xs, const std::vector<double>& y, double x) {
  const auto it = std::lower_bound(xs.begin(), xs.end(), x);
  if (it == xs.begin()) return y.front();
  if (it == xs.end()) return y.back();
  const auto k = static_cast<std::size_t>(it - xs.begin());
  const double w = (x - xs[k - 1]) / (xs[k] - xs[k - 1]);
  return y[k - 1] + w * (y[k] - y[k - 1]);
}

// Local maxima of y (a hysteresis detector: confirmed once y falls prominence below the running
// maximum), each refined by the parabola through its sample and the two beside it.
std::vector<double> ProminentMaxima(const std::vector<double>& y, double prominence) {
  std::vector<double> out;
  if (y.size() < 3) return out;
  bool rising = true;  // looking for a maximum (after a confirmed minimum or at the start)
  std::size_t best = 0;
  bool seen_min = false;  // a maximum counts only after a confirmed minimum (not at the edge)
  for (std::size_t k = 1; k < y.size(); ++k) {
    if (rising) {
      if (y[k] > y[best]) best = k;
      if (y[k] < y[best] - prominence) {
        if (seen_min && best > 0 && best + 1 < y.size()) {
          const double a = y[best - 1], b = y[best], c = y[best + 1];
          const double den = a - 2 * b + c;
          const double dx = den < 0 ? 0.5 * (a - c) / den : 0.0;
          out.push_back(b - 0.25 * (a - c) * dx);
        }
        rising = false;
        best = k;
      }
    } else {
      if (y[k] < y[best]) best = k;
      if (y[k] > y[best] + prominence) {
        seen_min = true;
        rising = true;
        best = k;
      }
    }
  }
  return out;
}

}  // namespace

std::vector<SineReading> ReadSteppedSine(const std::vector<double>& t,
                                         const std::vector<double>& theta,
                                         const std::vector<double>& i1,
                                         const SteppedSineProtocol& p, const SineReadOptions& o) {
  std::string why;
  if (!o.IsValid(&why)) throw std::invalid_argument("stepped sine reading: " + why);
  if (theta.size() != t.size())
    throw std::invalid_argument("stepped sine reading: θ and t differ in length");
  const bool has_current = i1.size() == t.size() && std::any_of(i1.begin(), i1.end(), [](double v) {
                             return std::isfinite(v);
                           });
  const SteppedSineDrive drive = p.Drive();
  StrobeOptions so;
  so.tolerance_rad = o.tolerance_rad;
  so.velocity_scale_s = o.velocity_scale_s;
  so.still_threshold_rad = o.still_threshold_rad;
  so.max_period = o.max_period;
  const auto margin = static_cast<std::size_t>(o.half_window);
  std::vector<SineReading> out;
  for (const SineVisit& v : p.visits) {
    SineReading r;
    r.visit = v;
    const auto lo =
        static_cast<std::size_t>(std::lower_bound(t.begin(), t.end(), v.read_s) - t.begin());
    const auto hi =
        static_cast<std::size_t>(std::upper_bound(t.begin(), t.end(), v.end_s) - t.begin());
    const double period = 1.0 / v.frequency_hz;
    if (t.empty() || t.front() > v.read_s + 0.01 * period || t.back() < v.end_s - 0.01 * period ||
        hi < lo + 8 * margin + 2) {
      r.message = "the log does not cover the read window " + std::to_string(v.read_s) + "–" +
                  std::to_string(v.end_s) + " s";
      out.push_back(std::move(r));
      continue;
    }
    // Savitzky–Golay over the window and a margin each side.
    const std::size_t a = lo >= margin ? lo - margin : 0, b = std::min(t.size(), hi + margin);
    const std::vector<double> wt(t.begin() + static_cast<std::ptrdiff_t>(a),
                                 t.begin() + static_cast<std::ptrdiff_t>(b));
    const std::vector<double> wth(theta.begin() + static_cast<std::ptrdiff_t>(a),
                                  theta.begin() + static_cast<std::ptrdiff_t>(b));
    const double dt = (wt.back() - wt.front()) / static_cast<double>(wt.size() - 1);
    const std::vector<double> smooth = SavitzkyGolaySmooth(wth, o.half_window, o.order);
    const std::vector<double> rate = SavitzkyGolayDerivative(wth, dt, o.half_window, o.order);
    // The logged current's lag behind the protocol's phase.
    if (has_current && v.amplitude_1_a > 0) {
      double ss = 0, sc = 0, cc = 0, is = 0, ic = 0;
      for (std::size_t k = lo; k < hi; ++k) {
        if (!std::isfinite(i1[k])) continue;
        const double ph = drive.Phase(t[k]), s = std::sin(ph), c = std::cos(ph);
        ss += s * s, sc += s * c, cc += c * c, is += i1[k] * s, ic += i1[k] * c;
      }
      const double det = ss * cc - sc * sc;
      if (det > 0) {
        const double c1 = (is * cc - ic * sc) / det, c2 = (ic * ss - is * sc) / det;
        if (std::hypot(c1, c2) > 0.2 * v.amplitude_1_a) r.lag_rad = std::atan2(-c2, c1);
      }
    }
    const double shift = r.lag_rad / (kTwoPi * v.frequency_hz);
    for (int k = 0; k < p.setup.sample_periods; ++k) {
      const double ts = v.read_s + k * period + shift;
      r.strobe.push_back({Interpolate(wt, smooth, ts), Interpolate(wt, rate, ts)});
    }
    // Window statistics over [read_s, end_s].
    double mx = -1e300, mn = 1e300, ca = 0, sa = 0, sum = 0, span = 0;
    std::vector<double> in;
    for (std::size_t k = lo; k < hi; ++k) {
      const double y = smooth[k - a];
      in.push_back(y);
      mx = std::max(mx, y), mn = std::min(mn, y);
      if (k + 1 < hi) {  // trapezoid
        const double h = t[k + 1] - t[k], y1 = smooth[k + 1 - a];
        const double p0 = 0.5 * drive.Phase(t[k]), p1 = 0.5 * drive.Phase(t[k + 1]);
        ca += 0.5 * h * (y * std::cos(p0) + y1 * std::cos(p1));
        sa += 0.5 * h * (y * std::sin(p0) + y1 * std::sin(p1));
        sum += 0.5 * h * (y + y1);
        span += h;
      }
    }
    r.half_range_rad = 0.5 * (mx - mn);
    r.theta_m_rad = span > 0 ? 2.0 / span * std::hypot(ca, sa) : 0.0;
    r.mean_rad = span > 0 ? sum / span : 0.0;
    r.maxima_rad = ProminentMaxima(in, o.prominence_rad);
    so.sample_periods = p.setup.sample_periods;
    r.period_code = ClassifyStrobe(r.strobe, r.half_range_rad, so, &r.closure_rad);
    r.ok = true;
    out.push_back(std::move(r));
  }
  return out;
}

bool SimulateProtocol(const OdeSystem& system, const SteppedSineProtocol& p,
                      const std::vector<double>& y0, double rate, const IntegratorOptions& solver,
                      std::vector<double>* t_s, std::vector<double>* theta, std::string* why) {
  t_s->clear();
  theta->clear();
  if (!(rate > 0) || p.visits.empty() || y0.size() != system.Dimension()) {
    *why = "simulated stepped sine: needs a sample rate > 0, visits and a full initial state";
    return false;
  }
  t_s->push_back(0.0);
  theta->push_back(y0[0]);
  std::vector<double> y = y0;
  auto k = std::size_t{1};
  for (const SineVisit& v : p.visits) {
    TrajectoryRequest req;
    req.t0 = v.start_s;
    req.t_end = v.end_s;
    req.y0 = y;
    // A sample within rounding of the visit's start is the start state (the integrator refuses
    // an output that close to t0).
    for (; static_cast<double>(k) / rate - v.start_s < 1e-9 * std::max(1.0, v.end_s); ++k) {
      t_s->push_back(static_cast<double>(k) / rate);
      theta->push_back(y[0]);
    }
    for (; static_cast<double>(k) / rate <= v.end_s; ++k)
      req.output_times.push_back(static_cast<double>(k) / rate);
    const TrajectoryResult r = Integrate(system, req, solver);
    if (!r.ok() || r.states.size() != req.output_times.size()) {
      *why = "simulated stepped sine at " + std::to_string(v.value) + ": " + r.message;
      return false;
    }
    for (std::size_t n = 0; n < r.states.size(); ++n) {
      t_s->push_back(r.times[n]);
      theta->push_back(r.states[n][0]);
    }
    y = r.y_final;
  }
  return true;
}

bool ReadingsDiffer(const SineReading& a, const SineReading& b, double tol) {
  if (a.period_code != b.period_code) return true;
  // Two windows of one chaotic attractor differ in half range by chance: not told apart.
  if (a.period_code == kPeriodChaotic) return false;
  const double m = std::max(a.half_range_rad, b.half_range_rad);
  return std::abs(a.half_range_rad - b.half_range_rad) > 0.05 * m + tol;
}

DirectionComparison CompareDirections(const std::vector<SineReading>& readings, double tol) {
  DirectionComparison c;
  for (const SineReading& up : readings) {
    if (up.visit.direction != 1 || !up.ok) continue;
    for (const SineReading& down : readings) {
      if (down.visit.direction != -1 || down.visit.level != up.visit.level ||
          down.visit.row != up.visit.row || !down.ok)
        continue;
      ++c.compared;
      if (ReadingsDiffer(up, down, tol)) {
        c.differ.push_back(up.visit.value);
        c.up_code.push_back(up.period_code);
        c.down_code.push_back(down.period_code);
      }
    }
  }
  return c;
}

std::vector<std::array<double, 2>> ValueRanges(const std::vector<double>& values,
                                               const std::vector<double>& ladder) {
  std::vector<std::array<double, 2>> out;
  std::vector<double> v = values;
  std::sort(v.begin(), v.end());
  auto index = [&](double x) {
    return static_cast<long>(std::lower_bound(ladder.begin(), ladder.end(), x - 1e-12) -
                             ladder.begin());
  };
  long last = -10;
  for (double x : v) {
    const long i = index(x);
    if (!out.empty() && i == last + 1)
      out.back()[1] = x;
    else
      out.push_back({x, x});
    last = i;
  }
  return out;
}

std::vector<double> LadderValues(const SteppedSineProtocol& protocol) {
  std::vector<double> ladder;
  for (int k = 0; k < protocol.setup.count; ++k)
    ladder.push_back(protocol.visits[static_cast<std::size_t>(k)].value);
  std::sort(ladder.begin(), ladder.end());
  return ladder;
}

ReadingAgreement CompareReadings(const std::vector<SineReading>& experiment,
                                 const std::vector<SineReading>& model) {
  constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
  ReadingAgreement a;
  double ss_h = 0, ss_m = 0;
  for (std::size_t v = 0; v < experiment.size(); ++v) {
    const SineReading &e = experiment[v], &m = model[v];
    if (!e.ok || !m.ok) continue;
    ++a.compared;
    a.same_class += e.period_code == m.period_code ? 1 : 0;
    ss_h += (e.half_range_rad - m.half_range_rad) * (e.half_range_rad - m.half_range_rad);
    ss_m += (e.theta_m_rad - m.theta_m_rad) * (e.theta_m_rad - m.theta_m_rad);
  }
  const int n = a.compared;
  a.same_class_share = n ? static_cast<double>(a.same_class) / n : kNaN;
  a.rms_half_range_difference_rad = n ? std::sqrt(ss_h / n) : kNaN;
  a.rms_theta_m_difference_rad = n ? std::sqrt(ss_m / n) : kNaN;
  return a;
}

double NearestStableRoot(const BalanceCurve& c, double im, double theta_m) {
  constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
  const auto& a = c.amplitude_a;
  std::vector<double> grid;
  for (std::size_t n = 0; n < a.size(); ++n)
    if (c.kind[n] == 0) grid.push_back(a[n]);
  std::sort(grid.begin(), grid.end());
  grid.erase(std::unique(grid.begin(), grid.end()), grid.end());
  if (grid.empty()) return kNaN;
  double spacing = grid.size() > 1 ? grid.back() - grid.front() : 0.0;
  for (std::size_t n = 1; n < grid.size(); ++n) spacing = std::min(spacing, grid[n] - grid[n - 1]);
  double at = grid.front();
  for (double g : grid)
    if (std::abs(g - im) < std::abs(at - im)) at = g;
  if (std::abs(at - im) > 0.5 * spacing + 1e-9) return kNaN;
  double best = kNaN;
  for (std::size_t n = 0; n < a.size(); ++n) {
    if (c.kind[n] != 0 || c.stable[n] < 0.5 || a[n] != at) continue;
    if (std::isnan(best) || std::abs(c.theta_m_rad[n] - theta_m) < std::abs(best - theta_m))
      best = c.theta_m_rad[n];
  }
  return best;
}

BalanceAgreement CompareWithBalance(const std::vector<SineReading>& experiment,
                                    const BalanceCurve& curve) {
  BalanceAgreement b;
  double ss = 0;
  for (const SineReading& e : experiment) {
    if (!e.ok) continue;
    const double root = NearestStableRoot(curve, e.visit.value, e.theta_m_rad);
    if (std::isnan(root)) continue;
    ++b.compared;
    ss += (root - e.theta_m_rad) * (root - e.theta_m_rad);
    b.within_10_percent += std::abs(root - e.theta_m_rad) <= 0.1 * std::max(root, 0.05) ? 1 : 0;
  }
  b.rms_theta_m_difference_rad =
      b.compared ? std::sqrt(ss / b.compared) : std::numeric_limits<double>::quiet_NaN();
  return b;
}

SineMapGrid GridOfMap(const std::vector<SineReading>& readings, const SteppedSineSetup& setup,
                      double tolerance_rad) {
  constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
  SineMapGrid g;
  const std::size_t nf = static_cast<std::size_t>(setup.count), na = setup.rows_a.size();
  const bool ascending = setup.to > setup.from;
  auto fi_of = [&](std::size_t level) { return ascending ? level : nf - 1 - level; };
  g.up.assign(nf * na, nullptr);
  g.down.assign(nf * na, nullptr);
  for (const SineReading& r : readings) {
    const std::size_t c = fi_of(r.visit.level) * na + r.visit.row;
    (r.visit.direction > 0 ? g.up : g.down)[c] = &r;
  }
  for (std::size_t c = 0; c < g.up.size(); ++c)
    if (g.down[c] == nullptr) g.down[c] = g.up[c];  // the top of each ladder is visited once
  auto code = [](const SineReading* r) { return r != nullptr && r->ok ? r->period_code : -1; };
  auto half = [](const SineReading* r) { return r != nullptr && r->ok ? r->half_range_rad : kNaN; };
  for (std::size_t fi = 0; fi < nf; ++fi)
    g.frequencies_hz.push_back(setup.from +
                               (setup.to - setup.from) * static_cast<double>(fi_of(fi)) / (nf - 1));
  g.amplitudes_a = setup.rows_a;
  for (std::size_t c = 0; c < nf * na; ++c) {
    const SineReading *u = g.up[c], *d = g.down[c];
    const bool both = code(u) >= 0 && code(d) >= 0 && u != d;
    const bool differ = both && ReadingsDiffer(*u, *d, tolerance_rad);
    g.cells_compared += both ? 1 : 0;
    g.cells_that_differ += differ ? 1 : 0;
    g.differ.push_back(differ);
    g.up_codes.push_back(code(u));
    g.down_codes.push_back(code(d));
    g.up_half_range_rad.push_back(half(u));
    g.down_half_range_rad.push_back(half(d));
  }
  return g;
}

SimulatedMapCells MakeSimulatedMapCells(std::vector<double> frequency_hz,
                                        std::vector<double> amplitude_a,
                                        std::vector<double> period_code) {
  SimulatedMapCells m;
  m.frequency_hz = std::move(frequency_hz);
  m.amplitude_a = std::move(amplitude_a);
  m.period_code = std::move(period_code);
  const auto& f = m.frequency_hz;
  const auto& a = m.amplitude_a;
  m.f_span = std::max(1e-12, f.empty() ? 1.0 : *std::max_element(f.begin(), f.end()));
  m.a_span = std::max(1e-12, a.empty() ? 1.0 : *std::max_element(a.begin(), a.end()));
  return m;
}

int SimulatedMapCells::At(double fq, double im) const {
  double best = INFINITY;
  int c = -1;
  for (std::size_t k = 0; k < frequency_hz.size(); ++k) {
    const double d = std::hypot((frequency_hz[k] - fq) / f_span, (amplitude_a[k] - im) / a_span);
    if (d < best) best = d, c = static_cast<int>(period_code[k]);
  }
  return c;
}

int CoarseClass(int code) { return code <= 1 ? code : (code <= 10 ? 2 : 3); }

double MapAgreement::Share(int k) const {
  return cells_compared > 0 ? static_cast<double>(k) / cells_compared
                            : std::numeric_limits<double>::quiet_NaN();
}

MapAgreement CompareWithSimulatedMap(const SineMapGrid& g, const SimulatedMapCells& map) {
  MapAgreement m;
  const std::size_t na = g.amplitudes_a.size();
  for (std::size_t fi = 0; fi < g.frequencies_hz.size(); ++fi)
    for (std::size_t ai = 0; ai < na; ++ai) {
      const std::size_t c = fi * na + ai;
      if (g.up_codes[c] < 0) continue;
      const int mc = map.At(g.frequencies_hz[fi], g.amplitudes_a[ai]);
      const int up = g.up_codes[c], down = g.down_codes[c];
      ++m.cells_compared;
      m.same_rising += mc == up;
      m.same_falling += mc == down;
      m.coarse_rising += CoarseClass(mc) == CoarseClass(up);
      m.coarse_falling += CoarseClass(mc) == CoarseClass(down);
      m.coarse_either += CoarseClass(mc) == CoarseClass(up) || CoarseClass(mc) == CoarseClass(down);
    }
  return m;
}

}  // namespace magpend
