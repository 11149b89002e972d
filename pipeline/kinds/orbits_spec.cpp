// orbits_spec.cpp: the spec side of the periodic orbits and their continuation kinds: how each
// reads its keys, cuts the quick profile, names its tables and estimates its cost. It needs no
// solver: the spec fuzzer links it alone.
#include "pipeline/kinds/orbits.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

#include "core/analysis/tables.hpp"
#include "pipeline/spec/read_options.hpp"
#include "pipeline/spec/spec.hpp"

namespace magpend {

using spec_detail::MapReader;
using spec_detail::Range;

void ReadOrbitSearch(MapReader& m, OrbitSearchOptions* o) {
  if (auto v = m.TakeInteger("transient_periods", 0, 1000000)) o->transient_periods = int(*v);
  if (auto v = m.TakeInteger("search_periods", 2, 100000)) o->search_periods = int(*v);
  const auto max_period = m.TakeInteger("max_period", 1, kMaxOrbitPeriod);
  if (max_period) o->max_period = int(*max_period);
  o->radius = m.TakeNumber("radius", o->radius, Range{0, 100, true});
  if (auto v = m.TakeInteger("max_guesses", 1, 1000)) o->max_guesses = int(*v);
  if (auto v = m.TakeInteger("period", 1, kMaxOrbitPeriod)) o->only_period = int(*v);
  ShootingOptions& s = o->shooting;
  s.tolerance = m.TakeNumber("tolerance", s.tolerance, Range{0, 1e-2, true});
  if (auto v = m.TakeInteger("max_iterations", 1, 1000)) s.max_iterations = int(*v);
  if (auto v = m.TakeInteger("samples_per_period", 2, 4096)) s.samples_per_period = int(*v);
  s.max_residual = m.TakeNumber("max_residual", s.max_residual, Range{0, 1});
  if (auto v = m.TakeInteger("nodes_per_period", 0, kMaxNodesPerPeriod))
    s.nodes_per_period = int(*v);
  // `period` asks for that period only; a max_period given beside it must allow it.
  if (max_period && o->only_period > o->max_period)
    m.Error("period", "period " + std::to_string(o->only_period) + " exceeds max_period " +
                          std::to_string(o->max_period) +
                          ": the search looks for orbits of period 1 .. max_period; raise "
                          "max_period, lower period, or drop max_period");
  if (o->search_periods <= o->max_period)
    m.Error("search_periods", "search_periods must exceed max_period");
}

namespace {

// The guesses shot at most.
int Guesses(const OrbitSearchOptions& o) {
  return o.max_guesses_per_period > 0
             ? std::min(o.max_guesses, o.max_guesses_per_period * o.max_period)
             : o.max_guesses;
}

double Simulated(const OrbitSearchOptions& o, double period_s) {
  // The search trajectory, then each guess: about 4 Newton iterations of its period with the
  // variational equation (about 3 times the work of the state alone).
  return (o.transient_periods + o.search_periods) * period_s +
         Guesses(o) * 4.0 * 3.0 * o.max_period * period_s;
}

}  // namespace

// --- periodic_orbit ----------------------------------------------------------------------------

PeriodicOrbitAnalysis PeriodicOrbitAnalysis::Read(MapReader& m, const ExperimentSpec&) {
  PeriodicOrbitAnalysis a;
  if (auto ic = m.TakeNumberList("initial_state", 2)) a.initial_state = {(*ic)[0], (*ic)[1]};
  if (auto v = m.TakeChoice("search", {"attractor", "close_returns"})) a.search_mode = *v;
  if (a.search_mode == "close_returns") {
    // A long trajectory, every close return of each period up to a cap.
    a.search.search_periods = 2000;
    a.search.max_guesses = 1000;
    a.search.max_guesses_per_period = 60;
    a.search.max_period = 6;
    a.search.shooting.max_residual = 1e-6;
    // Newton from a close return converges in a few iterations or not at all.
    a.search.shooting.max_iterations = 12;
  }
  ReadOrbitSearch(m, &a.search);
  if (auto v = m.TakeInteger("max_guesses_per_period", 1, 1000))
    a.search.max_guesses_per_period = int(*v);
  return a;
}

void PeriodicOrbitAnalysis::Quick() {
  search.transient_periods = std::min(search.transient_periods, 100);
  search.max_guesses = std::min(search.max_guesses, search_mode == "close_returns" ? 40 : 10);
  if (search_mode == "close_returns") {
    search.search_periods = std::min(search.search_periods, 200);
    search.max_guesses_per_period = std::min(search.max_guesses_per_period, 4);
    search.max_guesses_per_period = std::max(search.max_guesses_per_period, 1);
  }
  search.shooting.samples_per_period = std::min(search.shooting.samples_per_period, 128);
}

std::vector<TableSchema> PeriodicOrbitAnalysis::Tables(const PeriodicOrbitAnalysis& a) {
  if (a.search_mode == "close_returns")
    return {tables::kOrbits, tables::kOrbitMultipliers, tables::kOrbitSamples, tables::kStrobe};
  return {tables::kOrbits, tables::kOrbitMultipliers, tables::kOrbitSamples};
}

Cost PeriodicOrbitAnalysis::Estimate(const ExperimentSpec& s) const {
  const double period = s.drive.frequency_hz > 0 ? 1.0 / s.drive.frequency_hz : 1.0;
  const double samples =
      double(Guesses(search)) * search.max_period * search.shooting.samples_per_period;
  return {.steps = Cost::AdaptiveSteps(Simulated(search, period), samples),
          .bytes = Cost::TableBytes(samples + search.search_periods, 5),
          .what = Cost::Num(Guesses(search)) + " Newton shootings of up to " +
                  Cost::Num(search.max_period) + " periods"};
}

// --- continuation ------------------------------------------------------------------------------

ContinuationAnalysis ContinuationAnalysis::Read(MapReader& m, const ExperimentSpec& s) {
  ContinuationAnalysis a;
  if (auto v = m.TakeChoice("parameter", {"frequency_hz", "amplitude_a", "phase_rad", "alpha_rad"}))
    a.parameter = *v;
  const Range r = a.parameter == "frequency_hz"  ? Range{0, 1e3, true}
                  : a.parameter == "amplitude_a" ? Range{0, 10}
                                                 : Range{-100, 100};
  if (auto v = m.TakeNumber("start", r)) {
    a.start = *v;
    a.start_set = true;
  }
  ContinuationOptions& o = a.options;
  o.from = m.RequireNumber("from", r).value_or(o.from);
  o.to = m.RequireNumber("to", r).value_or(o.to);
  if (!(o.to > o.from)) m.Error("to", "to must exceed from");
  if (a.start_set && !(a.start >= o.from && a.start <= o.to))
    m.Error("start", "start must lie in [from, to]");
  if (!a.start_set && s.drive.kind == DriveSpec::Kind::kSine) {
    const double v = a.parameter == "frequency_hz"  ? s.drive.frequency_hz
                     : a.parameter == "amplitude_a" ? s.drive.amplitude_1_a
                     : a.parameter == "phase_rad"   ? s.drive.phase_rad
                                                    : s.parameters.alpha_rad;
    if (!(v >= o.from && v <= o.to))
      m.Error("from", "the drive's value of the parameter lies outside [from, to]: give start");
  }
  if (auto ic = m.TakeNumberList("initial_state", 2)) a.initial_state = {(*ic)[0], (*ic)[1]};
  a.search.max_period = 1;
  a.search.search_periods = 24;
  ReadOrbitSearch(m, &a.search);
  o.initial_step = m.TakeNumber("initial_step", o.initial_step, Range{0, 10, true});
  o.min_step = m.TakeNumber("min_step", o.min_step, Range{0, 1, true});
  o.max_step = m.TakeNumber("max_step", o.max_step, Range{0, 10, true});
  if (!(o.min_step <= o.initial_step && o.initial_step <= o.max_step))
    m.Error("initial_step", "steps must satisfy min_step <= initial_step <= max_step");
  if (auto v = m.TakeInteger("max_points", 2, 100000)) o.max_points = int(*v);
  if (auto v = m.TakeBool("both_directions")) a.both_directions = *v;
  if (auto v = m.TakeInteger("switch_at_period_doubling", 0, 3)) a.cascade.levels = int(*v);
  a.cascade.offset = m.TakeNumber("switch_offset", a.cascade.offset, Range{0, 1, true});
  if (auto v = m.TakeInteger("max_switches_per_level", 1, 16))
    a.cascade.max_switches_per_level = int(*v);
  if (auto v = m.TakeString("over", 100)) {
    if (!spec_detail::ValidId(*v))
      m.Error("over", "'" + *v + "' is not an experiment id");
    else
      a.over = *v;
  }
  o.shooting = a.search.shooting;
  // Single shooting loses its accuracy beyond |μ| ≈ 1e3; multiple shooting keeps it to 1e8 and
  // more (Fig 9's orbits of period 6 converge with |μ| of 1e11).
  // The corrector then also bounds the residual absolutely (1e-6 unless max_residual is given):
  // a segment through a coil can stretch by 1e4 and more, and the tolerance scaled by it would
  // excuse a mismatch of whole radians.
  if (o.shooting.nodes_per_period > 0) {
    o.max_multiplier = 1e8;
    if (o.shooting.max_residual <= 0) o.shooting.max_residual = 1e-6;
  }
  o.max_multiplier = m.TakeNumber("max_multiplier", o.max_multiplier, Range{1, 1e12});
  return a;
}

void ContinuationAnalysis::Quick() {
  search.transient_periods = std::min(search.transient_periods, 100);
  options.max_points = std::min(options.max_points, 60);
  options.shooting.samples_per_period = std::min(options.shooting.samples_per_period, 64);
  search.shooting.samples_per_period = options.shooting.samples_per_period;
}

std::vector<TableSchema> ContinuationAnalysis::Tables(const ContinuationAnalysis& a) {
  return {tables::ContinuationBranch(a.parameter), tables::ContinuationEvents(a.parameter)};
}

Cost ContinuationAnalysis::Estimate(const ExperimentSpec& s) const {
  const double f = s.drive.kind == DriveSpec::Kind::kSine ? s.drive.frequency_hz : 1.0;
  // The slowest drive on the branch when f is continued.
  const double period = parameter == "frequency_hz" ? 1.0 / std::max(options.from, 1e-3) : 1.0 / f;
  const int directions = both_directions ? 2 : 1;
  // Per point: about 4 corrector iterations, each with the variational equation (≈ 3 times the
  // state's work) and one more integration for ∂F/∂p, plus the sampled period.
  // The orbit continued has `period` drive periods when given, else at most max_period.
  const int orbit_periods = search.only_period > 0 ? search.only_period : search.max_period;
  const double per_point = (4.0 * 4.0 + 1.0) * orbit_periods * period;
  // Each level of switched branches: about as many points again.
  const double points = double(directions + cascade.levels) * options.max_points;
  return {
      .steps = Cost::AdaptiveSteps(Simulated(search, period) + points * per_point,
                                   points * orbit_periods * options.shooting.samples_per_period),
      .bytes = Cost::TableBytes(points * orbit_periods, 16),
      .what = Cost::Num(points) + " branch points × ~5 shootings of " + Cost::Num(orbit_periods) +
              " periods"};
}

}  // namespace magpend
