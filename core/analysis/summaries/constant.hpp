// constant.hpp: the result summaries of the kinds under constant currents (pipeline/kinds/
// constant.hpp): what each writes as result.json's analysis.summary, read back by the figures,
// composites and the report. Each struct's field table is its JSON and its JSON Schema
// (schemas/result.schema.json); the runner checks every summary against it (core/io/json_fields).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/io/json_fields.hpp"

namespace magpend {

struct EquilibriaSummary {
  nlohmann::json equilibria;
  nlohmann::json options;
  std::int64_t count = 0;
  std::int64_t stable_count = 0;
  static const std::vector<JsonField<EquilibriaSummary>>& Fields() {
    using S = EquilibriaSummary;
    static const std::vector<JsonField<S>> f{
        {"equilibria", &S::equilibria,
         "[{theta_rad, stable, type, label, degenerate, residual_nm, eigenvalues: [[re, im], "
         "[re, im]] (1/s)}] in θ order",
         "array"},
        {"options", &S::options,
         "{theta_min_rad, theta_max_rad, grid_points, degenerate_torque_nm, method}: the search",
         "object"},
        {"count", &S::count, "the equilibria found"},
        {"stable_count", &S::stable_count, "the stable ones among them"}};
    return f;
  }
};

struct EquilibriumSweepSummary {
  std::string parameter;
  double from_a = 0.0;
  double to_a = 0.0;
  std::int64_t count = 0;
  nlohmann::json options;
  nlohmann::json segments;
  nlohmann::json approximate_roots;
  static const std::vector<JsonField<EquilibriumSweepSummary>>& Fields() {
    using S = EquilibriumSweepSummary;
    static const std::vector<JsonField<S>> f{
        {"parameter", &S::parameter, "the swept current: current_1_a or current_2_a"},
        {"from_a", &S::from_a, "the first current, A"},
        {"to_a", &S::to_a, "the last current, A"},
        {"count", &S::count, "the swept values"},
        {"options", &S::options,
         "{theta_min_rad, theta_max_rad, grid_points, degenerate_torque_nm, method}: the search "
         "at each value",
         "object"},
        {"segments", &S::segments,
         "[{from_a, to_a, equilibria, stable}]: runs of values (A) with the same counts", "array"},
        {"approximate_roots", &S::approximate_roots,
         "model 1: the approximate roots against the exact ones {sweep_points, "
         "points_where_count_matches_paper_case, compared_roots, max_deviation_rad, "
         "mean_deviation_rad, max_deviation_by_label_rad, tolerance_rad, ...}; other models: a "
         "string saying why not applicable",
         "object|string"}};
    return f;
  }
};

struct PotentialSummary {
  std::int64_t wells = 0;
  std::string shape;
  double asymmetry = 0.0;
  nlohmann::json extrema;
  std::int64_t points = 0;
  static const std::vector<JsonField<PotentialSummary>>& Fields() {
    using S = PotentialSummary;
    static const std::vector<JsonField<S>> f{
        {"wells", &S::wells, "the potential's minima over one turn"},
        {"shape", &S::shape, "monostable, bistable or tristable, by the wells"},
        {"asymmetry", &S::asymmetry, "the wells' depth asymmetry (docs/model.md)"},
        {"extrema", &S::extrema,
         "[{theta_rad, potential_j, kind: minimum|maximum, label}] in θ order", "array"},
        {"points", &S::points, "the θ grid's points"}};
    return f;
  }
};

struct RigViewSummary {
  double theta_rad = 0.0;
  nlohmann::json points;
  nlohmann::json coils;
  double magnetic_torque_nm = 0.0;
  double static_torque_nm = 0.0;
  static const std::vector<JsonField<RigViewSummary>>& Fields() {
    using S = RigViewSummary;
    static const std::vector<JsonField<S>> f{
        {"theta_rad", &S::theta_rad, "the drawn pose's angle, rad"},
        {"points", &S::points,
         "the geometry table's point names in row order: pivot, magnet, coil_1_face, "
         "coil_2_face",
         "array"},
        {"coils", &S::coils,
         "[{coil, axis_rad, current_a, magnet_distance_m, torque_nm}]: each coil alone at the "
         "pose",
         "array"},
        {"magnetic_torque_nm", &S::magnetic_torque_nm, "both coils' magnetic torque, N·m"},
        {"static_torque_nm", &S::static_torque_nm,
         "the coils' torque less the restoring torque (zero at an equilibrium), N·m"}};
    return f;
  }
};

}  // namespace magpend
