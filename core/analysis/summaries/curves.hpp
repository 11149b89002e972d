// curves.hpp: the result summary of the two-parameter kind (pipeline/kinds/curves.hpp): what it
// writes as result.json's analysis.summary, read back by the figures, composites and the report.
// The struct's field table is its JSON and its JSON Schema (schemas/result.schema.json); the
// runner checks every summary against it (core/io/json_fields).
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/io/json_fields.hpp"

namespace magpend {

struct BifurcationCurvesSummary {
  nlohmann::json frequency_hz;
  nlohmann::json amplitude_a;
  nlohmann::json seeds;
  nlohmann::json curves;
  std::int64_t curves_followed = 0;
  std::int64_t events_not_followed = 0;
  std::int64_t shots = 0;
  double run_time_s = 0.0;
  nlohmann::json method;
  std::optional<std::string> over;
  std::optional<std::string> over_error;
  std::optional<nlohmann::json> map_comparison;
  static const std::vector<JsonField<BifurcationCurvesSummary>>& Fields() {
    using S = BifurcationCurvesSummary;
    static const std::vector<JsonField<S>> f{
        {"frequency_hz", &S::frequency_hz, "the plane's frequency range [from, to], Hz", "array"},
        {"amplitude_a", &S::amplitude_a, "the plane's amplitude range [from, to], A", "array"},
        {"seeds", &S::seeds,
         "[{frequency_hz, amplitude_a, period, initial_state, found, and when found: "
         "orbit_period, stable, multipliers, branch_ends, events, events_above_max_residual; "
         "else message}] per seed",
         "array"},
        {"curves", &S::curves,
         "[{curve, kind: fold|period_doubling, name, period, seed, start: {frequency_hz, "
         "amplitude_a}, points, frequency_range, amplitude_range, ends, shots, message}]",
         "array"},
        {"curves_followed", &S::curves_followed, "the curves followed"},
        {"events_not_followed", &S::events_not_followed,
         "branch events not followed because max_curves was reached"},
        {"shots", &S::shots, "shooting integrations, seeds' branches and curves together"},
        {"run_time_s", &S::run_time_s, "wall time of the analysis, s"},
        {"method", &S::method,
         "{curves, seeds, tolerance, steps: [min, initial, max], max_points, max_curves, "
         "solver}",
         "object"},
        {"over", &S::over, "the period_map experiment compared with, when one is named"},
        {"over_error", &S::over_error, "why the comparison with the period map could not be made"},
        {"map_comparison", &S::map_comparison,
         "{per_curve: [{samples, separating, separating_share}], samples, separating, "
         "separating_share, boundaries_with_periodic_side, boundaries_near_a_curve, "
         "boundaries_near_share, periodic_periodic_boundaries, periodic_periodic_near_a_curve, "
         "periodic_periodic_near_share, method}: the curves against the map's class boundaries",
         "object"}};
    return f;
  }
};

}  // namespace magpend
