#include "core/analysis/strobe.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

namespace magpend {

LyapunovResult LyapunovAfterStrobe(const OdeSystem& system, const StrobeResult& strobe,
                                   double drive_period_s, int periods,
                                   const IntegratorOptions& solver) {
  LyapunovOptions lo;
  lo.transient_s = 0.0;
  lo.duration_s = periods * drive_period_s;
  lo.renormalization_interval_s = drive_period_s;
  lo.solver = solver;
  return LargestLyapunovExponent(system, strobe.t_final_s,
                                 {strobe.final_state[0], strobe.final_state[1]}, lo);
}

SpectrumResult SpectrumOfWindow(const StrobeResult& strobe, double drive_period_s,
                                int samples_per_period, const SpectrumOptions& options) {
  std::vector<double> theta;
  theta.reserve(strobe.states.size());
  for (const auto& y : strobe.states) theta.push_back(y[0]);
  return AmplitudeSpectrum(theta, drive_period_s / samples_per_period, 1.0 / drive_period_s,
                           options);
}

std::string PeriodCodeName(int code) {
  if (code < 0) return "failed";
  if (code == kPeriodStill) return "no oscillation";
  if (code == kPeriodChaotic) return "period > 10 or chaotic";
  return "period " + std::to_string(code);
}

int ClassifyStrobe(const std::vector<std::array<double, 2>>& strobe, double amplitude_rad,
                   const StrobeOptions& options, double* closure_rad) {
  const auto distance = [&](const std::array<double, 2>& a, const std::array<double, 2>& b) {
    return std::hypot(a[0] - b[0], options.velocity_scale_s * (a[1] - b[1]));
  };
  // Both conditions, so that a slow drift near θ = 0 with a large swing is not "still".
  bool still = amplitude_rad < options.still_threshold_rad;
  for (const auto& p : strobe) still = still && std::abs(p[0]) < options.still_threshold_rad;
  if (still) {
    if (closure_rad != nullptr) *closure_rad = 0.0;
    return kPeriodStill;
  }
  // Every point is compared with its representative among the first n, not only with the point
  // n before it: a slow drift whose consecutive returns are each within the tolerance (a long
  // transient, a quasi-periodic torus seen at a near-resonant shift) is then not called periodic.
  double best = std::numeric_limits<double>::infinity();
  const std::size_t count = strobe.size();
  for (int n = 1; n <= options.max_period; ++n) {
    const auto step = static_cast<std::size_t>(n);
    if (count <= step) break;
    double worst = 0.0;
    for (std::size_t k = step; k < count; ++k) {
      const double d = distance(strobe[k], strobe[k % step]);
      // A non-finite point never matches anything (std::max would silently drop a NaN).
      worst = std::isfinite(d) ? std::max(worst, d) : std::numeric_limits<double>::infinity();
      // Once this n has failed, scanning on only matters while it could still lower the closure.
      if (!(worst < options.tolerance_rad) && worst >= best) break;
    }
    if (worst < options.tolerance_rad) {
      if (closure_rad != nullptr) *closure_rad = worst;
      return n;
    }
    best = std::min(best, worst);
  }
  if (closure_rad != nullptr) *closure_rad = best;
  return kPeriodChaotic;
}

StrobeResult Stroboscope(const OdeSystem& system, double drive_period_s, double t0_s,
                         std::array<double, 2> y0, const StrobeOptions& options) {
  StrobeResult result;
  result.final_state = y0;
  result.t_final_s = t0_s;
  std::string why;
  if (!options.IsValid(&why)) {
    result.message = "invalid StrobeOptions: ";
    result.message.append(why);
    return result;
  }
  if (system.Dimension() != 2) {
    std::ostringstream ss;
    ss << "Stroboscope needs a 2-state system (theta, theta'), got dimension "
       << system.Dimension();
    result.message = ss.str();
    return result;
  }
  if (!(drive_period_s > 0 && std::isfinite(drive_period_s)) || !std::isfinite(t0_s) ||
      !std::isfinite(y0[0]) || !std::isfinite(y0[1])) {
    std::ostringstream ss;
    ss << "drive_period_s = " << drive_period_s << " must be finite and > 0, and t0_s = " << t0_s
       << ", y0 = (" << y0[0] << ", " << y0[1] << ") finite";
    result.message = ss.str();
    return result;
  }

  const double period = drive_period_s;
  const double window_start = t0_s + options.transient_periods * period;
  const int m = std::max(options.samples_per_period, 1);
  const int samples = options.sample_periods;

  // Every time is computed from its own index (not by accumulation) so strobe times are exact
  // multiples of T from t0 whatever the dense grid, and the dense grid hits them bit for bit.
  TrajectoryRequest req;
  req.t0 = t0_s;
  req.y0 = {y0[0], y0[1]};
  req.t_end = t0_s + (options.transient_periods + samples) * period;
  req.output_times.reserve(static_cast<std::size_t>(samples) * static_cast<std::size_t>(m));
  for (int k = 1; k <= samples; ++k) {
    for (int j = 1; j < m; ++j) {
      req.output_times.push_back(
          t0_s + (options.transient_periods + (k - 1) + static_cast<double>(j) / m) * period);
    }
    req.output_times.push_back(t0_s + (options.transient_periods + k) * period);
  }
  // The last strobe time is t_end by the same expression; made explicit because Integrate() hits
  // t_end exactly (its stop time) rather than interpolating.
  req.output_times.back() = req.t_end;
  Event extremum;
  extremum.g = [](double, const double* y) { return y[1]; };
  extremum.direction = 0;
  req.events.push_back(std::move(extremum));
  req.record_event_states = true;

  const TrajectoryResult run = Integrate(system, req, options.solver);
  result.stats = run.stats;
  result.t_final_s = run.t_final;
  if (run.y_final.size() == 2) result.final_state = {run.y_final[0], run.y_final[1]};
  if (!run.ok() || run.states.size() != req.output_times.size()) {
    result.message = "integration failed: ";
    result.message.append(run.message.empty() ? "did not reach the end of the window"
                                              : run.message);
    return result;
  }

  result.strobe.reserve(static_cast<std::size_t>(samples));
  for (std::size_t i = 0; i < run.times.size(); ++i) {
    const std::array<double, 2> s = {run.states[i][0], run.states[i][1]};
    if (options.samples_per_period > 0) {
      result.times_s.push_back(run.times[i]);
      result.states.push_back(s);
    }
    if ((i + 1) % static_cast<std::size_t>(m) == 0) {
      result.strobe.push_back(s);
      result.strobe_times_s.push_back(run.times[i]);
    }
  }

  double lo = std::numeric_limits<double>::infinity();
  double hi = -lo;
  for (const EventHit& e : run.events) {
    // Extrema of the transient describe how the response settled, not the response.
    if (e.t <= window_start || e.y.size() != 2) continue;
    if (e.direction < 0) {
      result.maxima_rad.push_back(e.y[0]);
      hi = std::max(hi, e.y[0]);
    } else {
      result.minima_rad.push_back(e.y[0]);
      lo = std::min(lo, e.y[0]);
    }
  }
  result.amplitude_from_events = !result.maxima_rad.empty() && !result.minima_rad.empty();
  if (!result.amplitude_from_events) {
    // θ is monotone over the window (a rotation, a creeping decay or exact rest): the strobe
    // points are the only record of its range.
    for (const auto& s : result.strobe) {
      lo = std::min(lo, s[0]);
      hi = std::max(hi, s[0]);
    }
  }
  result.amplitude_rad = 0.5 * (hi - lo);

  result.period_code =
      ClassifyStrobe(result.strobe, result.amplitude_rad, options, &result.closure_rad);
  result.ok = true;
  return result;
}

}  // namespace magpend
