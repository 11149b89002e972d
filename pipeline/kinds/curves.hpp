// curves.hpp: the analysis kind on curves of bifurcations in the plane of the period maps
// (Im1 = Im2, f): each seed orbit is continued in f, and each fold and period doubling on its
// branch is followed in both parameters (core/analysis/bifurcation_curve), optionally drawn over a
// period map and compared with where the map's classes change.
//
//   analysis: {kind: bifurcation_curves, frequency_hz: {from: 0.2, to: 10},
//              amplitude_a: {from: 0, to: 5}, seeds: [{frequency_hz: 1.9, amplitude_a: 2,
//              period: 2}], over: fig06a}
#pragma once

#include <array>
#include <string>
#include <vector>

#include "core/analysis/bifurcation_curve.hpp"
#include "core/analysis/periodic_orbit.hpp"
#include "core/analysis/summaries/curves.hpp"
#include "pipeline/kinds/kind.hpp"

namespace magpend {

// The pendulum's family over (f, Im1 = Im2) at its drive's phase and its parameters.
SystemAt2 PendulumPlane(const Pendulum& p);

struct CurveSeed {
  double frequency_hz = 1.0;
  double amplitude_a = 1.0;
  int period = 1;                                     // the orbit sought there
  std::array<double, 2> initial_state = {0.57, 5.0};  // the trajectory it is found from
};

struct BifurcationCurvesAnalysis {
  static constexpr KindInfo kInfo{
      "bifurcation_curves",
      DriveNeed::kSine,
      {"curves"},
      {},
      "folds and period doublings of periodic orbits followed over (Im1 = Im2, f) by "
      "two-parameter continuation, drawn over a period map",
      "model: 1\n"
      "drive: {kind: sine, amplitude_1_a: 1, amplitude_2_a: 1, frequency_hz: 1.8}\n"
      "analysis: {kind: bifurcation_curves, frequency_hz: {from: 2.2, to: 2.8}, amplitude_a: "
      "{from: 0.9, to: 1.1}, seeds: [{frequency_hz: 2.5, amplitude_a: 1, period: 2, "
      "initial_state: [0.57, 5.0]}], transient_periods: 100, max_points: 40, "
      "curve_max_points: 4, max_curves: 1}\n",
      {.structure = report::Structure::kCurves}};
  using Summary = BifurcationCurvesSummary;
  std::array<double, 2> frequency_hz = {0.2, 10.0};  // the plane's box: from, to
  std::array<double, 2> amplitude_a = {0.0, 5.0};
  std::vector<CurveSeed> seeds;
  OrbitSearchOptions search;    // each seed orbit's search (its period: the seed's)
  ContinuationOptions options;  // the seed branches' continuation in f
  CurveOptions curve;           // the curves' continuation
  int max_curves = 12;          // curves followed at most, in the seeds' order
  std::string over;             // a period_map experiment drawn beneath and compared

  static BifurcationCurvesAnalysis Read(spec_detail::MapReader& m, const ExperimentSpec& s);
  void Quick();
  [[nodiscard]] AnalysisOutput Run(const RunContext& c) const;
  static std::vector<TableSchema> Tables(const BifurcationCurvesAnalysis& a);
  [[nodiscard]] Cost Estimate(const ExperimentSpec& s) const;
};

}  // namespace magpend
