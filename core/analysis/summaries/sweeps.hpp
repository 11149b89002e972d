// sweeps.hpp: the result summaries of the kinds on the ensemble integrator (pipeline/kinds/
// sweeps.hpp): period maps over (Im1 = Im2, f) and basins of attraction at constant currents.
// Each struct's field table is its JSON and its JSON Schema (schemas/result.schema.json); the
// runner checks every summary against it (core/io/json_fields).
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/io/json_fields.hpp"

namespace magpend {

struct PeriodMapSummary {
  nlohmann::json grid;
  double phase_rad = 0.0;
  double alpha_rad = 0.0;
  nlohmann::json initial_state;
  std::int64_t transient_periods = 0;
  std::int64_t sample_periods = 0;
  std::string method;
  std::int64_t steps_per_period_min = 0;
  double max_step_s = 0.0;
  double rtol = 0.0;
  double atol = 0.0;
  nlohmann::json early_exit;
  double tolerance_rad = 0.0;
  double still_threshold_rad = 0.0;
  double velocity_scale_s = 0.0;
  nlohmann::json engine;
  std::int64_t cells = 0;
  double seconds = 0.0;
  double cells_per_second = 0.0;
  double mean_periods_integrated = 0.0;
  nlohmann::json class_shares;
  double no_oscillation_share = 0.0;
  double small_amplitude_no_oscillation_share = 0.0;
  nlohmann::json sensitivity;
  double sensitivity_min_share = 0.0;
  nlohmann::json reference;
  std::optional<nlohmann::json> attractor_map;
  static const std::vector<JsonField<PeriodMapSummary>>& Fields() {
    using S = PeriodMapSummary;
    static const std::vector<JsonField<S>> f{
        {"grid", &S::grid,
         "{frequency_hz: [from Hz, to Hz, count], amplitude_a: [from A, to A, count], "
         "amplitudes: \"Im1 = Im2\"}",
         "object"},
        {"phase_rad", &S::phase_rad, "coil 2's lag, rad"},
        {"alpha_rad", &S::alpha_rad, "the pendulum's α, rad"},
        {"initial_state", &S::initial_state, "[θ0 rad, θ̇0 rad/s] of every cell", "array"},
        {"transient_periods", &S::transient_periods, "drive periods discarded"},
        {"sample_periods", &S::sample_periods, "strobe samples kept"},
        {"method", &S::method, "the integration method: rk4 or dopri5"},
        {"steps_per_period_min", &S::steps_per_period_min, "RK4 steps per drive period at least"},
        {"max_step_s", &S::max_step_s, "the largest step, s"},
        {"rtol", &S::rtol, "dopri5's relative tolerance (null for rk4)"},
        {"atol", &S::atol, "dopri5's absolute tolerance (null for rk4)"},
        {"early_exit", &S::early_exit, "{enabled, tolerance_rad, repeats, cells_exited_share}",
         "object"},
        {"tolerance_rad", &S::tolerance_rad, "strobe points closer than this are one, rad"},
        {"still_threshold_rad", &S::still_threshold_rad,
         "rest (code 0): strobe angles and amplitude within this, rad"},
        {"velocity_scale_s", &S::velocity_scale_s, "the weight of θ̇ in strobe-point distances, s"},
        {"engine", &S::engine, "{integrator, simd_target, lanes, threads}", "object"},
        {"cells", &S::cells, "cells of the map"},
        {"seconds", &S::seconds, "wall time of the map (without the checks), s"},
        {"cells_per_second", &S::cells_per_second, "cells over seconds, 1/s"},
        {"mean_periods_integrated", &S::mean_periods_integrated,
         "drive periods integrated per cell, on average"},
        {"class_shares", &S::class_shares, "by period code (\"-1\"–\"11\"): the share of cells",
         "object"},
        {"no_oscillation_share", &S::no_oscillation_share, "share of cells at rest (code 0)"},
        {"small_amplitude_no_oscillation_share", &S::small_amplitude_no_oscillation_share,
         "the same among cells with 0 < Im <= small_amplitude_a (0 when there are none)"},
        {"sensitivity", &S::sensitivity,
         "one per variant of the computation: [{variant, compared, kept, share}]", "array"},
        {"sensitivity_min_share", &S::sensitivity_min_share,
         "the least share kept over the variants (null without variants)"},
        {"reference", &S::reference,
         "the SUNDIALS sample against the map: {solver, compared, same_class, same_class_share, "
         "periodic_cycles_checked, periodic_cycles_closed, max_closure_rad, seconds}",
         "object"},
        {"attractor_map", &S::attractor_map,
         "only with settle_cap_periods > 0: {settle_cap_periods, candidates, settled_late, "
         "settled_late_share, unclassified_share_fixed, unclassified_share_attractor, "
         "class_shares, seconds, claims_fixed_transient: [claim], claims_attractor_map: [claim], "
         "method}",
         "object"}};
    return f;
  }
};

struct BasinsSummary {
  nlohmann::json grid;
  nlohmann::json currents_a;
  std::string method;
  double step_s = 0.0;
  nlohmann::json check_steps;
  double check_interval_s = 0.0;
  double rtol = 0.0;
  double atol = 0.0;
  double max_step_s = 0.0;
  double accepted_steps = 0.0;
  double rejected_steps = 0.0;
  double max_time_s = 0.0;
  bool energy_exit = true;
  bool mirror_symmetry_used = false;
  nlohmann::json engine;
  std::int64_t cells = 0;
  double seconds = 0.0;
  double cells_per_second = 0.0;
  nlohmann::json stable_equilibria;
  double none_fraction = 0.0;
  double diverged_fraction = 0.0;
  double instant_fraction = 0.0;
  double mean_capture_time_s = 0.0;
  nlohmann::json exit_check;
  nlohmann::json reference;
  nlohmann::json basin_structure;
  static const std::vector<JsonField<BasinsSummary>>& Fields() {
    using S = BasinsSummary;
    static const std::vector<JsonField<S>> f{
        {"grid", &S::grid,
         "{theta_rad: [min rad, max rad, count], velocity_rad_per_s: [min rad/s, max rad/s, "
         "count], cells: how the cell centres lie}",
         "object"},
        {"currents_a", &S::currents_a, "[I1 A, I2 A], the drive's constant currents", "array"},
        {"method", &S::method, "the integration method: rk4 or dopri5"},
        {"step_s", &S::step_s, "the RK4 step, s (null for dopri5)"},
        {"check_steps", &S::check_steps, "RK4 steps between capture tests (null for dopri5)",
         "integer|null"},
        {"check_interval_s", &S::check_interval_s, "simulated time between capture tests, s"},
        {"rtol", &S::rtol, "dopri5's relative tolerance (null for rk4)"},
        {"atol", &S::atol, "dopri5's absolute tolerance (null for rk4)"},
        {"max_step_s", &S::max_step_s, "dopri5's largest step, s (null for rk4)"},
        {"accepted_steps", &S::accepted_steps,
         "dopri5's accepted steps over the grid's integrated cells (null for rk4)"},
        {"rejected_steps", &S::rejected_steps,
         "dopri5's rejected steps over the grid's integrated cells (null for rk4)"},
        {"max_time_s", &S::max_time_s, "the time limit per cell, s"},
        {"energy_exit", &S::energy_exit, "a cell stops once captured by a well"},
        {"mirror_symmetry_used", &S::mirror_symmetry_used,
         "half the grid came from the mirror symmetry"},
        {"engine", &S::engine, "{integrator, simd_target, lanes, threads}", "object"},
        {"cells", &S::cells, "cells of the grid"},
        {"seconds", &S::seconds, "wall time of the grid, s"},
        {"cells_per_second", &S::cells_per_second, "cells over seconds, 1/s"},
        {"stable_equilibria", &S::stable_equilibria,
         "the labelled stable equilibria: [{label, theta_rad, fraction of the cells}]", "array"},
        {"none_fraction", &S::none_fraction, "share of cells not captured within max_time_s"},
        {"diverged_fraction", &S::diverged_fraction, "share of cells that diverged"},
        {"instant_fraction", &S::instant_fraction, "share of cells labelled without integration"},
        {"mean_capture_time_s", &S::mean_capture_time_s, "mean time to capture, s"},
        {"exit_check", &S::exit_check,
         "the sample rerun without the energy exit: {what, compared, agree}", "object"},
        {"reference", &S::reference,
         "the SUNDIALS sample: {what, reference_time_s, compared, agree, seconds}", "object"},
        {"basin_structure", &S::basin_structure,
         "how predictable the final state is (core/analysis/basin_structure.hpp): {ok, message, "
         "basins, box_cells, entropy, boundary_entropy, boxes, boundary_boxes, fractal_by_log2, "
         "epsilons_cells, uncertain_shares, alpha, alpha_ci95, dimension, wada_distance_cells, "
         "wada}",
         "object"}};
    return f;
  }
};

}  // namespace magpend
