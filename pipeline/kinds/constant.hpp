// constant.hpp: the analysis kinds at constant coil currents: equilibria (and their stability),
// an equilibrium sweep along one current (Figs 2, 3), the potential (Fig 4) and the rig at one
// pose (Figs 1, 16).
//
//   analysis: {kind: equilibrium_sweep, parameter: current_2_a, from_a: -2.5, to_a: 2.5}
#pragma once

#include <string>
#include <vector>

#include "core/analysis/equilibria.hpp"
#include "core/analysis/potential.hpp"
#include "core/analysis/summaries/constant.hpp"
#include "pipeline/kinds/kind.hpp"

namespace magpend {

// Equilibria and their stability at the drive's constant currents.
struct EquilibriaAnalysis {
  static constexpr KindInfo kInfo{"equilibria",
                                  DriveNeed::kConstant,
                                  {"eigenvalue_plane"},
                                  {},
                                  "equilibria and their stability at constant currents",
                                  "model: 1\n"
                                  "drive: {kind: constant, current_1_a: 1, current_2_a: -1}\n"
                                  "analysis: {kind: equilibria}\n",
                                  {}};
  using Summary = EquilibriaSummary;
  EquilibriaOptions options;

  static EquilibriaAnalysis Read(spec_detail::MapReader& m, const ExperimentSpec& s);
  void Quick();
  [[nodiscard]] AnalysisOutput Run(const RunContext& c) const;
  static std::vector<TableSchema> Tables(const EquilibriaAnalysis& a);
  [[nodiscard]] Cost Estimate(const ExperimentSpec& s) const;
};

// Equilibria, eigenvalues and the paper's approximate roots along a sweep of one current (Figs 2,
// 3).
struct EquilibriumSweepAnalysis {
  static constexpr KindInfo kInfo{
      "equilibrium_sweep",
      DriveNeed::kConstant,
      {"equilibria", "eigenvalues"},
      {1, 2, 3, 4},
      "equilibria, eigenvalues and the roots of Eq. (13) along one current",
      "model: 1\n"
      "drive: {kind: constant, current_1_a: 1, current_2_a: -1}\n"
      "analysis: {kind: equilibrium_sweep, from_a: -1, to_a: 1, count: 5}\n",
      {}};
  using Summary = EquilibriumSweepSummary;
  std::string parameter = "current_2_a";  // "current_1_a" or "current_2_a"
  double from_a = -2.5;                   // first value, A
  double to_a = 2.5;                      // last value, A
  int count = 501;                        // number of values, >= 2
  EquilibriaOptions options;

  static EquilibriumSweepAnalysis Read(spec_detail::MapReader& m, const ExperimentSpec& s);
  void Quick();
  [[nodiscard]] AnalysisOutput Run(const RunContext& c) const;
  static std::vector<TableSchema> Tables(const EquilibriumSweepAnalysis& a);
  [[nodiscard]] Cost Estimate(const ExperimentSpec& s) const;
};

// U(θ) and its extrema at the drive's constant currents (Fig 4).
struct PotentialAnalysis {
  static constexpr KindInfo kInfo{"potential",
                                  DriveNeed::kConstant,
                                  {"potential"},
                                  {1, 2, 3},
                                  "the potential U(θ) and its extrema at constant currents",
                                  "model: 2\n"
                                  "drive: {kind: constant, current_1_a: 1, current_2_a: -1}\n"
                                  "analysis: {kind: potential}\n",
                                  {}};
  using Summary = PotentialSummary;
  PotentialOptions options;

  static PotentialAnalysis Read(spec_detail::MapReader& m, const ExperimentSpec& s);
  void Quick();
  [[nodiscard]] AnalysisOutput Run(const RunContext& c) const;
  static std::vector<TableSchema> Tables(const PotentialAnalysis& a);
  [[nodiscard]] Cost Estimate(const ExperimentSpec& s) const;
};

// The rig at one pose (Figs 1, 16): θ and the drive's constant currents; writes the geometry
// (pivot, magnet, coil faces), the magnet–coil distances and each coil's torque at that pose.
struct RigViewAnalysis {
  static constexpr KindInfo kInfo{"rig_view",
                                  DriveNeed::kConstant,
                                  {"rig_view", "signal_flow"},
                                  {},
                                  "the rig's geometry and torques at one pose, drawn in 3-D",
                                  "model: 1\n"
                                  "drive: {kind: constant, current_1_a: 1, current_2_a: -1}\n"
                                  "analysis: {kind: rig_view}\n",
                                  {report::Source::kDrawing}};
  using Summary = RigViewSummary;
  double theta_rad = 0.35;  // pendulum angle drawn, rad

  static RigViewAnalysis Read(spec_detail::MapReader& m, const ExperimentSpec& s);
  void Quick() {}
  [[nodiscard]] AnalysisOutput Run(const RunContext& c) const;
  static std::vector<TableSchema> Tables(const RigViewAnalysis& a);
  [[nodiscard]] Cost Estimate(const ExperimentSpec& s) const;
};

// {"equilibria": [...]} entries: theta_rad, stable, type, label, degenerate, residual_nm,
// eigenvalues.
nlohmann::json EquilibriaToJson(const EquilibriaResult& r);

}  // namespace magpend
