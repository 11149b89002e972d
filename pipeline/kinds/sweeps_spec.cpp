// sweeps_spec.cpp: the spec side of the period maps and basins kinds: how each reads its keys, cuts
// the quick profile, names its tables and estimates its cost. It needs no solver: the spec fuzzer
// links it alone.
#include "pipeline/kinds/sweeps.hpp"

#include <algorithm>
#include <cmath>

#include "core/analysis/tables.hpp"
#include "pipeline/spec/read_options.hpp"
#include "pipeline/spec/spec.hpp"

namespace magpend {

using spec_detail::MapReader;
using spec_detail::Range;

// --- period map --------------------------------------------------------------------------------

PeriodMapAnalysis PeriodMapAnalysis::Read(MapReader& m, const ExperimentSpec&) {
  using namespace spec_detail;
  PeriodMapAnalysis a;
  PeriodMapOptions& o = a.options;
  ReadAxis(m.TakeMap("frequency_hz"), Range{0, 1e3, true}, 100000, &o.frequency_from_hz,
           &o.frequency_to_hz, &o.frequency_count);
  ReadAxis(m.TakeMap("amplitude_a"), Range{0, 10}, 100000, &o.amplitude_from_a, &o.amplitude_to_a,
           &o.amplitude_count);
  o.initial_state = ReadState(m, "initial_state", o.initial_state);
  o.shifted_initial_state = ReadState(m, "shifted_initial_state", o.shifted_initial_state);
  StrobeCellsOptions& e = o.engine;
  if (auto v = m.TakeInteger("transient_periods", 0, 10000000)) e.transient_periods = int(*v);
  if (auto v = m.TakeInteger("sample_periods", 2, 100000)) e.sample_periods = int(*v);
  ReadStrobeCellsStepping(m, &e);
  o.classify.tolerance_rad =
      m.TakeNumber("tolerance_rad", o.classify.tolerance_rad, Range{0, 1, true});
  o.classify.still_threshold_rad =
      m.TakeNumber("still_threshold_rad", o.classify.still_threshold_rad, Range{0, 1});
  o.classify.velocity_scale_s =
      m.TakeNumber("velocity_scale_s", o.classify.velocity_scale_s, Range{0, 10});
  e.velocity_scale_s = o.classify.velocity_scale_s;
  o.classify.transient_periods = e.transient_periods;
  o.classify.sample_periods = e.sample_periods;
  if (auto v = m.TakeInteger("sensitivity_sample", 0, 1000000)) o.sensitivity_sample = int(*v);
  if (auto v = m.TakeInteger("reference_sample", 0, 100000)) o.reference_sample = int(*v);
  if (auto v = m.TakeInteger("threads", 0, 1024)) o.threads = static_cast<int>(*v);
  if (auto v = m.TakeInteger("tile_cells", 1, 100000)) o.tile_cells = static_cast<int>(*v);
  if (auto v = m.TakeInteger("settle_cap_periods", 0, 1000000))
    o.settle_cap_periods = static_cast<int>(*v);
  ReadMapClaims(m, &a.small_amplitude_a, &a.sensitive_above_hz);
  std::string why;
  // Axis errors are reported by ReadAxis already.
  const bool axes =
      o.frequency_to_hz > o.frequency_from_hz && o.amplitude_to_a > o.amplitude_from_a;
  if (axes && !o.IsValid(&why)) m.Error("sample_periods", why);
  return a;
}

Cost PeriodMapAnalysis::Estimate(const ExperimentSpec&) const {
  const PeriodMapOptions& o = options;
  const StrobeCellsOptions& e = o.engine;
  const double periods = static_cast<double>(e.transient_periods) + e.sample_periods;
  // Steps per cell, summed over the frequency axis. RK4: at least steps_per_period per period, and
  // no step longer than max_step_s (slow drives need many). dopri5: its tolerance's rate, at
  // least 8 steps a period (EstimatedStepsPerPeriod).
  const bool adaptive = e.method == StepMethod::kDopri5;
  double per_amplitude = 0.0;
  for (int k = 0; k < o.frequency_count; ++k) {
    const double f = o.frequency_from_hz + (o.frequency_to_hz - o.frequency_from_hz) * k /
                                               std::max(1, o.frequency_count - 1);
    per_amplitude += periods * EstimatedStepsPerPeriod(f, e);
  }
  const double cells = static_cast<double>(o.frequency_count) * o.amplitude_count;
  const double per_cell = per_amplitude / std::max(1, o.frequency_count);
  // The sensitivity variants (five, one with a doubled transient) and the SUNDIALS reference.
  const double checks = o.sensitivity_sample * 6.0 * per_cell +
                        o.reference_sample * Cost::AdaptiveSteps(periods / o.frequency_from_hz, 0);
  // The attractor map: at worst every cell again with the long transient.
  const double settle =
      o.settle_cap_periods > 0
          ? per_amplitude * o.amplitude_count * (o.settle_cap_periods + e.sample_periods) / periods
          : 0.0;
  return {
      .steps = per_amplitude * o.amplitude_count + checks + settle,
      .bytes = cells * 40.0 + Cost::TableBytes(cells, 7),
      .what = Cost::Num(cells) + " cells × " + Cost::Num(periods) + " periods × " +
              Cost::Num(per_cell / std::max(1.0, periods)) +
              (adaptive ? " dopri5 steps (mean, at kernel_rtol " + Cost::Num(e.control.rtol) + ")"
                        : " RK4 steps (mean)") +
              (o.settle_cap_periods > 0 ? ", and the attractor map's settling, at most " +
                                              Cost::Num(o.settle_cap_periods) + " periods a cell"
                                        : "")};
}

void PeriodMapAnalysis::Quick() {
  PeriodMapOptions& o = options;
  o.frequency_count = std::min(o.frequency_count, 36);
  o.amplitude_count = std::min(o.amplitude_count, 36);
  o.engine.transient_periods = std::min(o.engine.transient_periods, 100);
  o.engine.sample_periods = std::min(o.engine.sample_periods, 2 * o.engine.max_period + 4);
  o.sensitivity_sample = std::min(o.sensitivity_sample, 24);
  o.reference_sample = std::min(o.reference_sample, 4);
  if (o.settle_cap_periods > 0) {  // an attractor map: every unclassified cell runs again
    o.frequency_count = std::min(o.frequency_count, 24);
    o.amplitude_count = std::min(o.amplitude_count, 24);
    o.settle_cap_periods =
        std::max(o.engine.transient_periods + 1, std::min(o.settle_cap_periods, 1000));
  }
}

std::vector<TableSchema> PeriodMapAnalysis::Tables(const PeriodMapAnalysis& a) {
  if (a.options.settle_cap_periods > 0)
    return {tables::kPeriodMap, tables::kPeriodMapReference, tables::kAttractorMap};
  return {tables::kPeriodMap, tables::kPeriodMapReference};
}

// --- basins --------------------------------------------------------------------------------------

BasinsAnalysis BasinsAnalysis::Read(MapReader& m, const ExperimentSpec&) {
  using namespace spec_detail;
  BasinsAnalysis a;
  BasinOptions& o = a.options;
  ReadAxis(m.TakeMap("theta_rad"), Range{-10 * kPi, 10 * kPi}, 100000, &o.theta_min_rad,
           &o.theta_max_rad, &o.theta_count);
  ReadAxis(m.TakeMap("velocity_rad_per_s"), Range{-1000, 1000}, 100000, &o.velocity_min_rad_per_s,
           &o.velocity_max_rad_per_s, &o.velocity_count);
  o.step_s = m.TakeNumber("step_s", o.step_s, Range{0, 0.1, true});
  if (auto v = m.TakeInteger("check_steps", 1, 100000)) o.check_steps = static_cast<int>(*v);
  ReadKernelMethod(m, &o.method, &o.control);
  o.check_interval_s = m.TakeNumber("check_interval_s", o.check_interval_s, Range{0, 1e5, true});
  o.max_time_s = m.TakeNumber("max_time_s", o.max_time_s, Range{0, 1e5, true});
  if (auto v = m.TakeBool("energy_exit")) o.energy_exit = *v;
  if (auto v = m.TakeBool("use_symmetry")) o.use_symmetry = *v;
  if (auto v = m.TakeInteger("exit_check_sample", 0, 1000000)) o.exit_check_sample = int(*v);
  if (auto v = m.TakeInteger("reference_sample", 0, 100000)) o.reference_sample = int(*v);
  o.reference_time_s = m.TakeNumber("reference_time_s", o.reference_time_s, Range{0, 1e5, true});
  if (auto v = m.TakeInteger("threads", 0, 1024)) o.threads = static_cast<int>(*v);
  std::string why;
  const bool axes =
      o.theta_max_rad > o.theta_min_rad && o.velocity_max_rad_per_s > o.velocity_min_rad_per_s;
  if (axes && !o.IsValid(&why)) m.Error("step_s", why);
  return a;
}

Cost BasinsAnalysis::Estimate(const ExperimentSpec& s) const {
  const BasinOptions& o = options;
  const double cells = static_cast<double>(o.theta_count) * o.velocity_count;
  // At most: every cell to max_time_s (the energy exit ends most of them early).
  const bool adaptive = o.method == StepMethod::kDopri5;
  const double per_cell = adaptive ? o.max_time_s * EstimatedStepsPerSecond(o.control)
                                   : std::ceil(o.max_time_s / o.step_s);
  const bool times = std::find(s.tables.begin(), s.tables.end(), "capture_times") != s.tables.end();
  return {.steps = (cells + o.exit_check_sample) * per_cell +
                   o.reference_sample * Cost::AdaptiveSteps(o.reference_time_s, 0),
          .bytes = cells * 8.0 + Cost::TableBytes(cells, 3) * (times ? 2 : 1),
          .what = Cost::Num(cells) + " cells × at most " + Cost::Num(per_cell) +
                  (adaptive ? " dopri5 steps (at kernel_rtol " + Cost::Num(o.control.rtol) +
                                  ", kernel_max_step_s " + Cost::Num(o.control.max_step_s) + ")"
                            : " RK4 steps")};
}

void BasinsAnalysis::Quick() {
  options.theta_count = std::min(options.theta_count, 120);
  options.velocity_count = std::min(options.velocity_count, 120);
  options.exit_check_sample = std::min(options.exit_check_sample, 24);
  options.reference_sample = std::min(options.reference_sample, 4);
  options.reference_time_s = std::min(options.reference_time_s, 20.0);
}

std::vector<TableSchema> BasinsAnalysis::Tables(const BasinsAnalysis&) {
  return {tables::kBasins, tables::kBasinEquilibria, tables::kCaptureTimes};
}

}  // namespace magpend
