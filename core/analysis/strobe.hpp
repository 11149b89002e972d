// strobe.hpp: the stroboscopic (Poincaré) map of a periodically forced 2-state system, and the
// period class of its steady response (docs/model.md §3.3).
//
// Method. One integration from t0 over transient_periods + sample_periods drive periods T. The
// state (θ, θ̇) is sampled at the strobe times t0 + (transient_periods + k)·T, k = 1..sample_periods
// (with t0 = 0 and a whole transient these are the paper's t = kT). The extrema of θ are events of
// the integrator (zeros of θ̇, located by SUNDIALS' root finder), so the amplitude is not limited by
// a sampling grid. The class is then:
//   0      no oscillation: every |θ| at the strobe points and the amplitude below
//          still_threshold_rad;
//   1..10  period n: the smallest n ≤ max_period with d(strobe[k], strobe[k mod n]) < tolerance_rad
//          for every k of the window (each point is within the tolerance of its representative
//          among the first n), d = √(Δθ² + (velocity_scale_s·Δθ̇)²). A periodic orbit of n
//          distinct strobe points is exactly a sequence of period n;
//   11     (kPeriodChaotic) no such n: a longer period, quasi-periodic or chaotic response;
//   −1     (kPeriodFailed) the integration failed (ok = false, message says why).
// The result depends only on the arguments (no global state), so sweeps are reproducible under any
// threading. Components 0 and 1 of the system are read as θ and θ̇.
//
//   StrobeOptions opt;  opt.transient_periods = 300;  opt.sample_periods = 64;
//   StrobeResult r = Stroboscope(pendulum, 1.0 / 2.0, 0.0, {0.57, 5.0}, opt);
//   if (r.ok) use(r.period_code, r.strobe, r.amplitude_rad);
#pragma once

#include <array>
#include <string>
#include <vector>

#include "core/analysis/lyapunov.hpp"
#include "core/analysis/spectrum.hpp"
#include "core/solve/integrator.hpp"
#include "core/solve/ode.hpp"

namespace magpend {

inline constexpr int kPeriodStill = 0;     // no oscillation
inline constexpr int kPeriodChaotic = 11;  // period above max_period, quasi-periodic or chaotic
inline constexpr int kPeriodFailed = -1;   // the run failed

struct StrobeOptions {
  double transient_periods = 300;     // drive periods discarded before sampling, finite, >= 0
  int sample_periods = 64;            // strobe samples kept, > max_period (2·max_period or more
                                      // recommended)
  double tolerance_rad = 1e-3;        // two strobe points are one when closer than this, rad, > 0
  double velocity_scale_s = 0.1;      // d = √(Δθ² + (velocity_scale_s·Δθ̇)²), s, >= 0
  double still_threshold_rad = 1e-3;  // "no oscillation": every strobe |θ| and the amplitude
                                      // below this, rad, >= 0 (0 disables the class)
  int max_period = 10;                // largest period reported as itself, 1..10 (longer: 11)
  int samples_per_period = 0;         // dense output per period over the sampled window, >= 0
                                      // (0: none)
  IntegratorOptions solver;           // method and tolerances (integrator.hpp defaults)
  // False, with a message naming the field and its bound in *why (when not null), if out of range.
  bool IsValid(std::string* why) const;
};

struct StrobeResult {
  bool ok = false;
  std::string message;              // why not ok; empty when ok
  int period_code = kPeriodFailed;  // 0, 1..max_period, 11; −1 when the run failed
  double closure_rad = 0.0;         // max_k d(strobe[k], strobe[k mod n]) for the reported n
                                    // (for code 11: the smallest such max over n)
  std::vector<std::array<double, 2>> strobe;  // (θ rad, θ̇ rad/s) at the strobe times, in order
  std::vector<double> strobe_times_s;         // the strobe times, s
  double amplitude_rad = 0.0;  // (max θ − min θ)/2 over the extrema (θ̇ = 0 events) in the sampled
                               // window; over the strobe points when the window has no maximum
                               // or no minimum (see amplitude_from_events)
  bool amplitude_from_events = false;  // true when both a maximum and a minimum were found
  std::vector<double> maxima_rad;  // θ at local maxima (θ̇ crossing 0 downwards) in the window
  std::vector<double> minima_rad;  // θ at local minima (θ̇ crossing 0 upwards) in the window
  std::array<double, 2> final_state{};  // (θ, θ̇) at t_final_s
  double t_final_s = 0.0;               // end of the run (end of the window when ok)
  std::vector<double> times_s;          // dense output times over the window (samples_per_period)
  std::vector<std::array<double, 2>> states;  // (θ, θ̇) at times_s
  SolverStats stats;                          // of the single integration
};

// Integrates system (Dimension() == 2) from (t0_s, y0) and classifies its stroboscopic samples.
StrobeResult Stroboscope(const OdeSystem& system, double drive_period_s, double t0_s,
                         std::array<double, 2> y0, const StrobeOptions& options);

// The largest Lyapunov exponent continued from the end of a successful Stroboscope run (already on
// its attractor, so no transient): `periods` drive periods, renormalised every period.
LyapunovResult LyapunovAfterStrobe(const OdeSystem& system, const StrobeResult& strobe,
                                   double drive_period_s, int periods,
                                   const IntegratorOptions& solver);

// The amplitude spectrum of θ over the sampled window of a Stroboscope run made with
// samples_per_period > 0, peaks named as fractions of 1/drive_period_s.
SpectrumResult SpectrumOfWindow(const StrobeResult& strobe, double drive_period_s,
                                int samples_per_period, const SpectrumOptions& options);

// "no oscillation", "period n", "period > 10 or chaotic" or "failed" for a period code.
std::string PeriodCodeName(int period_code);

// The period class of given strobe points and amplitude under options' thresholds (the rule above;
// reads tolerance_rad, velocity_scale_s, still_threshold_rad, max_period). *closure_rad, when not
// null, receives the closure distance described in StrobeResult.
int ClassifyStrobe(const std::vector<std::array<double, 2>>& strobe, double amplitude_rad,
                   const StrobeOptions& options, double* closure_rad = nullptr);

}  // namespace magpend
