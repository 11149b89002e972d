// quasi_static.hpp: the result summaries of the quasi-static protocol kinds (pipeline/kinds/
// quasi_static.hpp): a slow current ramp read for its equilibria and folds, and taps at a ladder
// of currents read as free decays, each against model equilibrium sweeps. Each struct's field
// table is its JSON and its JSON Schema (schemas/result.schema.json); the runner checks every
// summary against it (core/io/json_fields).
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/analysis/summaries/shared.hpp"
#include "core/io/json_fields.hpp"

namespace magpend {

struct EquilibriumRampSummary {
  std::string parameter;
  double held_current_a = 0.0;
  double from_a = 0.0;
  double to_a = 0.0;
  double ramp_s = 0.0;
  double hold_s = 0.0;
  double window_s = 0.0;
  double jump_rad = 0.0;
  double settle_s = 0.0;
  nlohmann::json folds;
  nlohmann::json two_states_share_by_claim;
  nlohmann::json agreement;
  std::string source;
  nlohmann::json logs;
  nlohmann::json models;
  std::optional<std::string> truth;
  static const std::vector<JsonField<EquilibriumRampSummary>>& Fields() {
    using S = EquilibriumRampSummary;
    const std::vector<JsonField<S>> own{
        {"parameter", &S::parameter, "the swept coil current: current_1_a or current_2_a"},
        {"held_current_a", &S::held_current_a, "the other coil's constant current, A"},
        {"from_a", &S::from_a, "the ramp's start and return current, A"},
        {"to_a", &S::to_a, "the ramp's far end, A"},
        {"ramp_s", &S::ramp_s, "each direction of the ramp, s"},
        {"hold_s", &S::hold_s, "held at from_a before the ramp, s"},
        {"window_s", &S::window_s, "the reading's averaging window, s"},
        {"jump_rad", &S::jump_rad, "a step of the window mean above this is a jump, rad"},
        {"settle_s", &S::settle_s, "windows this long after a jump left out, s"},
        {"folds", &S::folds,
         "the measured folds: [{direction: rising|falling, current_a, theta_before_rad, "
         "theta_after_rad}]",
         "array"},
        {"two_states_share_by_claim", &S::two_states_share_by_claim,
         "by claim number (1–3): the share of the settled current grid where the two directions "
         "show two states (null: none compared)",
         "object"},
        {"agreement", &S::agreement,
         "one per compared model: [{id, model, rms_theta_rad, max_abs_theta_rad, "
         "compared_windows, folds: [{direction, experiment_a, model_a, difference_a}] (null "
         "where unmatched), model_folds_unmatched: [fold], two_states_share_by_claim}]",
         "array"},
    };
    static const std::vector<JsonField<S>> f =
        WithProtocolSource(own, "the ids of the compared equilibrium_sweep experiments");
    return f;
  }
};

struct SmallOscillationsSummary {
  std::string parameter;
  double held_current_a = 0.0;
  double from_a = 0.0;
  double to_a = 0.0;
  std::int64_t levels = 0;
  std::int64_t taps = 0;
  std::int64_t fitted = 0;
  double tap_a = 0.0;
  double tap_s = 0.0;
  double decay_s = 0.0;
  nlohmann::json decays;
  nlohmann::json agreement;
  std::string source;
  nlohmann::json logs;
  nlohmann::json models;
  std::optional<std::string> truth;
  static const std::vector<JsonField<SmallOscillationsSummary>>& Fields() {
    using S = SmallOscillationsSummary;
    const std::vector<JsonField<S>> own{
        {"parameter", &S::parameter, "the swept coil current: current_1_a or current_2_a"},
        {"held_current_a", &S::held_current_a, "the other coil's constant current, A"},
        {"from_a", &S::from_a, "the first level, A"},
        {"to_a", &S::to_a, "the last level, A"},
        {"levels", &S::levels, "current levels, visited up then down (the top once)"},
        {"taps", &S::taps, "taps in the protocol (visits of the levels)"},
        {"fitted", &S::fitted, "taps whose free decay was fitted"},
        {"tap_a", &S::tap_a, "the tap: both coils' currents moved towards zero by this, A"},
        {"tap_s", &S::tap_s, "the tap's duration, s"},
        {"decay_s", &S::decay_s, "the free decay after each tap, s"},
        {"decays", &S::decays,
         "one per tap: [{level, current_a, ok, theta_eq_rad, re_per_s, im_per_s, frequency_hz, "
         "amplitude_rad, message (when not ok)}]",
         "array"},
        {"agreement", &S::agreement,
         "one per compared model: [{id, model, compared_decays, rms_re_difference_per_s, "
         "mean_re_difference_per_s, rms_im_difference_per_s, rms_frequency_difference_hz, "
         "rms_relative_frequency_difference, max_relative_frequency_difference, per_decay: "
         "[{current_a, theta_eq_rad, model_theta_rad, re_per_s: {experiment, model}, im_per_s: "
         "{experiment, model}}]}]",
         "array"},
    };
    static const std::vector<JsonField<S>> f =
        WithProtocolSource(own, "the ids of the compared equilibrium_sweep experiments");
    return f;
  }
};

}  // namespace magpend
