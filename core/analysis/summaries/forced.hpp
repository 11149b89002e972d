// forced.hpp: the result summaries of the kinds under a sine drive (pipeline/kinds/forced.hpp):
// what each writes as result.json's analysis.summary, read back by the figures, composites and
// the report. Each struct's field table is its JSON and its JSON Schema
// (schemas/result.schema.json); the runner checks every summary against it (core/io/json_fields).
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/io/json_fields.hpp"

namespace magpend {

struct ForcedResponseSummary {
  double frequency_hz = 0.0;
  double drive_period_s = 0.0;
  nlohmann::json responses;
  std::int64_t distinct_attractors = 0;
  nlohmann::json method;
  static const std::vector<JsonField<ForcedResponseSummary>>& Fields() {
    using S = ForcedResponseSummary;
    static const std::vector<JsonField<S>> f{
        {"frequency_hz", &S::frequency_hz, "the drive frequency, Hz"},
        {"drive_period_s", &S::drive_period_s, "the drive period, s"},
        {"responses", &S::responses,
         "[{initial_state, period_code, period, closure_rad, amplitude_rad, lyapunov_per_s "
         "(1/s, null when not computed), lyapunov_convergence_per_s, "
         "lyapunov_agrees_with_period, attractor (letter), strobe_first (up to 12 [θ, θ̇]), "
         "spectrum_peaks: [{frequency_hz, amplitude_rad, label}], spectrum_resolution_hz}] per "
         "initial state",
         "array"},
        {"distinct_attractors", &S::distinct_attractors,
         "the distinct attractors the initial states reach"},
        {"method", &S::method,
         "{transient_periods, sample_periods, samples_per_period, tolerance_rad, "
         "still_threshold_rad, spectrum_window, lyapunov_periods, lyapunov_convention, "
         "attractors_told_apart_by}",
         "object"}};
    return f;
  }
};

struct BifurcationSummary {
  std::string parameter;
  double from = 0.0;
  double to = 0.0;
  std::int64_t count = 0;
  nlohmann::json branches;
  std::int64_t failed_points = 0;
  std::int64_t values_where_fixed_and_continued_differ = 0;
  std::int64_t values_compared = 0;
  std::int64_t lyapunov_agrees_with_period = 0;
  std::int64_t lyapunov_compared = 0;
  double lyapunov_zero_per_s = 0.0;
  double run_time_s = 0.0;
  nlohmann::json method;
  nlohmann::json engine;
  std::optional<nlohmann::json> reference;
  std::optional<nlohmann::json> class_checks;
  static const std::vector<JsonField<BifurcationSummary>>& Fields() {
    using S = BifurcationSummary;
    static const std::vector<JsonField<S>> f{
        {"parameter", &S::parameter, "the swept parameter: frequency_hz or amplitude_a"},
        {"from", &S::from, "the first value, Hz or A"},
        {"to", &S::to, "the last value, Hz or A"},
        {"count", &S::count, "the values per branch"},
        {"branches", &S::branches,
         "[{mode: fixed|up|down, period_code_counts: [values per period code 0-11]}]", "array"},
        {"failed_points", &S::failed_points, "values whose integration failed, all branches"},
        {"values_where_fixed_and_continued_differ", &S::values_where_fixed_and_continued_differ,
         "values where the fixed and up branches' period codes differ"},
        {"values_compared", &S::values_compared,
         "values compared between the fixed and up branches (0 without both)"},
        {"lyapunov_agrees_with_period", &S::lyapunov_agrees_with_period,
         "values whose largest Lyapunov exponent agrees with the period code"},
        {"lyapunov_compared", &S::lyapunov_compared,
         "values with both a period code and a Lyapunov exponent"},
        {"lyapunov_zero_per_s", &S::lyapunov_zero_per_s,
         "the exponent counted as zero in that agreement, 1/s"},
        {"run_time_s", &S::run_time_s, "wall time of the sweep and its tables, s"},
        {"method", &S::method,
         "{transient_periods, sample_periods, tolerance_rad, lyapunov_periods, rest_kick_rad, "
         "maxima}",
         "object"},
        {"engine", &S::engine,
         "{engine: ensemble|sundials, threads, sweep_seconds, lyapunov_thread_seconds, "
         "lyapunov_integrator, lyapunov_tolerance_per_s, integrator; ensemble also method, "
         "simd_target, lanes, accepted_steps, step settings, early_exit}",
         "object"},
        {"reference", &S::reference,
         "ensemble engine: a sample of values rerun through SUNDIALS {what, solver, "
         "values_per_branch, compared, same_class, same_class_share, periodic_compared, "
         "maxima_within_tolerance, maxima_tolerance_rad, max_maxima_difference_rad, "
         "periodic_cycles_checked, periodic_cycles_closed, max_closure_rad, seconds, rows: "
         "[{branch, value, code, reference_code, maxima_difference_rad, closure_rad}]}",
         "object"},
        {"class_checks", &S::class_checks,
         "with check_by_shooting: classes checked by Newton shooting {disagreeing, "
         "at_rest_on_an_unstable_equilibrium, checked, changed, outcomes: {outcome: count}, "
         "lyapunov_agrees_with_period_after, consistent_after, stable_orbit_found, "
         "branches_after (as branches), claim_8_after (claim or null), robust_periodic: "
         "{values, shot, stable_orbit, shorter_period, unstable_orbit, not_converged, "
         "largest_multiplier, method}, seconds, method}",
         "object"}};
    return f;
  }
};

struct HarmonicBalanceSummary {
  double frequency_hz = 0.0;
  double phase_rad = 0.0;
  double from_a = 0.0;
  double to_a = 0.0;
  std::int64_t count = 0;
  nlohmann::json points;
  nlohmann::json method;
  static const std::vector<JsonField<HarmonicBalanceSummary>>& Fields() {
    using S = HarmonicBalanceSummary;
    static const std::vector<JsonField<S>> f{
        {"frequency_hz", &S::frequency_hz, "the drive frequency, Hz"},
        {"phase_rad", &S::phase_rad, "the phase by which coil 2 lags coil 1, rad"},
        {"from_a", &S::from_a, "the first current amplitude Im, A"},
        {"to_a", &S::to_a, "the last current amplitude Im, A"},
        {"count", &S::count, "the amplitudes swept"},
        {"points", &S::points,
         "[{amplitude_a, paper_roots_rad, branches (count), comparison (text), "
         "max_disagreement_relative}] per amplitude",
         "array"},
        {"method", &S::method,
         "{ansatz, quadrature_points, newton_starts, stability, simulation, transient_periods, "
         "sample_response_periods}",
         "object"}};
    return f;
  }
};

}  // namespace magpend
