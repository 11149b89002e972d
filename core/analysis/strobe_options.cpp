// strobe_options.cpp: the stroboscope options' checks.
// Apart from the computation so that the spec side links it without the solvers.
#include "core/analysis/strobe.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>
#include <string>

namespace magpend {

bool StrobeOptions::IsValid(std::string* why) const {
  std::ostringstream ss;
  // Written as !(in range) so that NaN fails.
  if (!(transient_periods >= 0 && std::isfinite(transient_periods))) {
    ss << "transient_periods = " << transient_periods << " must be finite and >= 0";
  } else if (max_period < 1 || max_period > 10) {
    ss << "max_period = " << max_period << " must be in 1..10";
  } else if (sample_periods <= max_period) {
    // With sample_periods <= n no pair strobe[k], strobe[k+n] exists and period n would be
    // claimed without evidence.
    ss << "sample_periods = " << sample_periods << " must exceed max_period = " << max_period;
  } else if (!(tolerance_rad > 0 && std::isfinite(tolerance_rad))) {
    ss << "tolerance_rad = " << tolerance_rad << " must be finite and > 0";
  } else if (!(velocity_scale_s >= 0 && std::isfinite(velocity_scale_s))) {
    ss << "velocity_scale_s = " << velocity_scale_s << " must be finite and >= 0";
  } else if (!(still_threshold_rad >= 0 && std::isfinite(still_threshold_rad))) {
    ss << "still_threshold_rad = " << still_threshold_rad << " must be finite and >= 0";
  } else if (samples_per_period < 0) {
    ss << "samples_per_period = " << samples_per_period << " must be >= 0";
  } else {
    std::string solver_why;
    if (!solver.IsValid(&solver_why)) ss << "solver." << solver_why;
  }
  if (ss.str().empty()) return true;
  if (why != nullptr) *why = ss.str();
  return false;
}

}  // namespace magpend
