// quasi_static_spec.cpp: the spec side of the equilibrium ramps and small oscillations kinds: how
// each reads its keys, cuts the quick profile, names its tables and estimates its cost. It needs no
// solver: the spec fuzzer links it alone.
#include "pipeline/kinds/quasi_static.hpp"

#include <algorithm>
#include <cmath>

#include "core/analysis/tables.hpp"
#include "pipeline/kinds/experiment.hpp"
#include "pipeline/spec/read_options.hpp"
#include "pipeline/spec/spec.hpp"

namespace magpend {

using spec_detail::MapReader;
using spec_detail::Range;

// --- equilibrium_ramp ----------------------------------------------------------------------------

EquilibriumRampAnalysis EquilibriumRampAnalysis::Read(MapReader& m, const ExperimentSpec& s) {
  EquilibriumRampAnalysis a;
  if (auto p = m.TakeChoice("parameter", {"current_1_a", "current_2_a"})) a.parameter = *p;
  a.from_a = m.RequireNumber("from_a", Range{-2.8, 2.8}).value_or(a.from_a);
  a.to_a = m.RequireNumber("to_a", Range{-2.8, 2.8}).value_or(a.to_a);
  if (a.from_a == a.to_a) m.Error("to_a", "the ramp's ends must differ");
  a.ramp_s = m.TakeNumber("ramp_s", a.ramp_s, Range{0, 3600, true});
  a.hold_s = m.TakeNumber("hold_s", a.hold_s, Range{0, 600});
  a.reading.window_s = m.TakeNumber("window_s", a.reading.window_s, Range{0, 60, true});
  a.reading.jump_rad = m.TakeNumber("jump_rad", a.reading.jump_rad, Range{0, 6.3, true});
  a.reading.settle_s = m.TakeNumber("settle_s", a.reading.settle_s, Range{0, 600});
  a.reading.skip_s = a.hold_s;
  ReadProtocolSource(m, s, &a.source);
  return a;
}

void EquilibriumRampAnalysis::Quick() {
  ramp_s = std::min(ramp_s, 20.0);
  hold_s = std::min(hold_s, 3.0);
  reading.skip_s = hold_s;
}

std::vector<TableSchema> EquilibriumRampAnalysis::Tables(const EquilibriumRampAnalysis&) {
  return {tables::kRamp, tables::kRampFolds, tables::kModelEquilibria, tables::kModelPaths,
          tables::kModelFolds};
}

Cost EquilibriumRampAnalysis::Estimate(const ExperimentSpec&) const {
  const double samples = (hold_s + 2 * ramp_s) * RigBuild{}.sample_rate_hz;
  return {.steps = source.rig ? 4.0 * samples : 0.0,
          .bytes = samples * (32.0 + 80.0),
          .what = Cost::Num(samples) + " encoder samples"};
}

// --- small_oscillations --------------------------------------------------------------------------

SmallOscillationsAnalysis SmallOscillationsAnalysis::Read(MapReader& m, const ExperimentSpec& s) {
  SmallOscillationsAnalysis a;
  if (auto p = m.TakeChoice("parameter", {"current_1_a", "current_2_a"})) a.parameter = *p;
  a.from_a = m.RequireNumber("from_a", Range{-2.8, 2.8}).value_or(a.from_a);
  a.to_a = m.RequireNumber("to_a", Range{-2.8, 2.8}).value_or(a.to_a);
  if (auto v = m.TakeInteger("levels", 2, 1000)) a.levels = static_cast<int>(*v);
  a.step_s = m.TakeNumber("step_s", a.step_s, Range{0, 600, true});
  a.settle_s = m.TakeNumber("settle_s", a.settle_s, Range{0, 600});
  a.tap_a = m.TakeNumber("tap_a", a.tap_a, Range{-2.8, 2.8});
  a.tap_s = m.TakeNumber("tap_s", a.tap_s, Range{0.011, 10});
  a.decay_s = m.TakeNumber("decay_s", a.decay_s, Range{0, 600, true});
  a.fit_skip_s = m.TakeNumber("fit_skip_s", a.fit_skip_s, Range{0, 600});
  if (!(a.fit_skip_s < a.decay_s)) m.Error("fit_skip_s", "must be below decay_s");
  if (!(a.to_a > a.from_a)) m.Error("to_a", "to_a must exceed from_a");
  ReadProtocolSource(m, s, &a.source);
  return a;
}

void SmallOscillationsAnalysis::Quick() {
  levels = std::min(levels, 5);
  settle_s = std::min(settle_s, 2.0);
  decay_s = std::min(decay_s, 2.0);
}

std::vector<TableSchema> SmallOscillationsAnalysis::Tables(const SmallOscillationsAnalysis&) {
  return {tables::kDecays, tables::kDecaySamples, tables::kModelEquilibria};
}

Cost SmallOscillationsAnalysis::Estimate(const ExperimentSpec&) const {
  const double samples = (2.0 * levels - 1) * VisitLength() * RigBuild{}.sample_rate_hz;
  return {
      .steps = source.rig ? 4.0 * samples : 0.0,
      .bytes = samples * (32.0 + 80.0),
      .what = Cost::Num(2.0 * levels - 1) + " taps, " + Cost::Num(samples) + " encoder samples"};
}

}  // namespace magpend
