// curves_spec.cpp: the spec side of the curves of folds and period doublings kinds: how each reads
// its keys, cuts the quick profile, names its tables and estimates its cost. It needs no solver:
// the spec fuzzer links it alone.
#include "pipeline/kinds/curves.hpp"

#include <algorithm>
#include <cmath>

#include "core/analysis/tables.hpp"
#include "pipeline/kinds/orbits.hpp"
#include "pipeline/spec/read_options.hpp"
#include "pipeline/spec/spec.hpp"

namespace magpend {

using spec_detail::MapReader;
using spec_detail::Range;

namespace {

constexpr double kMaxFrequency = 1e3, kMaxAmplitude = 10.0;

std::array<double, 2> ReadBox(MapReader& m, const std::string& key, Range r,
                              std::array<double, 2> v) {
  MapReader b = m.TakeMap(key);
  v[0] = b.RequireNumber("from", r).value_or(v[0]);
  v[1] = b.RequireNumber("to", r).value_or(v[1]);
  if (b.present() && !(v[1] > v[0])) b.Error("to", "to must exceed from");
  b.Finish();
  return v;
}

}  // namespace

BifurcationCurvesAnalysis BifurcationCurvesAnalysis::Read(MapReader& m, const ExperimentSpec&) {
  BifurcationCurvesAnalysis a;
  a.frequency_hz = ReadBox(m, "frequency_hz", Range{0, kMaxFrequency, true}, a.frequency_hz);
  a.amplitude_a = ReadBox(m, "amplitude_a", Range{0, kMaxAmplitude}, a.amplitude_a);
  const std::array<double, 2> state = spec_detail::ReadState(m, "initial_state", {0.57, 5.0});
  a.search.max_period = 1;
  a.search.search_periods = 24;
  ReadOrbitSearch(m, &a.search);
  const YAML::Node seeds = m.TakeNode("seeds");
  if (!seeds.IsDefined()) m.Error("seeds", "required list of seeds is missing");
  if (seeds.IsDefined() && (!seeds.IsSequence() || seeds.size() == 0))
    m.Error("seeds", "expected a list of {frequency_hz, amplitude_a, period}");
  for (std::size_t k = 0; seeds.IsSequence() && k < seeds.size() && k < 64; ++k) {
    MapReader s(seeds[k], m.path() + ".seeds[" + std::to_string(k) + "]", m.diagnostics());
    CurveSeed seed;
    seed.frequency_hz =
        s.RequireNumber("frequency_hz", Range{0, kMaxFrequency, true}).value_or(1.0);
    seed.amplitude_a = s.RequireNumber("amplitude_a", Range{0, kMaxAmplitude}).value_or(1.0);
    seed.period = a.search.only_period > 0 ? a.search.only_period : 1;
    if (auto v = s.TakeInteger("period", 1, kMaxOrbitPeriod)) seed.period = int(*v);
    seed.initial_state = spec_detail::ReadState(s, "initial_state", state);
    if (!(seed.frequency_hz >= a.frequency_hz[0] && seed.frequency_hz <= a.frequency_hz[1]))
      s.Error("frequency_hz", "the seed lies outside the box's frequency_hz range");
    if (!(seed.amplitude_a >= a.amplitude_a[0] && seed.amplitude_a <= a.amplitude_a[1]))
      s.Error("amplitude_a", "the seed lies outside the box's amplitude_a range");
    for (std::size_t j = 0; j < a.seeds.size(); ++j)
      if (a.seeds[j].frequency_hz == seed.frequency_hz &&
          a.seeds[j].amplitude_a == seed.amplitude_a && a.seeds[j].period == seed.period)
        s.Error("frequency_hz", "the same seed as seeds[" + std::to_string(j) +
                                    "] (frequency, amplitude and period): it would trace the "
                                    "same curve twice");
    s.Finish();
    a.seeds.push_back(seed);
  }
  if (seeds.IsSequence() && seeds.size() > 64) m.Error("seeds", "at most 64 seeds");
  ContinuationOptions& o = a.options;
  o.initial_step = m.TakeNumber("initial_step", o.initial_step, Range{0, 10, true});
  o.max_step = m.TakeNumber("max_step", o.max_step, Range{0, 10, true});
  if (!(o.min_step <= o.initial_step && o.initial_step <= o.max_step))
    m.Error("initial_step", "steps must satisfy min_step <= initial_step <= max_step");
  if (auto v = m.TakeInteger("max_points", 2, 100000)) o.max_points = int(*v);
  CurveOptions& c = a.curve;
  c.initial_step = m.TakeNumber("curve_initial_step", c.initial_step, Range{0, 10, true});
  c.max_step = m.TakeNumber("curve_max_step", c.max_step, Range{0, 10, true});
  if (!(c.min_step <= c.initial_step && c.initial_step <= c.max_step))
    m.Error("curve_initial_step",
            "steps must satisfy min_step <= curve_initial_step <= curve_max_step");
  if (auto v = m.TakeInteger("curve_max_points", 2, 100000)) c.max_points = int(*v);
  if (auto v = m.TakeInteger("max_curves", 1, 100)) a.max_curves = int(*v);
  if (auto v = m.TakeString("over", 100)) {
    if (!spec_detail::ValidId(*v))
      m.Error("over", "'" + *v + "' is not an experiment id");
    else
      a.over = *v;
  }
  return a;
}

void BifurcationCurvesAnalysis::Quick() {
  search.transient_periods = std::min(search.transient_periods, 100);
  options.max_points = std::min(options.max_points, 60);
  curve.max_points = std::min(curve.max_points, 30);
  max_curves = std::min(max_curves, 4);
  search.shooting.samples_per_period = std::min(search.shooting.samples_per_period, 64);
}

std::vector<TableSchema> BifurcationCurvesAnalysis::Tables(const BifurcationCurvesAnalysis&) {
  return {tables::kCurvePoints, tables::kCurveStarts};
}

Cost BifurcationCurvesAnalysis::Estimate(const ExperimentSpec&) const {
  // The slowest drive period in the box; per branch point about 4 corrector iterations with the
  // variational equation (≈ 3 times the state's work) and one more for ∂F/∂p; per curve point
  // the Jacobian (4 shots with the variational equation) and about 3 corrector shots.
  const double period = 1.0 / std::max(frequency_hz[0], 1e-3);
  const int n = std::max(1, search.only_period);
  double seconds = 0.0;
  for (const CurveSeed& s : seeds) {
    seconds += (search.transient_periods + search.search_periods) / s.frequency_hz;
    seconds += 2.0 * options.max_points * (4.0 * 3.0 + 1.0) * s.period * period;
  }
  seconds += 2.0 * max_curves * curve.max_points * 7.0 * 3.0 * n * period;
  const double points =
      double(seeds.size()) * 2 * options.max_points + 2.0 * max_curves * curve.max_points;
  return {.steps = Cost::AdaptiveSteps(seconds, 0.0),
          .bytes = Cost::TableBytes(points, 15),
          .what = Cost::Num(double(seeds.size())) + " seed branches and up to " +
                  Cost::Num(max_curves) + " curves of " + Cost::Num(curve.max_points) +
                  " points each way"};
}

}  // namespace magpend
