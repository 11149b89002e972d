// orbits.hpp: the result summaries of the periodic-orbit kinds (pipeline/kinds/orbits.hpp): what
// each writes as result.json's analysis.summary, read back by the figures, composites and the
// report. Each struct's field table is its JSON and its JSON Schema (schemas/result.schema.json);
// the runner checks every summary against it (core/io/json_fields).
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/io/json_fields.hpp"

namespace magpend {

struct PeriodicOrbitSummary {
  nlohmann::json orbits;
  std::string search;
  nlohmann::json per_period;
  std::int64_t strobe_points_searched = 0;
  std::int64_t orbits_found = 0;
  std::int64_t stable_orbits = 0;
  std::int64_t guesses = 0;
  nlohmann::json initial_state;
  double run_time_s = 0.0;
  nlohmann::json method;
  static const std::vector<JsonField<PeriodicOrbitSummary>>& Fields() {
    using S = PeriodicOrbitSummary;
    static const std::vector<JsonField<S>> f{
        {"orbits", &S::orbits,
         "[{period, stable, strobe: [[θ, θ̇], ...], multipliers: [{real, imag, abs}], residual, "
         "iterations, theta_max_rad}] per orbit found",
         "array"},
        {"search", &S::search, "how guesses were found: attractor or close_returns"},
        {"per_period", &S::per_period,
         "[{period, guesses, orbits, unstable, max_abs_multiplier_range: [min, max], "
         "max_residual}] per period up to max_period",
         "array"},
        {"strobe_points_searched", &S::strobe_points_searched,
         "strobe points of the trajectory searched for close returns"},
        {"orbits_found", &S::orbits_found, "the distinct orbits found"},
        {"stable_orbits", &S::stable_orbits, "the stable ones among them"},
        {"guesses", &S::guesses, "close returns shot from"},
        {"initial_state", &S::initial_state, "the trajectory's start [θ rad, θ̇ rad/s]", "array"},
        {"run_time_s", &S::run_time_s, "wall time of the analysis, s"},
        {"method", &S::method,
         "{transient_periods, search_periods, max_period, radius, tolerance, max_residual, "
         "max_guesses_per_period, nodes_per_period, solver, shooting}",
         "object"}};
    return f;
  }
};

struct ContinuationSummary {
  std::string parameter;
  double start = 0.0;
  double from = 0.0;
  double to = 0.0;
  std::int64_t period = 0;
  nlohmann::json start_state;
  bool start_stable = false;
  nlohmann::json start_multipliers;
  std::int64_t orbits_at_start = 0;
  std::int64_t points = 0;
  std::int64_t stable_points = 0;
  nlohmann::json covered;
  nlohmann::json events;
  std::string end_up;
  std::string end_down;
  std::int64_t shots = 0;
  nlohmann::json cascade;
  double run_time_s = 0.0;
  nlohmann::json method;
  std::optional<std::string> over;
  std::optional<std::string> over_error;
  std::optional<nlohmann::json> simulation_check;
  std::optional<nlohmann::json> period_doubling_check;
  std::optional<std::int64_t> brute_force_doublings;
  std::optional<std::int64_t> doublings_compared;
  std::optional<std::int64_t> doublings_within_step;
  static const std::vector<JsonField<ContinuationSummary>>& Fields() {
    using S = ContinuationSummary;
    static const std::vector<JsonField<S>> f{
        {"parameter", &S::parameter,
         "the continued parameter: frequency_hz, amplitude_a, phase_rad or alpha_rad"},
        {"start", &S::start, "the parameter value the orbit is found at (Hz, A or rad)"},
        {"from", &S::from, "the branch's lower parameter bound"},
        {"to", &S::to, "the branch's upper parameter bound"},
        {"period", &S::period, "the starting orbit's period, drive periods"},
        {"start_state", &S::start_state, "the starting orbit's state at t0 [θ rad, θ̇ rad/s]",
         "array"},
        {"start_stable", &S::start_stable, "whether the starting orbit is stable"},
        {"start_multipliers", &S::start_multipliers,
         "the starting orbit's Floquet multipliers [{real, imag, abs}]", "array"},
        {"orbits_at_start", &S::orbits_at_start, "the orbits found at the start"},
        {"points", &S::points, "the main branch's points, both directions"},
        {"stable_points", &S::stable_points, "the stable ones among them"},
        {"covered", &S::covered,
         "the main branch's parameter range [from, to] (null when it has no point)", "array"},
        {"events", &S::events,
         "[{kind, name, branch (0 main, n the n-th switched), <parameter>: value, period, "
         "theta_max_rad, state, multipliers, located}] bifurcation points of every branch",
         "array"},
        {"end_up", &S::end_up, "why the continuation upwards ended"},
        {"end_down", &S::end_down, "why the continuation downwards ended, or \"not run\""},
        {"shots", &S::shots, "shooting integrations of the main branch, both directions"},
        {"cascade", &S::cascade,
         "[{branch, level, parent_branch, from_period, period, at, multiplier_at_switch: [re, "
         "im], offset, ok, message, points, stable_points, covered, events, end, shots}] "
         "branches switched onto at period doublings",
         "array"},
        {"run_time_s", &S::run_time_s, "wall time of the analysis, s"},
        {"method", &S::method,
         "{continuation, shooting, nodes_per_period, max_residual, max_multiplier, tolerance, "
         "steps: [min, initial, max], max_points, solver, test_functions, "
         "switch_at_period_doubling, branch_switching, switch_offset}",
         "object"},
        {"over", &S::over, "the experiment compared with, when one is named"},
        {"over_error", &S::over_error, "why the comparison with that experiment failed"},
        {"simulation_check", &S::simulation_check,
         "over a harmonic balance (parameter amplitude_a): its simulations against the branch "
         "{model, compared, on_branch, tolerance_rad, largest_difference_on_branch_rad, values: "
         "[{amplitude_a, simulated_theta_m_rad, branch_theta_m_rad, difference_rad}], method}",
         "object"},
        {"period_doubling_check", &S::period_doubling_check,
         "over a bifurcation diagram: [{continuation, period, branch, and when matched: "
         "brute_force, brute_force_branch, difference, sweep_step, within_step}] per period "
         "doubling found",
         "array"},
        {"brute_force_doublings", &S::brute_force_doublings,
         "period doublings of the diagram's period codes"},
        {"doublings_compared", &S::doublings_compared,
         "period doublings matched with one of the diagram's"},
        {"doublings_within_step", &S::doublings_within_step,
         "matched ones within one sweep step of the diagram's"}};
    return f;
  }
};

}  // namespace magpend
