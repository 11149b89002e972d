// trajectory.hpp: the analysis kind `trajectory`: one trajectory from an initial state on
// SUNDIALS, its samples and the local maxima of θ (events of the integrator).
//
//   analysis: {kind: trajectory, initial_state: [0.57, 5.0], duration_s: 10, sample_rate_hz: 200}
#pragma once

#include <array>
#include <vector>

#include "core/analysis/summaries/trajectory.hpp"
#include "pipeline/kinds/kind.hpp"

namespace magpend {

struct TrajectoryAnalysis {
  static constexpr KindInfo kInfo{
      "trajectory",
      DriveNeed::kAny,
      {"time_series", "phase_portrait", "snapshot", "filmstrip", "multi_exposure"},
      {},
      "one trajectory from an initial state: samples and the local maxima of θ",
      "model: 1\n"
      "drive: {kind: sine, amplitude_1_a: 1, amplitude_2_a: 1, frequency_hz: 1.8}\n"
      "analysis: {kind: trajectory, initial_state: [0.5, 0], duration_s: 1}\n",
      {}};
  using Summary = TrajectorySummary;
  std::array<double, 2> initial_state = {0.0, 0.0};  // (θ0 rad, θ̇0 rad/s)
  double duration_s = 10.0;                          // integration time, > 0
  double sample_rate_hz = 200.0;                     // output samples per second, > 0

  static TrajectoryAnalysis Read(spec_detail::MapReader& m, const ExperimentSpec& s);
  void Quick() {}
  [[nodiscard]] AnalysisOutput Run(const RunContext& c) const;
  static std::vector<TableSchema> Tables(const TrajectoryAnalysis& a);
  [[nodiscard]] Cost Estimate(const ExperimentSpec& s) const;
};

}  // namespace magpend
