// stepped_sine.hpp: a stepped-sine run read as a measurement (the experiment of Figs 8 and 13):
// the drive's frequency (or amplitude) held for a while at each of a ladder of values, stepped up
// and then down in one continuous run, and each step's steady response read from sampled θ, so
// that a rig's encoder log and a model simulated through the same protocol are read by the same
// code (docs/model.md §3.3 for the period classes).
//
// Protocol (MakeSteppedSineProtocol). `count` values from `from` to `to` visited in order, then,
// with `down`, back down to `from` (the top value once): 2·count − 1 visits; with `rows_a`, that
// ladder once per row amplitude, row after row. A visit starts with
// the new value (phase continuous, SteppedSineDrive), is held settle_s, and is then read over
// sample_periods drive periods from the first drive-phase zero after the settling (the strobe
// instants t = kT of a model started at t = 0 fall on these zeros).
//
// Reading (ReadSteppedSine), per visit, over its read window:
//   * θ smoothed and θ̇ estimated by Savitzky–Golay (half_window, order; differentiate.hpp);
//   * strobe points (θ, θ̇) at the drive-phase zeros, shifted by the logged coil-1 current's phase
//     lag when the log has that current (the phase of a least-squares sine at the protocol's
//     frequency), so that a log whose clock is offset from the protocol still strobes at the
//     current's zero crossings;
//   * the period class of the strobe points (ClassifyStrobe, with the tolerance of a measurement:
//     encoder quantisation and the derivative's noise are far above a simulation's 1e-3 rad);
//   * the local maxima of θ by a hysteresis (zig-zag) detector: a maximum is confirmed once θ has
//     fallen prominence_rad below it, refined by a parabola through the three samples around it;
//   * the half range (max θ − min θ)/2 and the f/2 amplitude θm = √(a² + b²),
//     a = (2/Ts) ∫ θ cos(Φ/2) dt, b = (2/Ts) ∫ θ sin(Φ/2) dt over the window (Φ the drive phase;
//     sample_periods even), the quantity of the paper's Fig 13.
//
// Directions (CompareDirections): a value's rising and falling visits (of one row) differ
// (hysteresis) when their classes differ or, both periodic (or still), their half ranges differ by
// more than 5 % + tolerance_rad; two chaotic visits are not told apart (their half ranges over a
// window differ by chance even on one attractor).
//
// Against models (CompareReadings, CompareWithBalance, GridOfMap, CompareWithSimulatedMap): a
// model simulated through the protocol is compared visit by visit (class, half range, θm); a
// harmonic balance by its stable root nearest each visit's θm at the balance's amplitude nearest
// the visit's (within half its grid spacing), within 10 % when |root − θm| <= 0.1·max(root,
// 0.05); a stepped-sine map's cells (its rising and falling visits per frequency and row) by the
// class of a simulated map's nearest cell, exactly and coarsened to what a measurement of 16
// periods can tell (rest, period 1, periods 2–10, longer or chaotic).
//
//   SteppedSineProtocol p = MakeSteppedSineProtocol(setup);
//   std::vector<SineReading> r = ReadSteppedSine(t, theta, i1, p, SineReadOptions{});
//   ReadingAgreement a = CompareReadings(r, ReadSteppedSine(t_model, theta_model, {}, p, {}));
//   SineMapGrid g = GridOfMap(r, setup, 0.03);   // g.up_codes, g.cells_that_differ
#pragma once

#include <array>
#include <cstddef>
#include <string>
#include <vector>

#include "core/model/drive.hpp"
#include "core/solve/integrator.hpp"
#include "core/solve/ode.hpp"

namespace magpend {

struct SteppedSineSetup {
  bool sweep_frequency = true;  // the stepped value: drive frequency (Hz), else the amplitudes
                                // Im1 = Im2 (A)
  double from = 0.5, to = 7.0;  // first and last value
  int count = 10;               // values, >= 2
  bool down = true;             // also back down
  double settle_s = 5.0;        // held before reading, s, >= 0
  int sample_periods = 16;      // read drive periods, even, >= 4
  double frequency_hz = 1.8;    // when the amplitudes are stepped
  double amplitude_1_a = 1.0, amplitude_2_a = 1.0;  // when the frequency is stepped
  double phase_rad = 0.0;                           // coil 2's lag
  // A map (the experiment of Figs 6–7): when not empty (frequency sweeps only), the frequency
  // ladder is run up (and down) once at each of these amplitudes Im1 = Im2, A, in this order, in
  // one continuous run.
  std::vector<double> rows_a;
  [[nodiscard]] bool IsValid(std::string* why) const;
};

struct SineVisit {
  std::size_t row = 0;    // index into SteppedSineSetup::rows_a (0 without rows)
  std::size_t level = 0;  // index of the value, 0..count−1
  int direction = 1;      // +1 on the way up (the top value included), −1 on the way down
  double value = 0.0;     // frequency (Hz) or amplitude (A)
  double start_s = 0.0;   // the value is commanded from here
  double read_s = 0.0;    // the read window starts (a drive-phase zero) ...
  double end_s = 0.0;     // ... and ends sample_periods periods later; the next visit starts
  double frequency_hz = 0.0, amplitude_1_a = 0.0, amplitude_2_a = 0.0;
};

struct SteppedSineProtocol {
  SteppedSineSetup setup;
  std::vector<SineVisit> visits;
  [[nodiscard]] double Duration() const { return visits.empty() ? 0.0 : visits.back().end_s; }
  [[nodiscard]] SteppedSineDrive Drive() const;
};

// Throws std::invalid_argument for an invalid setup (SteppedSineSetup::IsValid's message).
SteppedSineProtocol MakeSteppedSineProtocol(const SteppedSineSetup& setup);

struct SineReadOptions {
  double tolerance_rad = 0.03;        // strobe points closer than this are one (class), rad
  double velocity_scale_s = 0.1;      // distance √(Δθ² + (s Δθ̇)²), s
  double still_threshold_rad = 0.01;  // "no oscillation" below this, rad
  int max_period = 6;                 // longest period reported as itself (sample_periods
                                      // >= 2·max_period)
  double prominence_rad = 0.01;       // a local maximum must stand this far above its neighbours
  int half_window = 10;               // Savitzky–Golay window, samples each side
  int order = 3;                      // and polynomial order
  [[nodiscard]] bool IsValid(std::string* why) const;
};

struct SineReading {
  SineVisit visit;
  bool ok = false;
  std::string message;  // why not ok (the log does not cover the window)
  int period_code = -1;
  double closure_rad = 0.0;
  double half_range_rad = 0.0;  // (max θ − min θ)/2 over the window
  double theta_m_rad = 0.0;     // f/2 amplitude
  double mean_rad = 0.0;        // mean θ over the window
  double lag_rad = 0.0;         // logged current's phase lag behind the protocol (0 without it)
  std::vector<double> maxima_rad;
  std::vector<std::array<double, 2>> strobe;
};

// Reads every visit of the protocol from samples t (increasing, uniform up to jitter), θ, and
// optionally coil 1's logged current i1 (empty or all NaN: none).
std::vector<SineReading> ReadSteppedSine(const std::vector<double>& t_s,
                                         const std::vector<double>& theta_rad,
                                         const std::vector<double>& i1_a,
                                         const SteppedSineProtocol& protocol,
                                         const SineReadOptions& options);

// θ of `system` (its drive the protocol's SteppedSineDrive) from y0 at t = 0, sampled at
// sample_rate_hz over the whole protocol, integrated visit by visit (the amplitude steps are
// discontinuities). False with *why when the integration fails.
bool SimulateProtocol(const OdeSystem& system, const SteppedSineProtocol& protocol,
                      const std::vector<double>& y0, double sample_rate_hz,
                      const IntegratorOptions& solver, std::vector<double>* t_s,
                      std::vector<double>* theta_rad, std::string* why);

struct DirectionComparison {
  int compared = 0;                     // values read on both ways (ok)
  std::vector<double> differ;           // values whose rising and falling readings differ
  std::vector<int> up_code, down_code;  // per differing value
};
DirectionComparison CompareDirections(const std::vector<SineReading>& readings,
                                      double tolerance_rad);

// True when two readings of one value differ (class, or half range beyond 5 % + tolerance unless
// both are chaotic).
bool ReadingsDiffer(const SineReading& a, const SineReading& b, double tolerance_rad);

// Consecutive values of `values` (sorted) grouped into ranges [lo, hi] where neighbours in the
// ladder `ladder` (sorted) follow each other.
std::vector<std::array<double, 2>> ValueRanges(const std::vector<double>& values,
                                               const std::vector<double>& ladder);

// --- against models ---------------------------------------------------------------------------

// The ladder's values (the first `count` visits'), sorted.
std::vector<double> LadderValues(const SteppedSineProtocol& protocol);

// A model's readings of the same protocol (visit k against visit k) against the experiment's, on
// the visits both read (ok).
struct ReadingAgreement {
  int compared = 0;
  int same_class = 0;
  double same_class_share = 0.0;               // NaN when none is compared
  double rms_half_range_difference_rad = 0.0;  // NaN when none is compared
  double rms_theta_m_difference_rad = 0.0;     // NaN when none is compared
};
ReadingAgreement CompareReadings(const std::vector<SineReading>& experiment,
                                 const std::vector<SineReading>& model);

// One harmonic-balance curve: its roots, one a row (kind 0: the f/2 root, θm; stable > 0.5).
struct BalanceCurve {
  std::vector<double> amplitude_a, kind, theta_m_rad, stable;
};
// The stable f/2 root nearest theta_m_rad at the curve's amplitude nearest im_a (within half the
// curve's smallest grid spacing + 1e-9), NaN when none.
double NearestStableRoot(const BalanceCurve& curve, double im_a, double theta_m_rad);
struct BalanceAgreement {
  int compared = 0;                         // read visits with a root
  int within_10_percent = 0;                // |root − θm| <= 0.1·max(root, 0.05)
  double rms_theta_m_difference_rad = 0.0;  // NaN when none is compared
};
// The experiment's read visits (amplitude sweeps) against a balance curve.
BalanceAgreement CompareWithBalance(const std::vector<SineReading>& experiment,
                                    const BalanceCurve& curve);

// A stepped-sine map's readings on its grid: frequency-major (the frequencies increasing, the
// rows in SteppedSineSetup::rows_a's order), each cell's rising and falling visit (the top of a
// ladder is visited once: its falling visit is the rising one).
struct SineMapGrid {
  std::vector<double> frequencies_hz;                          // increasing
  std::vector<double> amplitudes_a;                            // rows_a
  std::vector<const SineReading*> up, down;                    // per cell, nullptr: not visited
  std::vector<int> up_codes, down_codes;                       // the class per cell, −1: not read
  std::vector<double> up_half_range_rad, down_half_range_rad;  // NaN: not read
  std::vector<bool> differ;  // both read, two visits, and ReadingsDiffer
  int cells_compared = 0;    // cells read both ways on two visits
  int cells_that_differ = 0;
};
// The pointers point into `readings`.
SineMapGrid GridOfMap(const std::vector<SineReading>& readings, const SteppedSineSetup& setup,
                      double tolerance_rad);

// A simulated period map's cells (one a row): the class at the cell nearest (f, Im), f scaled by
// the largest frequency and Im by the largest amplitude (each at least 1e-12), of cells equally
// near the first; −1 without cells. MakeSimulatedMapCells sets the scales.
struct SimulatedMapCells {
  std::vector<double> frequency_hz, amplitude_a, period_code;
  double f_span = 1.0, a_span = 1.0;  // the distance's scales (1 without cells)
  [[nodiscard]] int At(double f_hz, double im_a) const;
};
SimulatedMapCells MakeSimulatedMapCells(std::vector<double> frequency_hz,
                                        std::vector<double> amplitude_a,
                                        std::vector<double> period_code);
// Classes coarsened to what a measurement of 16 periods can tell: at rest (0), period 1 (1),
// periods 2–10 (2), longer or chaotic (3); −1 stays.
int CoarseClass(int code);
// The map's cells read rising against the simulated map's class there.
struct MapAgreement {
  int cells_compared = 0;
  int same_rising = 0, same_falling = 0;                         // the same class
  int coarse_rising = 0, coarse_falling = 0, coarse_either = 0;  // the same coarse class
  // k of the compared cells, NaN when none is compared.
  [[nodiscard]] double Share(int k) const;
};
MapAgreement CompareWithSimulatedMap(const SineMapGrid& grid, const SimulatedMapCells& map);

}  // namespace magpend
