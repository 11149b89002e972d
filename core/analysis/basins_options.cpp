// basins_options.cpp: the basin options' defaults and checks.
// Apart from the computation so that the spec side links it without the solvers.
#include "core/analysis/basins.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>
#include <string>

namespace magpend {

BasinOptions::BasinOptions() {
  // Trajectories with |θ̇0| up to 10 rad/s swing beyond ±π; the wells are found on ±2π.
  equilibria.theta_min_rad = -2 * std::numbers::pi;
  equilibria.theta_max_rad = 2 * std::numbers::pi;
  equilibria.grid_points = 40001;
}

bool BasinOptions::IsValid(std::string* why) const {
  std::ostringstream ss;
  std::string sub;
  if (!(theta_max_rad > theta_min_rad) || !(velocity_max_rad_per_s > velocity_min_rad_per_s)) {
    ss << "grid ranges must satisfy min < max";
  } else if (theta_count < 2 || velocity_count < 2) {
    ss << "theta_count and velocity_count must be >= 2";
  } else if (!(step_s > 0 && step_s < 1)) {
    ss << "step_s = " << step_s << " must be in (0, 1)";
  } else if (check_steps < 1) {
    ss << "check_steps = " << check_steps << " must be >= 1";
  } else if (!(max_time_s > 0) || !(reference_time_s > 0)) {
    ss << "max_time_s and reference_time_s must be > 0";
  } else if (exit_check_sample < 0 || reference_sample < 0) {
    ss << "sample sizes must be >= 0";
  } else if (method == StepMethod::kDopri5 &&
             !(check_interval_s > 0 && check_interval_s <= max_time_s)) {
    ss << "check_interval_s = " << check_interval_s << " must be in (0, max_time_s]";
  } else if (method == StepMethod::kDopri5 && !control.IsValid(&sub)) {
    ss << "control." << sub;
  } else if (!equilibria.IsValid(&sub)) {
    ss << "equilibria." << sub;
  } else if (!reference_solver.IsValid(&sub)) {
    ss << "reference_solver." << sub;
  }
  if (ss.str().empty()) return true;
  if (why != nullptr) *why = ss.str();
  return false;
}

}  // namespace magpend
