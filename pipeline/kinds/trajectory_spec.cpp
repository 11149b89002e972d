// trajectory_spec.cpp: the spec side of the trajectories kinds: how each reads its keys, cuts the
// quick profile, names its tables and estimates its cost. It needs no solver: the spec fuzzer links
// it alone.
#include "pipeline/kinds/trajectory.hpp"

#include <algorithm>
#include <cmath>

#include "core/analysis/tables.hpp"
#include "pipeline/spec/read_options.hpp"
#include "pipeline/spec/spec.hpp"

namespace magpend {

using spec_detail::MapReader;
using spec_detail::Range;

TrajectoryAnalysis TrajectoryAnalysis::Read(MapReader& m, const ExperimentSpec&) {
  TrajectoryAnalysis a;
  if (auto ic = m.TakeNumberList("initial_state", 2))
    a.initial_state = {(*ic)[0], (*ic)[1]};
  else if (!m.Has("initial_state"))
    m.Error("initial_state", "required [theta_rad, velocity_rad_per_s] is missing");
  a.duration_s = m.TakeNumber("duration_s", a.duration_s, Range{0, 1e6, true});
  a.sample_rate_hz = m.TakeNumber("sample_rate_hz", a.sample_rate_hz, Range{0, 1e6, true});
  if (a.duration_s * a.sample_rate_hz > 5e7)
    m.Error("sample_rate_hz", "more than 5e7 samples requested");
  return a;
}

Cost TrajectoryAnalysis::Estimate(const ExperimentSpec&) const {
  const double samples = std::floor(duration_s * sample_rate_hz) + 1;
  // Per sample: the table row, the integrator's state and output time.
  return {
      .steps = Cost::AdaptiveSteps(duration_s, samples),
      .bytes = Cost::TableBytes(samples, 6) + 72.0 * samples,
      .what = Cost::Num(duration_s) + " s of simulated time, " + Cost::Num(samples) + " samples"};
}

std::vector<TableSchema> TrajectoryAnalysis::Tables(const TrajectoryAnalysis&) {
  return {tables::kTrajectory, tables::kTrajectoryMaxima};
}

}  // namespace magpend
