// strobe_cells_options.cpp: the strobe-cell engine's options: step control, checks, steps per
// period. Apart from the computation so that the spec side links it without the solvers.
#include "core/ensemble/strobe_cells.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>
#include <string>

namespace magpend {

bool StepControl::IsValid(std::string* why) const {
  const auto fail = [&](const char* m) {
    if (why != nullptr) *why = m;
    return false;
  };
  if (!(rtol > 0 && rtol < 1)) return fail("rtol must be in (0, 1)");
  if (!(atol > 0)) return fail("atol must be > 0");
  if (!(max_step_s > 0)) return fail("max_step_s must be > 0");
  if (!(first_step_s > 0)) return fail("first_step_s must be > 0");
  if (!(min_step_s > 0 && min_step_s < first_step_s))
    return fail("min_step_s must be > 0 and below first_step_s");
  if (!(safety > 0 && safety <= 1)) return fail("safety must be in (0, 1]");
  if (!(min_factor > 0 && min_factor < 1)) return fail("min_factor must be in (0, 1)");
  if (!(max_factor > 1)) return fail("max_factor must be > 1");
  return true;
}

bool StrobeCellsOptions::IsValid(std::string* why) const {
  std::ostringstream ss;
  if (transient_periods < 0) {
    ss << "transient_periods = " << transient_periods << " must be >= 0";
  } else if (max_period < 1 || max_period > 10) {
    ss << "max_period = " << max_period << " must be in 1..10";
  } else if (sample_periods <= max_period) {
    ss << "sample_periods = " << sample_periods << " must exceed max_period = " << max_period;
  } else if (steps_per_period < 8) {
    ss << "steps_per_period = " << steps_per_period << " must be >= 8";
  } else if (!(max_step_s > 0 && std::isfinite(max_step_s))) {
    ss << "max_step_s = " << max_step_s << " must be finite and > 0";
  } else if (!(exit_tolerance_rad > 0 && std::isfinite(exit_tolerance_rad))) {
    ss << "exit_tolerance_rad = " << exit_tolerance_rad << " must be finite and > 0";
  } else if (exit_repeats < 2) {
    ss << "exit_repeats = " << exit_repeats << " must be >= 2";
  } else if (!(divergence_rad > 0)) {
    ss << "divergence_rad = " << divergence_rad << " must be > 0";
  } else if (std::string w; !control.IsValid(&w)) {
    ss << "step control: " << w;
  }
  if (ss.str().empty()) return true;
  if (why != nullptr) *why = ss.str();
  return false;
}

int StepsPerPeriod(double frequency_hz, const StrobeCellsOptions& options) {
  const double needed = std::ceil(1.0 / (frequency_hz * options.max_step_s) - 1e-9);
  return std::max(options.steps_per_period, static_cast<int>(needed));
}

double EstimatedStepsPerSecond(const StepControl& control) {
  return std::max(1e3 * std::pow(1e-7 / control.rtol, 0.2), 1.0 / control.max_step_s);
}

double EstimatedStepsPerPeriod(double frequency_hz, const StrobeCellsOptions& options) {
  if (options.method == StepMethod::kRk4) return StepsPerPeriod(frequency_hz, options);
  return std::max(8.0, EstimatedStepsPerSecond(options.control) / frequency_hz);
}

}  // namespace magpend
