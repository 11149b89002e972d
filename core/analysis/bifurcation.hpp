// bifurcation.hpp: bifurcation diagrams of a periodically forced system over one parameter.
//
// For each parameter value the system is integrated for a transient and a sampled window of drive
// periods (Stroboscope); the diagram's points are the local maxima of θ in the window, found as
// events of the integrator (θ̇ crossing zero downwards), not as sample maxima; each value also gets
// its stroboscopic period code and, optionally, the largest Lyapunov exponent continued from the
// window's end. Three branches: "fixed" (every value from the same initial state), "up" (values in
// increasing order, each run starting from the previous run's final state) and "down" (the same in
// decreasing order), so hysteresis and coexisting attractors show as disagreement between branches.
// Values of the fixed branch are computed in parallel; the two continued branches are sequential
// chains run beside them, all on the thread pool (RunParallel). Each value's arithmetic depends
// only on its inputs, so results do not depend on the thread count. An exception thrown while
// computing (by `at`, say) is rethrown by Bifurcation once every worker has stopped.
//
//   auto at = [&](double f) { return SweptSystem{MakePendulum(f), 1.0 / f}; };
//   BifurcationResult r = Bifurcation(at, BifurcationOptions{});   //
//   r.branches[0].points[k].maxima_rad
#pragma once

#include <array>
#include <cstdint>
#include <functional>
#include <limits>
#include <memory>
#include <string>
#include <vector>

#include "core/analysis/lyapunov.hpp"
#include "core/analysis/strobe.hpp"
#include "core/ensemble/strobe_cells.hpp"
#include "core/model/pendulum.hpp"
#include "core/solve/ode.hpp"

namespace magpend {

// The system at one parameter value and its drive period.
struct SweptSystem {
  std::shared_ptr<const OdeSystem> system;
  double drive_period_s = 1.0;
};
using SystemAt = std::function<SweptSystem(double value)>;

struct BifurcationOptions {
  double from = 0.2;  // first parameter value
  double to = 7.0;    // last parameter value, > from
  int count = 1000;   // values, >= 2 ("very small steps")
  std::array<double, 2> initial_state = {
      0.57, 5.0};              // (θ rad, θ̇ rad/s) of the fixed branch and of each chain's start
  bool fixed = true;           // compute the fixed-initial-state branch
  bool continued_up = true;    // compute the increasing continued branch
  bool continued_down = true;  // compute the decreasing continued branch
  bool lyapunov = true;        // largest exponent at every value
  int lyapunov_periods = 64;   // accumulation periods after the window, >= 1
  StrobeOptions strobe;        // transient, window, tolerances, solver
  int threads = 0;             // worker threads, 0 = hardware concurrency
  // The ensemble engine (EnsembleBifurcation): the method (RK4 with steps per period and step
  // bound, or dopri5 with engine.control's tolerances), early exit, scalar baseline; its transient
  // and window are strobe's (transient rounded up to whole periods).
  StrobeCellsOptions engine = DefaultSweepEngine();
  // Its check: this many values per branch (seeded) rerun through SUNDIALS from the same state.
  int reference_sample = 12;
  IntegratorOptions reference_solver;  // rtol 1e-10, atol 1e-12 (integrator.hpp defaults)
  double maxima_tolerance_rad = 1e-3;  // periodic values: maxima agree within this, rad
  // λ of the ensemble engine: on the sweep's steps (its method) with the tangent from the equation
  // of motion's derivatives (LaneLyapunov), or through SUNDIALS (LyapunovAfterStrobe) when false;
  // with a tolerance > 0 the accumulation is extended until it converges (up to the cap).
  bool lyapunov_on_kernel = true;
  double lyapunov_tolerance_per_s = 0.0;
  int lyapunov_max_periods = 4096;
  std::uint64_t seed = 1;
  // A continued chain that ends a value at rest on θ = 0 (|θ|, |θ̇| below 1e-9) starts the next
  // value this far from it in θ, as a rig's noise would put it: in phase with equal currents
  // θ = 0 is an equilibrium for every value, exactly, and a chain that reached it stayed there
  // after it turned unstable (Fig 14's increasing branches). 0: no kick. >= 0.
  double rest_kick_rad = 1e-6;
  static StrobeCellsOptions DefaultSweepEngine();
  bool IsValid(std::string* why) const;
};

struct BifurcationPoint {
  double value = 0.0;
  bool ok = true;
  std::string message;             // why not ok (the solver's flag)
  int period_code = -1;            // 0 none, 1..10, 11 > 10 or chaotic, -1 failed
  std::vector<double> maxima_rad;  // local maxima of θ in the sampled window
  double amplitude_rad = 0.0;      // (max θ − min θ)/2 in the window
  double lyapunov_per_s = std::numeric_limits<double>::quiet_NaN();  // NaN when not computed
  std::array<double, 2> final_state = {0.0, 0.0};
};

// The start of a continued chain's next value: its last state, kicked off an exact rest at θ = 0
// by rest_kick_rad.
std::array<double, 2> NextChainStart(const std::array<double, 2>& final_state,
                                     const BifurcationOptions& options);

struct BifurcationBranch {
  std::string mode;                      // "fixed", "up" or "down"
  std::vector<BifurcationPoint> points;  // in increasing parameter order for every mode
};

// The ensemble sweep against SUNDIALS on a seeded sample of values (EnsembleBifurcation).
struct SweepReferenceRow {
  std::string mode;  // branch
  double value = 0.0;
  int code = -1, reference_code = -1;
  double maxima_difference_rad = -1;  // both periodic of one class: max distance between the two
                                      // sets of maxima (each to the nearest of the other); else -1
  double closure_rad = -1;  // periodic: n SUNDIALS periods from the ensemble's final state; else -1
};
struct SweepReference {
  int compared = 0, same_class = 0;
  int periodic_compared = 0, maxima_agree = 0;  // same periodic class; maxima within tolerance
  double max_maxima_difference_rad = 0.0;
  int cycles_checked = 0, cycles_closed = 0;  // closure within the classification tolerance
  double max_closure_rad = 0.0;
  double seconds = 0.0;
  std::vector<SweepReferenceRow> rows;
};

struct BifurcationResult {
  bool ok = true;
  std::string message;  // why not ok; individual failed points do not fail the diagram
  std::vector<BifurcationBranch> branches;
  int failed_points = 0;
  // How it was computed.
  std::string engine = "sundials";  // "sundials" or "ensemble"
  std::string target;               // ensemble: SIMD target
  std::string method;               // ensemble: "rk4" or "dopri5" (StepMethodName)
  double accepted_steps = 0.0;      // ensemble: steps of the sweep (λ and reference excluded)
  double rejected_steps = 0.0;      // ensemble, dopri5: rejected steps of the sweep
  int lanes = 1, threads = 1;
  double sweep_seconds = 0.0;     // wall time of the sweep (ensemble: λ included, overlapped)
  double lyapunov_seconds = 0.0;  // ensemble: thread seconds spent on λ
  SweepReference reference;       // ensemble only
};

// A sweep of the sinusoidally driven pendulum: the value is the frequency (i1 = A1 sin ωt, i2 =
// A2 sin(ωt − φ)) or the amplitude Im1 = Im2 at the fixed frequency.
struct PendulumSweep {
  ModelKind kind = ModelKind::kCharges;
  PendulumParameters parameters;
  bool by_frequency = true;
  double amplitude_1_a = 1.0, amplitude_2_a = 1.0, frequency_hz = 1.0, phase_rad = 0.0;
  // (A1, A2, f) at a value.
  [[nodiscard]] std::array<double, 3> At(double value) const;
};

// The parameter values of a sweep, evenly spaced from `from` to `to`.
std::vector<double> SweepValues(const BifurcationOptions& options);

BifurcationResult Bifurcation(const SystemAt& at, const BifurcationOptions& options);

// The same diagram on the ensemble integrator (RunSweptLanes): the fixed branch's values as
// lanes, the continued chains advanced beside them (each value of a chain starts from the chain's
// previous final state, one value per round), maxima from the steps' Hermite interpolants, the
// maps' early exit and classification; λ from each value's final state (LaneLyapunov, or
// SUNDIALS' LyapunovAfterStrobe); then the reference check (result.reference).
BifurcationResult EnsembleBifurcation(const PendulumSweep& sweep,
                                      const BifurcationOptions& options);

// --- reading a diagram
// -----------------------------------------------------------------------------
//
//   const BranchDifference d = CompareFixedAndContinued(r.branches[0], r.branches[1]);
//   const BranchClassCounts c = CountClasses(r);   // c.period_code_counts[b][n], c.lyapunov_agree

// The values where the fixed-IC and the continued-up branch (same values, same order) differ in
// class, or in amplitude by more than 5 % of the larger + 1e-3 rad, of those where both ran.
struct BranchDifference {
  int differ = 0;
  int compared = 0;  // values where both points are ok
};
BranchDifference CompareFixedAndContinued(const BifurcationBranch& fixed,
                                          const BifurcationBranch& up);

// Per branch (in r's order) the ok values of each period code 0..11; over all branches the ok
// values with an exponent, and those whose exponent agrees with the class
// (LyapunovAgreesWithPeriod, claims.hpp).
struct BranchClassCounts {
  std::vector<std::array<int, 12>> period_code_counts;
  int lyapunov_agree = 0;
  int lyapunov_compared = 0;
};
BranchClassCounts CountClasses(const BifurcationResult& r);

}  // namespace magpend
