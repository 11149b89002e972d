// sweeps.hpp: the analysis kinds on the ensemble integrator: two-parameter period maps over
// (Im1 = Im2, f) with their sensitivity and SUNDIALS checks (Figs 6–7; claims 5–7), and basins of
// attraction of the stable equilibria at constant currents (Fig 5).
//
//   analysis: {kind: period_map, frequency_hz: {from: 0.2, to: 10, count: 200}, ...}
#pragma once

#include <vector>

#include "core/analysis/basins.hpp"
#include "core/analysis/period_map.hpp"
#include "core/analysis/summaries/sweeps.hpp"
#include "pipeline/kinds/kind.hpp"

namespace magpend {

// Figs 6–7: the period class over (Im1 = Im2, f) on the ensemble integrator, with its
// sensitivity and reference checks; claims 5 (first half), 6 and 7. The drive's phase is used, its
// amplitudes and frequency are replaced by the grid.
struct PeriodMapAnalysis {
  static constexpr KindInfo kInfo{
      "period_map",
      DriveNeed::kSine,
      {"period_map", "attractor_map"},
      {5, 6, 7},
      "the period class over (Im1 = Im2, f) on the ensemble "
      "integrator, with sensitivity and SUNDIALS checks",
      "model: 2\n"
      "drive: {kind: sine, amplitude_1_a: 1, amplitude_2_a: 1, frequency_hz: 1.8}\n"
      "analysis: {kind: period_map, frequency_hz: {from: 1, to: 2, count: 2}, amplitude_a: {from: "
      "0, to: 1, count: 2}}\n",
      {.structure = report::Structure::kAttractorMap}};
  using Summary = PeriodMapSummary;
  static constexpr bool kTiled = true;  // cells, sensitivity and SUNDIALS samples over MPI ranks
  PeriodMapOptions options;
  double small_amplitude_a = 0.5;   // claims 5, 6: "small current amplitudes" are (0, this]
  double sensitive_above_hz = 4.0;  // claim 7: "above 4 Hz"

  static PeriodMapAnalysis Read(spec_detail::MapReader& m, const ExperimentSpec& s);
  void Quick();
  [[nodiscard]] AnalysisOutput Run(const RunContext& c) const;
  static std::vector<TableSchema> Tables(const PeriodMapAnalysis& a);
  [[nodiscard]] Cost Estimate(const ExperimentSpec& s) const;
};

// Fig 5: basins of attraction of the stable equilibria at the drive's constant currents.
struct BasinsAnalysis {
  static constexpr KindInfo kInfo{"basins",
                                  DriveNeed::kConstant,
                                  {"basins"},
                                  {},
                                  "basins of attraction of the stable equilibria over "
                                  "(θ0, θ̇0) on the ensemble integrator",
                                  "model: 1\n"
                                  "drive: {kind: constant, current_1_a: 1, current_2_a: -1}\n"
                                  "analysis: {kind: basins}\n",
                                  {}};
  using Summary = BasinsSummary;
  static constexpr bool kTiled = true;  // rows and SUNDIALS samples over MPI ranks
  BasinOptions options;

  static BasinsAnalysis Read(spec_detail::MapReader& m, const ExperimentSpec& s);
  void Quick();
  [[nodiscard]] AnalysisOutput Run(const RunContext& c) const;
  static std::vector<TableSchema> Tables(const BasinsAnalysis& a);
  [[nodiscard]] Cost Estimate(const ExperimentSpec& s) const;
};

}  // namespace magpend
