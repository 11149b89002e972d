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
#include <functional>
#include <limits>
#include <memory>
#include <string>
#include <vector>

#include "core/analysis/lyapunov.hpp"
#include "core/analysis/strobe.hpp"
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

struct BifurcationBranch {
  std::string mode;                      // "fixed", "up" or "down"
  std::vector<BifurcationPoint> points;  // in increasing parameter order for every mode
};

struct BifurcationResult {
  bool ok = true;
  std::string message;  // why not ok; individual failed points do not fail the diagram
  std::vector<BifurcationBranch> branches;
  int failed_points = 0;
};

// The parameter values of a sweep, evenly spaced from `from` to `to`.
std::vector<double> SweepValues(const BifurcationOptions& options);

BifurcationResult Bifurcation(const SystemAt& at, const BifurcationOptions& options);

}  // namespace magpend
