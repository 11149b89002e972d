// experiment.hpp: the result summaries of the kinds of the experimental side (pipeline/kinds/
// experiment.hpp): the virtual rig's runs analysed from their logs, logs analysed as a
// measurement, and fits of model 1 or 2 to logs. Each struct's field table is its JSON and its
// JSON Schema (schemas/result.schema.json); the runner checks every summary against it
// (core/io/json_fields).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/io/json_fields.hpp"

namespace magpend {

// The virtual rig's runs, one per initial state, analysed from their logs like a measurement.
struct RigSummary {
  std::string source;
  double frequency_hz = 0.0;
  double drive_period_s = 0.0;
  std::string drive;
  nlohmann::json responses;
  std::int64_t distinct_attractors = 0;
  nlohmann::json method;
  nlohmann::json ramp;
  std::string truth;
  static const std::vector<JsonField<RigSummary>>& Fields() {
    using S = RigSummary;
    static const std::vector<JsonField<S>> f{
        {"source", &S::source, "what the logs are: the virtual rig, simulated, not a measurement"},
        {"frequency_hz", &S::frequency_hz, "the drive frequency, Hz (0 when not driven)"},
        {"drive_period_s", &S::drive_period_s, "the drive period, s (0 when not driven)"},
        {"drive", &S::drive, "the rig's drive: sine, ramp or none"},
        {"responses", &S::responses,
         "one per run: [{initial_state: [θ0 rad, θ̇0 rad/s], log, samples, period_code, period, "
         "amplitude_rad, attractor (letter), spectrum_peaks: [{frequency_hz, amplitude_rad, "
         "label}], lyapunov_per_s (number|null), lyapunov_estimate: {estimated, why | fit_from_s, "
         "fit_to_s, rise_e_folds, initial_distance, pairs}, notes, seed, lvm (file|null)}]",
         "array"},
        {"distinct_attractors", &S::distinct_attractors,
         "attractors told apart among the runs (0 when not driven)"},
        {"method", &S::method,
         "{transient_s, theta, velocity, samples_per_period, tolerance_rad, still_threshold_rad, "
         "velocity_scale_s, attractors_told_apart_by, lyapunov: {from, phases_per_period, "
         "horizon_periods, resolution, unit} | null, duration_s, bearing_friction_scale}",
         "object"},
        {"ramp", &S::ramp,
         "the coil commands' ramp {from_a: [A, A], to_a: [A, A]}, null without a ramp",
         "object|null"},
        {"truth", &S::truth, "the file of the rig's truth per run (logs/truth.json)"}};
    return f;
  }
};

// Logs (a user's or a rig experiment's) analysed as a measurement, one response per log.
struct LogsSummary {
  std::string source;
  double frequency_hz = 0.0;
  double drive_period_s = 0.0;
  std::string drive;
  nlohmann::json responses;
  std::int64_t distinct_attractors = 0;
  nlohmann::json method;
  nlohmann::json logs;
  static const std::vector<JsonField<LogsSummary>>& Fields() {
    using S = LogsSummary;
    static const std::vector<JsonField<S>> f{
        {"source", &S::source, "what the responses are read from: logs"},
        {"frequency_hz", &S::frequency_hz, "the spec's drive frequency, Hz (0 when not driven)"},
        {"drive_period_s", &S::drive_period_s, "the drive period, s (0 when not driven)"},
        {"drive", &S::drive, "sine or none"},
        {"responses", &S::responses,
         "one per log: [{initial_state: [θ0 rad, θ̇0 rad/s] from its first samples, log, samples, "
         "period_code, period, amplitude_rad, attractor (letter), spectrum_peaks: [{frequency_hz, "
         "amplitude_rad, label}], lyapunov_per_s (number|null), lyapunov_estimate: {estimated, "
         "why | fit_from_s, fit_to_s, rise_e_folds, initial_distance, pairs}, notes}]",
         "array"},
        {"distinct_attractors", &S::distinct_attractors,
         "attractors told apart among the logs (0 when not driven)"},
        {"method", &S::method,
         "{transient_s, theta, velocity, samples_per_period, tolerance_rad, still_threshold_rad, "
         "velocity_scale_s, attractors_told_apart_by, lyapunov: {from, phases_per_period, "
         "horizon_periods, resolution, unit} | null}",
         "object"},
        {"logs", &S::logs,
         "the logs read: [{experiment, run, file}] for a rig experiment's runs, [{file}] for files",
         "array"}};
    return f;
  }
};

// Model 1 or 2 fitted to logs by multiple shooting (also written as fit.json).
struct FitSummary {
  std::string model;
  bool ok = false;
  bool converged = false;
  std::string message;
  nlohmann::json parameters;
  nlohmann::json parameter_values;
  nlohmann::json offsets;
  nlohmann::json free;
  nlohmann::json correlation;
  bool identifiable = true;
  nlohmann::json warnings;
  double initial_cost = 0.0;
  double cost = 0.0;
  double rms_residual_rad = 0.0;
  double rms_continuity_rad = 0.0;
  double noise_rad = 0.0;
  double residual_to_noise = 0.0;
  bool explains_data_to_noise = true;
  double residual_scale = 1.0;
  double residual_lag1_correlation = 0.0;
  double interval_inflation = 1.0;
  std::string interval_method;
  std::int64_t profile_solves = 0;
  std::int64_t samples = 0;
  std::int64_t segments = 0;
  std::int64_t iterations = 0;
  double seconds = 0.0;
  double seconds_profile = 0.0;
  double seconds_drive_currents = 0.0;
  nlohmann::json logs;
  nlohmann::json options;
  std::string id;
  nlohmann::json sources;
  nlohmann::json against_rig_truth;
  static const std::vector<JsonField<FitSummary>>& Fields() {
    using S = FitSummary;
    static const std::vector<JsonField<S>> f{
        {"model", &S::model, "the fitted model: 1 or 2"},
        {"ok", &S::ok, "the solver converged and the covariance was computed"},
        {"converged", &S::converged, "the solver reported convergence"},
        {"message", &S::message, "the solver's report, or why the fit failed"},
        {"parameters", &S::parameters,
         "every parameter the model uses, by name: {key, symbol, unit, free, start, value, "
         "std_error, ci95: [lo, hi], ci95_linearised: [lo, hi], interval, open: [lo, hi], "
         "profile_solves} (numbers null where not computed)",
         "object"},
        {"parameter_values", &S::parameter_values,
         "the fitted parameter set by parameter key (alpha_rad included), as read back by "
         "parameters: {from_fit}",
         "object"},
        {"offsets", &S::offsets,
         "one per log: the angle offset, rad, as a parameters entry with source and "
         "revolutions_removed",
         "array"},
        {"free", &S::free, "the free parameters' names, in the order of correlation", "array"},
        {"correlation", &S::correlation,
         "the free parameters' correlation matrix, rows of numbers (null where not computed)",
         "array"},
        {"identifiable", &S::identifiable, "no identifiability warning"},
        {"warnings", &S::warnings, "identifiability and data notes (strings)", "array"},
        {"initial_cost", &S::initial_cost, "the solver's cost ½Σr² at the start"},
        {"cost", &S::cost, "the solver's cost ½Σr² at the end"},
        {"rms_residual_rad", &S::rms_residual_rad,
         "RMS residual over all samples of all logs, rad"},
        {"rms_continuity_rad", &S::rms_continuity_rad, "RMS θ mismatch at segment joins, rad"},
        {"noise_rad", &S::noise_rad, "the angle noise σ_θ used, rad"},
        {"residual_to_noise", &S::residual_to_noise,
         "RMS residual within the Huber threshold over the noise"},
        {"explains_data_to_noise", &S::explains_data_to_noise, "residual_to_noise is at most 1.2"},
        {"residual_scale", &S::residual_scale, "√(2 cost/(m − p)), in noise units"},
        {"residual_lag1_correlation", &S::residual_lag1_correlation,
         "lag-1 correlation of the residuals, clamped to [0, 0.99]"},
        {"interval_inflation", &S::interval_inflation,
         "the AR(1) widening √((1+ρ)/(1−ρ)) applied to the intervals"},
        {"interval_method", &S::interval_method, "how the 95 % intervals were computed"},
        {"profile_solves", &S::profile_solves, "re-solves of the profiles, all parameters"},
        {"samples", &S::samples, "samples fitted, all logs"},
        {"segments", &S::segments, "shooting segments, all logs"},
        {"iterations", &S::iterations, "solver iterations"},
        {"seconds", &S::seconds, "wall time of the whole fit, s"},
        {"seconds_profile", &S::seconds_profile, "of which the profile-likelihood re-solves, s"},
        {"seconds_drive_currents", &S::seconds_drive_currents,
         "of which the re-solves for the drive currents' uncertainty, s"},
        {"logs", &S::logs,
         "the fitted model over each log: [{source, currents, samples, rms_residual_rad}]",
         "array"},
        {"options", &S::options,
         "{segment_s, substeps, from_s, to_s (null: the log's end), continuity_weight, "
         "huber_scale, bound_factor, robust_rounds, velocity_half_window, current_half_window, "
         "current_harmonics, intervals}",
         "object"},
        {"id", &S::id, "the experiment's id"},
        {"sources", &S::sources,
         "the logs read: [{experiment, run, file}] for a rig experiment's runs, [{file}] for files",
         "array"},
        {"against_rig_truth", &S::against_rig_truth,
         "per free parameter and offset with a rig truth: {truth, value, relative_error, "
         "inside_ci95}; empty unless every log is a rig run",
         "object"}};
    return f;
  }
};

}  // namespace magpend
