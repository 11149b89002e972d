// potential_options.cpp: the potential options' checks.
// Apart from the computation so that the spec side links it without the solvers.
#include "core/analysis/potential.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>
#include <string>

namespace magpend {

bool PotentialOptions::IsValid(std::string* why) const {
  if (!(theta_max_rad > theta_min_rad)) {
    if (why) *why = "theta_max_rad must exceed theta_min_rad";
    return false;
  }
  if (points < 3) {
    if (why) *why = "points = " + std::to_string(points) + " violates points >= 3";
    return false;
  }
  return equilibria.IsValid(why);
}

}  // namespace magpend
