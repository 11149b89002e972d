// trajectory.hpp: the result summary of the trajectory kind (pipeline/kinds/trajectory.hpp): what
// it writes as result.json's analysis.summary, read back by the figures, composites and the
// report. The struct's field table is its JSON and its JSON Schema (schemas/result.schema.json);
// the runner checks every summary against it (core/io/json_fields).
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/io/json_fields.hpp"

namespace magpend {

struct TrajectorySummary {
  std::int64_t samples = 0;
  std::int64_t maxima = 0;
  double max_abs_theta_rad = 0.0;
  double t_final_s = 0.0;
  nlohmann::json solver_stats;
  std::optional<double> energy_initial_j;
  std::optional<double> energy_final_j;
  static const std::vector<JsonField<TrajectorySummary>>& Fields() {
    using S = TrajectorySummary;
    static const std::vector<JsonField<S>> f{
        {"samples", &S::samples, "rows of the trajectory table, the initial state included"},
        {"maxima", &S::maxima, "local maxima of θ (θ̇ crossing zero downwards)"},
        {"max_abs_theta_rad", &S::max_abs_theta_rad, "the largest |θ| of the samples, rad"},
        {"t_final_s", &S::t_final_s, "the time the integration reached, s"},
        {"solver_stats", &S::solver_stats, "{steps, rhs_evaluations, failed_steps}", "object"},
        {"energy_initial_j", &S::energy_initial_j,
         "constant currents: the energy J θ̇²/2 + U(θ) at the start, J"},
        {"energy_final_j", &S::energy_final_j, "constant currents: the energy at the end, J"}};
    return f;
  }
};

}  // namespace magpend
