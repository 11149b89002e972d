// quasi_static.hpp: the experiment column of Figs 2 and 3: a slow current ramp up and down (the
// equilibrium angle against the current, with the folds where the pendulum jumps) and taps at a
// staircase of currents (the free decays' frequency and damping), each from one continuous
// encoder log: the virtual rig's (`rig: {...}`) or a user's (`logs: [...]`), read by the same code
// (core/analysis/quasi_static.hpp), and set against the equilibrium sweeps of the models named in
// `models` (their folders under the output root), with agreement numbers.
//
//   analysis: {kind: equilibrium_ramp, parameter: current_2_a, from_a: -2.5, to_a: 2.5,
//              ramp_s: 40, rig: {seed: 2100}, models: [fig02a, fig02a_m2]}
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "core/analysis/quasi_static.hpp"
#include "core/analysis/summaries/quasi_static.hpp"
#include "pipeline/kinds/kind.hpp"
#include "pipeline/kinds/protocol_source.hpp"

namespace magpend {

// Fig 2's experiment: hold the first current for hold_s, ramp the swept coil from from_a to to_a
// in ramp_s and back in ramp_s (the other coil at the drive's constant current; the drive's value
// for the swept coil is not used, as in equilibrium_sweep).
struct EquilibriumRampAnalysis {
  static constexpr KindInfo kInfo{"equilibrium_ramp",
                                  DriveNeed::kConstant,
                                  {"equilibrium_ramp"},
                                  {1, 2, 3},
                                  "a current ramp up and down (rig or logs): equilibrium angle, "
                                  "folds, against the models' equilibria",
                                  "model: 1\n"
                                  "drive: {kind: constant, current_1_a: 1, current_2_a: -1}\n"
                                  "analysis: {kind: equilibrium_ramp, from_a: -1, to_a: 1, "
                                  "ramp_s: 4, hold_s: 1, rig: {seed: 1}}\n",
                                  {report::Source::kProtocol, report::AgreementTable::kRamp}};
  using Summary = EquilibriumRampSummary;
  std::string parameter = "current_2_a";  // the swept coil: current_1_a or current_2_a
  double from_a = -2.5, to_a = 2.5;       // the ramp's ends, A
  double ramp_s = 40.0;                   // each direction, s
  double hold_s = 5.0;                    // at from_a before the ramp, s (left out)
  RampOptions reading;
  ProtocolSource source;  // models: equilibrium_sweep experiments

  static EquilibriumRampAnalysis Read(spec_detail::MapReader& m, const ExperimentSpec& s);
  void Quick();
  [[nodiscard]] AnalysisOutput Run(const RunContext& c) const;
  static std::vector<TableSchema> Tables(const EquilibriumRampAnalysis& a);
  [[nodiscard]] Cost Estimate(const ExperimentSpec& s) const;
};

// Fig 3's experiment: `levels` currents of the swept coil from from_a to to_a and back down, each
// reached in step_s, held settle_s, tapped (both coils' currents moved tap_a towards zero for
// tap_s: it moves the pendulum at whichever coil it sits), then a free decay of decay_s whose fit
// from fit_skip_s after the tap gives λ = σ ± iω.
struct SmallOscillationsAnalysis {
  static constexpr KindInfo kInfo{"small_oscillations",
                                  DriveNeed::kConstant,
                                  {"decay_rates", "decay_frequencies"},
                                  {},
                                  "taps at a staircase of currents (rig or logs): free decays' "
                                  "eigenvalues against the models'",
                                  "model: 1\n"
                                  "drive: {kind: constant, current_1_a: 1, current_2_a: -1}\n"
                                  "analysis: {kind: small_oscillations, from_a: -1, to_a: 1, "
                                  "levels: 2, settle_s: 1, decay_s: 1, rig: {seed: 1}}\n",
                                  {report::Source::kProtocol, report::AgreementTable::kTaps}};
  using Summary = SmallOscillationsSummary;
  std::string parameter = "current_2_a";
  double from_a = -2.5, to_a = 2.5;  // first and last level, A
  int levels = 11;                   // >= 2, visited up then down (the top once)
  double step_s = 1.0;               // from one level to the next, s
  double settle_s = 3.0;             // held before the tap, s
  double tap_a = 0.4;                // the tap: both coils' currents moved towards zero, A
  double tap_s = 0.03;               // its length, s
  double decay_s = 3.0;              // after the tap, s
  double fit_skip_s = 0.05;          // the fit starts this long after the tap, s
  ProtocolSource source;             // models: equilibrium_sweep experiments

  static SmallOscillationsAnalysis Read(spec_detail::MapReader& m, const ExperimentSpec& s);
  void Quick();
  [[nodiscard]] AnalysisOutput Run(const RunContext& c) const;
  static std::vector<TableSchema> Tables(const SmallOscillationsAnalysis& a);
  [[nodiscard]] Cost Estimate(const ExperimentSpec& s) const;

  // The protocol's visits: the level currents in order, and when each tap ends (s).
  [[nodiscard]] std::vector<double> VisitCurrents() const;
  [[nodiscard]] double VisitLength() const { return step_s + settle_s + tap_s + decay_s; }
};

}  // namespace magpend
