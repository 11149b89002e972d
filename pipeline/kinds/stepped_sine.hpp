// stepped_sine.hpp: the experiment column of Figs 6–8 and 13: one continuous stepped-sine run (the
// drive frequency, or the amplitudes Im1 = Im2, held at each value of a ladder, stepped up and
// back down) from the virtual rig (`rig: {...}`) or a user's log (`logs: [...]`), read by
// core/analysis/stepped_sine.hpp; models 1 and 2 are simulated through the same protocol and read
// by the same code, so their continued branches, up and down, stand beside the experiment's.
// For amplitude sweeps `models` names harmonic_balance experiments whose balance curves are drawn
// behind (Fig 13). Figs 6–7: the frequency ladder once per row of Im (stepped_sine_map).
//
//   analysis: {kind: stepped_sine, parameter: frequency_hz, from: 0.5, to: 7, count: 25,
//              settle_s: 5, sample_periods: 16, rig: {seed: 2201}, simulate: ["1", "2"]}
#pragma once

#include <string>
#include <vector>

#include "core/analysis/stepped_sine.hpp"
#include "core/analysis/summaries/stepped_sine.hpp"
#include "core/model/equation_of_motion.hpp"
#include "pipeline/kinds/kind.hpp"
#include "pipeline/kinds/protocol_source.hpp"

namespace magpend {

struct SteppedSineAnalysis {
  static constexpr KindInfo kInfo{
      "stepped_sine",
      DriveNeed::kSine,
      {"maxima_up", "maxima_down", "amplitude"},
      {8},
      "a stepped-sine run up and down (rig or logs): maxima, period "
      "classes, hysteresis, against both models through the protocol",
      "model: 1\n"
      "drive: {kind: sine, amplitude_1_a: 1, amplitude_2_a: 1, "
      "frequency_hz: 1.8}\n"
      "analysis: {kind: stepped_sine, from: 2, to: 3, count: 2, "
      "settle_s: 1, sample_periods: 4, max_period: 2, rig: {seed: 1}}\n",
      {report::Source::kProtocol, report::AgreementTable::kSteppedSine}};
  using Summary = SteppedSineSummary;
  std::string parameter = "frequency_hz";  // or amplitude_a (Im1 = Im2)
  SteppedSineSetup setup;                  // from, to, count, down, settle_s, sample_periods
  std::vector<double> initial_state = {0.0, 0.0};  // (θ rad, θ̇ rad/s) at the start
  SineReadOptions reading;
  std::vector<ModelKind> simulated = {ModelKind::kCharges, ModelKind::kFitted};
  ProtocolSource source;  // models: harmonic_balance experiments (amplitude sweeps)

  static SteppedSineAnalysis Read(spec_detail::MapReader& m, const ExperimentSpec& s);
  void Quick();
  [[nodiscard]] AnalysisOutput Run(const RunContext& c) const;
  static std::vector<TableSchema> Tables(const SteppedSineAnalysis& a);
  [[nodiscard]] Cost Estimate(const ExperimentSpec& s) const;
};

// The experiment of Figs 6–7: a period map measured row by row, the frequency ladder stepped up
// (and down) at each Im1 = Im2 of `amplitude_a`, all in one continuous run of the rig (or one log
// of yours following the protocol), each visit read as in stepped_sine. The visited classes fill
// a grid over (Im, f) for the rising and for the falling sweeps; claims 5–7 are read on the rising
// map as on a simulated one; the period_map experiments in `models` are compared cell by cell (the
// model's class at its nearest cell).
struct SteppedSineMapAnalysis {
  static constexpr KindInfo kInfo{
      "stepped_sine_map",
      DriveNeed::kSine,
      {"sine_map_up", "sine_map_down"},
      {5, 6, 7},
      "a period map measured by stepped-sine rows (rig or logs), against simulated maps",
      "model: 1\n"
      "drive: {kind: sine, amplitude_1_a: 1, amplitude_2_a: 1, frequency_hz: 1.8}\n"
      "analysis: {kind: stepped_sine_map, frequency_hz: {from: 2, to: 3, count: 2}, amplitude_a: "
      "{from: 0.5, to: 1, count: 2}, settle_s: 1, sample_periods: 4, max_period: 2, rig: {seed: "
      "1}}\n",
      {report::Source::kProtocol}};
  using Summary = SteppedSineMapSummary;
  SteppedSineSetup setup;  // the frequency ladder and rows_a, down, settle_s, sample_periods
  std::vector<double> initial_state = {0.0, 0.0};
  SineReadOptions reading;
  ProtocolSource source;            // models: period_map experiments
  double small_amplitude_a = 0.5;   // claims 5, 6 as for period_map
  double sensitive_above_hz = 4.0;  // claim 7

  static SteppedSineMapAnalysis Read(spec_detail::MapReader& m, const ExperimentSpec& s);
  void Quick();
  [[nodiscard]] AnalysisOutput Run(const RunContext& c) const;
  static std::vector<TableSchema> Tables(const SteppedSineMapAnalysis& a);
  [[nodiscard]] Cost Estimate(const ExperimentSpec& s) const;
};

}  // namespace magpend
