// equilibria_options.cpp: the equilibrium search options' checks.
// Apart from the computation so that the spec side links it without the solvers.
#include "core/analysis/equilibria.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>
#include <string>

namespace magpend {

bool EquilibriaOptions::IsValid(std::string* why) const {
  std::ostringstream ss;
  if (!(theta_max_rad > theta_min_rad))
    ss << "theta_max_rad must exceed theta_min_rad";
  else if (grid_points < 3)
    ss << "grid_points = " << grid_points << " violates grid_points >= 3";
  else if (!(degenerate_torque_nm > 0))
    ss << "degenerate_torque_nm must be > 0";
  else if (max_iterations < 10)
    ss << "max_iterations = " << max_iterations << " violates >= 10";
  if (ss.str().empty()) return true;
  if (why) *why = ss.str();
  return false;
}

}  // namespace magpend
