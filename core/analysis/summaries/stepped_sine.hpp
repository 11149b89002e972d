// stepped_sine.hpp: the result summaries of the stepped-sine protocol kinds (pipeline/kinds/
// stepped_sine.hpp): a ladder of drive frequencies or amplitudes stepped up and down and read
// visit by visit, and the ladder run at each of a set of amplitudes as a measured period map.
// Each struct's field table is its JSON and its JSON Schema (schemas/result.schema.json); the
// runner checks every summary against it (core/io/json_fields).
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/analysis/summaries/shared.hpp"
#include "core/io/json_fields.hpp"

namespace magpend {

struct SteppedSineSummary {
  std::string parameter;
  double from = 0.0;
  double to = 0.0;
  std::int64_t count = 0;
  bool down = true;
  std::int64_t visits = 0;
  std::int64_t read_visits = 0;
  double duration_s = 0.0;
  double settle_s = 0.0;
  std::int64_t sample_periods = 0;
  double tolerance_rad = 0.0;
  double prominence_rad = 0.0;
  std::int64_t max_period = 0;
  nlohmann::json initial_state;
  nlohmann::json sources;
  nlohmann::json hysteresis;
  nlohmann::json agreement;
  std::string source;
  nlohmann::json logs;
  nlohmann::json models;
  std::optional<std::string> truth;
  static const std::vector<JsonField<SteppedSineSummary>>& Fields() {
    using S = SteppedSineSummary;
    const std::vector<JsonField<S>> own{
        {"parameter", &S::parameter, "the stepped value: frequency_hz or amplitude_a (Im1 = Im2)"},
        {"from", &S::from, "the ladder's first value, Hz or A"},
        {"to", &S::to, "the ladder's last value, Hz or A"},
        {"count", &S::count, "values on the ladder"},
        {"down", &S::down, "the ladder is also run back down"},
        {"visits", &S::visits, "visits of the ladder's values in the protocol"},
        {"read_visits", &S::read_visits, "visits of the experiment read"},
        {"duration_s", &S::duration_s, "the protocol's length, s"},
        {"settle_s", &S::settle_s, "each value held before reading, s"},
        {"sample_periods", &S::sample_periods, "drive periods read at each visit"},
        {"tolerance_rad", &S::tolerance_rad, "strobe points closer than this are one, rad"},
        {"prominence_rad", &S::prominence_rad,
         "a maximum must stand this far above its neighbours, rad"},
        {"max_period", &S::max_period, "the longest period reported as itself"},
        {"initial_state", &S::initial_state, "[θ rad, θ̇ rad/s] at the start", "array"},
        {"sources", &S::sources,
         "the labels of the read sources: experiment, then the models simulated through the "
         "protocol",
         "array"},
        {"hysteresis", &S::hysteresis,
         "by source label: {compared_values, values_that_differ, ranges: [[lo, hi]] of the "
         "stepped value}",
         "object"},
        {"agreement", &S::agreement,
         "one per simulated model: [{model, compared_visits, same_class, same_class_share, "
         "rms_half_range_difference_rad, rms_theta_m_difference_rad, hysteresis_values, "
         "hysteresis_ranges: [[lo, hi]]}]",
         "array"},
    };
    static const std::vector<JsonField<S>> f =
        WithProtocolSource(own, "the ids of the compared harmonic_balance experiments");
    return f;
  }
};

struct SteppedSineMapSummary {
  nlohmann::json grid;
  nlohmann::json initial_state;
  double tolerance_rad = 0.0;
  double phase_rad = 0.0;
  double alpha_rad = 0.0;
  double settle_s = 0.0;
  std::int64_t sample_periods = 0;
  bool down = true;
  std::int64_t visits = 0;
  double duration_s = 0.0;
  nlohmann::json class_shares_rising;
  nlohmann::json class_shares_falling;
  nlohmann::json hysteresis;
  nlohmann::json agreement;
  std::string method;
  double no_oscillation_share = 0.0;
  double small_amplitude_no_oscillation_share = 0.0;
  std::string source;
  nlohmann::json logs;
  nlohmann::json models;
  std::optional<std::string> truth;
  static const std::vector<JsonField<SteppedSineMapSummary>>& Fields() {
    using S = SteppedSineMapSummary;
    const std::vector<JsonField<S>> own{
        {"grid", &S::grid,
         "{frequency_hz: [lowest Hz, highest Hz, count], amplitude_a: [first row A, last row A, "
         "count]}",
         "object"},
        {"initial_state", &S::initial_state, "[θ rad, θ̇ rad/s] at the start", "array"},
        {"tolerance_rad", &S::tolerance_rad, "strobe points closer than this are one, rad"},
        {"phase_rad", &S::phase_rad, "coil 2's lag, rad"},
        {"alpha_rad", &S::alpha_rad, "the pendulum's α, rad"},
        {"settle_s", &S::settle_s, "each visit held before reading, s"},
        {"sample_periods", &S::sample_periods, "drive periods read at each visit"},
        {"down", &S::down, "each row's ladder is also run back down"},
        {"visits", &S::visits, "visits read"},
        {"duration_s", &S::duration_s, "the protocol's length, s"},
        {"class_shares_rising", &S::class_shares_rising,
         "by period code (\"-1\"–\"11\"): the share of cells of the rising sweeps", "object"},
        {"class_shares_falling", &S::class_shares_falling,
         "by period code (\"-1\"–\"11\"): the share of cells of the falling sweeps", "object"},
        {"hysteresis", &S::hysteresis, "{cells_compared, cells_that_differ}", "object"},
        {"agreement", &S::agreement,
         "one per compared period_map: [{id, model, cells_compared, same_class_rising, "
         "same_class_falling, same_class_share_rising, same_coarse_class_share_rising, "
         "same_coarse_class_share_falling, same_coarse_class_share_either}]",
         "array"},
        {"method", &S::method, "how the map was measured and compared, in words"},
        {"no_oscillation_share", &S::no_oscillation_share,
         "share of the rising sweeps' cells at rest (code 0)"},
        {"small_amplitude_no_oscillation_share", &S::small_amplitude_no_oscillation_share,
         "the same among cells with 0 < Im <= small_amplitude_a (0 when there are none)"},
    };
    static const std::vector<JsonField<S>> f =
        WithProtocolSource(own, "the ids of the compared period_map experiments");
    return f;
  }
};

}  // namespace magpend
