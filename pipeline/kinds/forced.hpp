// forced.hpp: the analysis kinds under a sinusoidal drive on SUNDIALS: forced responses from
// several initial states (Figs 9–12, 14–15), bifurcation diagrams with continued branches and
// Lyapunov exponents (Fig 8), and the harmonic balance of the approximate model beside simulations
// (Fig 13).
//
//   analysis: {kind: bifurcation, parameter: frequency_hz, from: 0.1, to: 7, count: 1000}
#pragma once

#include <array>
#include <string>
#include <vector>

#include "core/analysis/bifurcation.hpp"
#include "core/analysis/claims.hpp"
#include "core/analysis/harmonic_balance.hpp"
#include "core/analysis/spectrum.hpp"
#include "core/analysis/strobe.hpp"
#include "core/analysis/summaries/forced.hpp"
#include "pipeline/kinds/kind.hpp"

namespace magpend {

// The response from several initial states at once, transient removed: portraits with
// stroboscopic points, period codes, spectra and Lyapunov exponents; coexisting attractors told
// apart (Figs 9–12, 14–15).
struct ForcedResponseAnalysis {
  static constexpr KindInfo kInfo{
      "forced_response",
      DriveNeed::kSine,
      {"phase_portrait", "spectrum", "time_series", "snapshot", "filmstrip", "multi_exposure",
       "attractor_3d"},
      {9, 10},
      "responses from several initial states: portraits, strobe, "
      "period codes, spectra, Lyapunov exponents, attractors",
      "model: 1\n"
      "drive: {kind: sine, amplitude_1_a: 1, amplitude_2_a: 1, frequency_hz: 1.8}\n"
      "analysis: {kind: forced_response}\n",
      {}};
  using Summary = ForcedResponseSummary;
  std::vector<std::array<double, 2>> initial_states = {{0.57, 5.0}};  // (θ0 rad, θ̇0 rad/s) each
  StrobeOptions strobe;        // transient, window, tolerances; samples_per_period >= 16 here
  bool lyapunov = true;        // largest exponent per initial state
  int lyapunov_periods = 128;  // accumulation periods, >= 1
  SpectrumOptions spectrum;    // of θ over the sampled window
  ResponseClaimSpec claims;    // claims 9 and 10 (`claims: {spectral_peaks, coexisting_…}`)

  static ForcedResponseAnalysis Read(spec_detail::MapReader& m, const ExperimentSpec& s);
  void Quick();
  [[nodiscard]] AnalysisOutput Run(const RunContext& c) const;
  static std::vector<TableSchema> Tables(const ForcedResponseAnalysis& a);
  [[nodiscard]] Cost Estimate(const ExperimentSpec& s) const;
};

// Bifurcation diagram over the drive frequency or the current amplitude (Im1 = Im2), with the
// continued branches and Lyapunov exponents (Fig 8, and the Im reading of Figs 14–15).
struct BifurcationAnalysis {
  static constexpr KindInfo kInfo{
      "bifurcation",
      DriveNeed::kSine,
      {"maxima", "lyapunov", "period"},
      {8},
      "bifurcation diagram over f or Im: fixed and continued "
      "branches, period codes, Lyapunov exponents",
      "model: 1\n"
      "drive: {kind: sine, amplitude_1_a: 1, amplitude_2_a: 1, frequency_hz: 1.8}\n"
      "analysis: {kind: bifurcation, from: 1, to: 2}\n",
      {.structure = report::Structure::kClassChecks}};
  using Summary = BifurcationSummary;
  // The ensemble engine's fixed branch and SUNDIALS samples over MPI ranks (the continued chains
  // run on every rank; engine: sundials is not tiled).
  static constexpr bool kTiled = true;
  std::string parameter = "frequency_hz";  // "frequency_hz" or "amplitude_a"
  std::string engine = "ensemble";         // "ensemble" (EnsembleBifurcation) or "sundials"
  BifurcationOptions options;
  // Values whose class and λ₁ disagree are checked by Newton shooting (CheckClassByShooting),
  // at most max_checks of them (in branch and value order).
  bool check_by_shooting = false;
  int max_checks = 1000;

  static BifurcationAnalysis Read(spec_detail::MapReader& m, const ExperimentSpec& s);
  void Quick();
  [[nodiscard]] AnalysisOutput Run(const RunContext& c) const;
  static std::vector<TableSchema> Tables(const BifurcationAnalysis& a);
  [[nodiscard]] Cost Estimate(const ExperimentSpec& s) const;
};

// Fig 13: θm against Im1 = Im2 by our harmonic balance and the paper's Eq. (20), beside the f/2
// amplitude of simulations of the approximate model and model 1.
struct HarmonicBalanceAnalysis {
  static constexpr KindInfo kInfo{
      "harmonic_balance",
      DriveNeed::kSine,
      {"amplitude"},
      {11},
      "θm against Im by harmonic balance and Eq. (20), beside "
      "simulations",
      "model: hb\n"
      "drive: {kind: sine, amplitude_1_a: 1, amplitude_2_a: 1, frequency_hz: 1.8}\n"
      "analysis: {kind: harmonic_balance}\n",
      {}};
  using Summary = HarmonicBalanceSummary;
  double from_a = 0.1;           // first Im, A
  double to_a = 2.0;             // last Im, A, > from_a
  int count = 40;                // values, >= 2
  HbSweepOptions sweep;          // balance options, simulated models, initial state, simulation
  double claim_above_a = -1.0;   // claim 11: agreement expected for Im above this (< 0: no claim)
  double claim_tolerance = 0.1;  // relative amplitude difference counted as agreement

  static HarmonicBalanceAnalysis Read(spec_detail::MapReader& m, const ExperimentSpec& s);
  void Quick();
  [[nodiscard]] AnalysisOutput Run(const RunContext& c) const;
  static std::vector<TableSchema> Tables(const HarmonicBalanceAnalysis& a);
  [[nodiscard]] Cost Estimate(const ExperimentSpec& s) const;
};

}  // namespace magpend
