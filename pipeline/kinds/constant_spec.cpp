// constant_spec.cpp: the spec side of the equilibria, equilibrium sweeps, potentials and the rig
// view kinds: how each reads its keys, cuts the quick profile, names its tables and estimates its
// cost. It needs no solver: the spec fuzzer links it alone.
#include "pipeline/kinds/constant.hpp"

#include <algorithm>
#include <cmath>

#include "core/analysis/tables.hpp"
#include "pipeline/spec/read_options.hpp"
#include "pipeline/spec/spec.hpp"

namespace magpend {
namespace {

using spec_detail::kPi;
using spec_detail::MapReader;
using spec_detail::Range;

}  // namespace

// --- equilibria -------------------------------------------------------------------------------

EquilibriaAnalysis EquilibriaAnalysis::Read(MapReader& m, const ExperimentSpec&) {
  EquilibriaAnalysis a;
  spec_detail::ReadEquilibriaOptions(m, &a.options);
  return a;
}

Cost EquilibriaAnalysis::Estimate(const ExperimentSpec&) const {
  const double n = options.grid_points;
  return {.steps = n, .bytes = 32.0 * n, .what = Cost::Num(n) + " torque evaluations"};
}

void EquilibriaAnalysis::Quick() { options.grid_points = std::min(options.grid_points, 4001); }

std::vector<TableSchema> EquilibriaAnalysis::Tables(const EquilibriaAnalysis&) {
  return {tables::kEquilibria};
}

// --- equilibrium sweep -------------------------------------------------------------------------

EquilibriumSweepAnalysis EquilibriumSweepAnalysis::Read(MapReader& m, const ExperimentSpec&) {
  EquilibriumSweepAnalysis a;
  if (auto p = m.TakeChoice("parameter", {"current_1_a", "current_2_a"})) a.parameter = *p;
  a.from_a = m.RequireNumber("from_a", Range{-10, 10}).value_or(a.from_a);
  a.to_a = m.RequireNumber("to_a", Range{-10, 10}).value_or(a.to_a);
  if (auto c = m.TakeInteger("count", 2, 1000000)) a.count = static_cast<int>(*c);
  if (!(a.to_a > a.from_a)) m.Error("to_a", "to_a must exceed from_a");
  spec_detail::ReadEquilibriaOptions(m, &a.options);
  return a;
}

Cost EquilibriumSweepAnalysis::Estimate(const ExperimentSpec&) const {
  const double n = options.grid_points;
  return {.steps = count * n,
          .bytes = 32.0 * n + Cost::TableBytes(5.0 * count, 14),
          .what = Cost::Num(count) + " values × " + Cost::Num(n) + " torque evaluations"};
}

void EquilibriumSweepAnalysis::Quick() {
  count = std::min(count, 101);
  options.grid_points = std::min(options.grid_points, 4001);
}

std::vector<TableSchema> EquilibriumSweepAnalysis::Tables(const EquilibriumSweepAnalysis& a) {
  const std::string column = a.parameter == "current_1_a" ? "i1_a" : "i2_a";
  return {tables::SweptEquilibria(column), tables::ApproximateRoots(column)};
}

// --- potential ---------------------------------------------------------------------------------

PotentialAnalysis PotentialAnalysis::Read(MapReader& m, const ExperimentSpec&) {
  PotentialAnalysis a;
  if (auto v = m.TakeInteger("points", 3, 10000000)) a.options.points = static_cast<int>(*v);
  a.options.theta_min_rad =
      m.TakeNumber("theta_min_rad", a.options.theta_min_rad, Range{-10 * kPi, 10 * kPi});
  a.options.theta_max_rad =
      m.TakeNumber("theta_max_rad", a.options.theta_max_rad, Range{-10 * kPi, 10 * kPi});
  if (auto v = m.TakeInteger("grid_points", 3, 100000000))
    a.options.equilibria.grid_points = static_cast<int>(*v);
  std::string why;
  if (!a.options.IsValid(&why)) m.Error("theta_max_rad", why);
  return a;
}

Cost PotentialAnalysis::Estimate(const ExperimentSpec&) const {
  const double n = options.points, g = options.equilibria.grid_points;
  return {.steps = n + g,
          .bytes = 32.0 * g + 16.0 * n + Cost::TableBytes(n, 2),
          .what = Cost::Num(n) + " points + " + Cost::Num(g) + " torque evaluations"};
}

void PotentialAnalysis::Quick() { options.points = std::min(options.points, 1001); }

std::vector<TableSchema> PotentialAnalysis::Tables(const PotentialAnalysis&) {
  return {tables::kPotential, tables::kExtrema};
}

// --- rig view ----------------------------------------------------------------------------------

RigViewAnalysis RigViewAnalysis::Read(MapReader& m, const ExperimentSpec&) {
  RigViewAnalysis a;
  a.theta_rad = m.TakeNumber("theta_rad", a.theta_rad, Range{-3.2, 3.2});
  return a;
}

Cost RigViewAnalysis::Estimate(const ExperimentSpec&) const { return {.what = "one pose"}; }

std::vector<TableSchema> RigViewAnalysis::Tables(const RigViewAnalysis&) {
  return {tables::kGeometry};
}

}  // namespace magpend
