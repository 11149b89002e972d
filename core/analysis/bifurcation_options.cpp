// bifurcation_options.cpp: the bifurcation sweep options' checks and default engine.
// Apart from the computation so that the spec side links it without the solvers.
#include "core/analysis/bifurcation.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>
#include <string>

namespace magpend {

bool BifurcationOptions::IsValid(std::string* why) const {
  std::string w;
  if (!(to > from))
    w = "to must exceed from";
  else if (count < 2)
    w = "count = " + std::to_string(count) + " violates count >= 2";
  else if (!fixed && !continued_up && !continued_down)
    w = "at least one branch (fixed, up, down) is needed";
  else if (lyapunov_periods < 1)
    w = "lyapunov_periods must be >= 1";
  else if (threads < 0)
    w = "threads must be >= 0";
  else if (!strobe.IsValid(&w))
    w = "strobe: " + w;
  else if (reference_sample < 0)
    w = "reference_sample must be >= 0";
  else if (!(maxima_tolerance_rad > 0))
    w = "maxima_tolerance_rad must be > 0";
  else if (!(lyapunov_tolerance_per_s >= 0) || lyapunov_max_periods < lyapunov_periods)
    w = "lyapunov_tolerance_per_s must be >= 0 and lyapunov_max_periods >= lyapunov_periods";
  else if (!engine.IsValid(&w))
    w = "engine: " + w;
  else if (!(rest_kick_rad >= 0 && rest_kick_rad <= 0.1))
    w = "rest_kick_rad must be from 0 to 0.1";
  if (w.empty()) return true;
  if (why) *why = w;
  return false;
}

// RK4 by default: on Fig 8a's full 1000 values (bench_sweeps part 4) dopri5 at rtol 1e-7 took 0.58
// of RK4's time but its SUNDIALS sample agreed less (33 of 36 same class against 36 of 36; README,
// Benchmarks), so the adaptive engine is `kernel_method: dopri5` on request.
StrobeCellsOptions BifurcationOptions::DefaultSweepEngine() {
  StrobeCellsOptions e;
  e.method = StepMethod::kRk4;
  e.steps_per_period = 64;
  e.max_step_s = 1e-3;
  return e;
}

}  // namespace magpend
