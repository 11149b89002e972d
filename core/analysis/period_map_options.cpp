// period_map_options.cpp: the period map options' defaults and checks.
// Apart from the computation so that the spec side links it without the solvers.
#include "core/analysis/period_map.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>
#include <string>

namespace magpend {

PeriodMapOptions::PeriodMapOptions() {
  classify.transient_periods = engine.transient_periods;
  classify.sample_periods = engine.sample_periods;
}

bool PeriodMapOptions::IsValid(std::string* why) const {
  std::ostringstream ss;
  std::string sub;
  if (!(frequency_from_hz > 0 && frequency_to_hz > frequency_from_hz &&
        std::isfinite(frequency_to_hz))) {
    ss << "frequencies [" << frequency_from_hz << ", " << frequency_to_hz
       << "] Hz must satisfy 0 < from < to";
  } else if (!(amplitude_from_a >= 0 && amplitude_to_a > amplitude_from_a &&
               std::isfinite(amplitude_to_a))) {
    ss << "amplitudes [" << amplitude_from_a << ", " << amplitude_to_a
       << "] A must satisfy 0 <= from < to";
  } else if (frequency_count < 2 || amplitude_count < 2) {
    ss << "frequency_count and amplitude_count must be >= 2";
  } else if (tile_cells < 1) {
    ss << "tile_cells = " << tile_cells << " must be >= 1";
  } else if (sensitivity_sample < 0 || reference_sample < 0) {
    ss << "sample sizes must be >= 0";
  } else if (!engine.IsValid(&sub)) {
    ss << "engine." << sub;
  } else if (!reference_solver.IsValid(&sub)) {
    ss << "reference_solver." << sub;
  } else if (settle_cap_periods != 0 && settle_cap_periods <= engine.transient_periods) {
    ss << "settle_cap_periods = " << settle_cap_periods << " must exceed the transient's periods ("
       << engine.transient_periods << ") or be 0";
  }
  if (ss.str().empty()) return true;
  if (why != nullptr) *why = ss.str();
  return false;
}

}  // namespace magpend
