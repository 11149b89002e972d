// orbits.hpp: the analysis kinds on periodic orbits (core/analysis/periodic_orbit): orbits found
// by Newton shooting from the close returns of a trajectory, with their Floquet multipliers; and
// an orbit continued in one parameter by pseudo-arclength with its stability and bifurcation
// points, optionally drawn over a bifurcation experiment's brute-force maxima.
//
//   analysis: {kind: periodic_orbit, initial_state: [0.57, 5.0], max_period: 10}
//   analysis: {kind: continuation, parameter: frequency_hz, start: 2, from: 0.2, to: 7,
//              over: fig08a}
#pragma once

#include <array>
#include <complex>
#include <string>
#include <vector>

#include "core/analysis/periodic_orbit.hpp"
#include "core/analysis/summaries/orbits.hpp"
#include "pipeline/kinds/kind.hpp"

namespace magpend {

// The pendulum's family in one of its drive's or model's parameters: "frequency_hz",
// "amplitude_a" (Im1 = Im2), "phase_rad" or "alpha_rad". The drive must be a sine.
SystemAt PendulumFamily(const Pendulum& p, const std::string& parameter);
// The pendulum's current value of that parameter.
double PendulumParameterValue(const Pendulum& p, const std::string& parameter);
// Multipliers as result.json writes them: [{real, imag, abs}, ...].
nlohmann::json MultipliersJson(const std::vector<std::complex<double>>& mu);
// mu[k], or NaN + NaN i past its end (a table column of an orbit with fewer multipliers).
std::complex<double> MultiplierAt(const std::vector<std::complex<double>>& mu, std::size_t k);
// The tables' code of a bifurcation kind: 0 fold, 1 branch point, 2 period doubling, 3
// Neimark–Sacker.
int EventCode(const std::string& kind);

// The orbit-search keys (transient_periods, search_periods, max_period, radius, max_guesses,
// period, tolerance, max_iterations, samples_per_period, max_residual, nodes_per_period) of the
// orbit kinds.
void ReadOrbitSearch(spec_detail::MapReader& m, OrbitSearchOptions* o);
// The spec's solver tightened for shooting: rtol ≤ 1e-10, atol ≤ 1e-12.
IntegratorOptions ShootingSolver(const IntegratorOptions& spec_solver);

struct PeriodicOrbitAnalysis {
  static constexpr KindInfo kInfo{
      "periodic_orbit",
      DriveNeed::kSine,
      {"multipliers", "orbit", "orbits_on_attractor", "multiplier_moduli"},
      {},
      "periodic orbits of period 1–10 by Newton shooting from close returns, with their "
      "Floquet multipliers",
      "model: 1\n"
      "drive: {kind: sine, amplitude_1_a: 1, amplitude_2_a: 1, frequency_hz: 1.8}\n"
      "analysis: {kind: periodic_orbit, transient_periods: 20, search_periods: 24, "
      "max_period: 4}\n",
      {.structure = report::Structure::kOrbit}};
  using Summary = PeriodicOrbitSummary;
  std::array<double, 2> initial_state = {0.57, 5.0};  // (θ0 rad, θ̇0 rad/s) of the trajectory
  OrbitSearchOptions search;
  // "attractor": the orbits the trajectory settles near; "close_returns": every orbit Newton
  // finds from the close returns of a long (chaotic) trajectory, counted per period, with the
  // trajectory's strobe points written too (table strobe) to draw them over.
  std::string search_mode = "attractor";

  static PeriodicOrbitAnalysis Read(spec_detail::MapReader& m, const ExperimentSpec& s);
  void Quick();
  [[nodiscard]] AnalysisOutput Run(const RunContext& c) const;
  static std::vector<TableSchema> Tables(const PeriodicOrbitAnalysis& a);
  [[nodiscard]] Cost Estimate(const ExperimentSpec& s) const;
};

struct ContinuationAnalysis {
  static constexpr KindInfo kInfo{
      "continuation",
      DriveNeed::kSine,
      {"branch", "multipliers"},
      {},
      "a periodic orbit continued in f, Im, φ or α by pseudo-arclength: stability, folds, "
      "period doublings, Neimark–Sacker points",
      "model: 1\n"
      "drive: {kind: sine, amplitude_1_a: 1, amplitude_2_a: 1, frequency_hz: 1.8}\n"
      "analysis: {kind: continuation, from: 1.7, to: 1.9, max_points: 6}\n",
      {.structure = report::Structure::kContinuation}};
  using Summary = ContinuationSummary;
  std::string parameter = "frequency_hz";  // frequency_hz, amplitude_a, phase_rad, alpha_rad
  double start = 0.0;                      // where the orbit is found (set: the drive's value)
  bool start_set = false;
  std::array<double, 2> initial_state = {0.57, 5.0};  // the trajectory the orbit is found from
  OrbitSearchOptions search;                          // the starting orbit's search
  ContinuationOptions options;                        // bounds, steps, tolerances
  bool both_directions = true;                        // continue down from the start as well
  CascadeOptions cascade{.levels = 0};  // switch_at_period_doubling: levels of 2n branches
  std::string over;  // a bifurcation experiment whose maxima the branch figure draws beneath

  static ContinuationAnalysis Read(spec_detail::MapReader& m, const ExperimentSpec& s);
  void Quick();
  [[nodiscard]] AnalysisOutput Run(const RunContext& c) const;
  static std::vector<TableSchema> Tables(const ContinuationAnalysis& a);
  [[nodiscard]] Cost Estimate(const ExperimentSpec& s) const;
};

}  // namespace magpend
