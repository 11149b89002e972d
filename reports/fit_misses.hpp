// fit_misses.hpp: how far a fit's parameters miss the rig's truth, in units of their intervals,
// and what the misses show.
//
// A miss is (fitted − truth) / the half-width of the 95 % interval: within ±1 the interval covers
// the truth. A fit to logs of the rig reduced to the model itself (a rig experiment with
// as_model) is a control: there the model is exact, and its misses are estimation error alone,
// which the intervals should cover. A fit of the same model and free parameters to the full rig
// is then read against its control: where the control's intervals hold and the rig fit's do
// not, the misses are model error (the rig's richer physics absorbed into the parameters).
//
//   const FitMisses m = MissesOf(fit, entries);
//   m.inside;                            // parameters inside their intervals
//   FitMissesSentence(fit, m, entries);  // "Against the rig, 4 of 6 … model error …"
#pragma once

#include <string>
#include <vector>

#include "reports/results.hpp"

namespace magpend::report {

struct ParameterMiss {
  std::string name;     // "sigma", "offset[1]"
  double miss = 0.0;    // (value − truth) / half-width of the 95 % interval
  bool inside = false;  // the interval covers the truth
};

struct FitMisses {
  std::vector<ParameterMiss> parameters;  // the free parameters and offsets with a truth
  int inside = 0;
  bool control = false;                // every log is of the rig as the model (as_model)
  const Entry* control_fit = nullptr;  // this fit's control, when one ran
  [[nodiscard]] const ParameterMiss* Worst() const;  // the largest |miss|, nullptr when none
  // The miss of parameter or offset `name`, nullptr when it has no truth or no interval.
  [[nodiscard]] const ParameterMiss* Find(const std::string& name) const;
};

FitMisses MissesOf(const Entry& fit, const std::vector<Entry>& entries);
// One or two sentences: how the fit misses (`misses`, MissesOf the fit), and whether that is
// estimation or model error.
std::string FitMissesSentence(const Entry& fit, const FitMisses& misses,
                              const std::vector<Entry>& entries);

}  // namespace magpend::report
