#include "pipeline/kinds/constant.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <complex>
#include <limits>

#include "core/analysis/claims.hpp"
#include "core/analysis/tables.hpp"
#include "core/model/pendulum.hpp"
#include "pipeline/spec/read_options.hpp"
#include "pipeline/spec/spec.hpp"

namespace magpend {
namespace {

using spec_detail::kPi;
using spec_detail::MapReader;
using spec_detail::Range;
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

nlohmann::json Complex(std::complex<double> z) {
  return nlohmann::json::array({z.real(), z.imag()});
}

nlohmann::json OptionsJson(const EquilibriaOptions& o) {
  return {
      {"theta_min_rad", o.theta_min_rad},
      {"theta_max_rad", o.theta_max_rad},
      {"grid_points", o.grid_points},
      {"degenerate_torque_nm", o.degenerate_torque_nm},
      {"method",
       "critical points of F bracketed on the grid, then safeguarded Newton per monotone piece"}};
}

void AddEquilibriaRows(const EquilibriaResult& r, const double* sweep_value, Table* t) {
  for (std::size_t k = 0; k < r.equilibria.size(); ++k) {
    const Equilibrium& e = r.equilibria[k];
    std::vector<double> row;
    if (sweep_value) row.push_back(*sweep_value);
    row.insert(row.end(),
               {static_cast<double>(k), e.theta_rad, e.stable ? 1.0 : 0.0, e.degenerate ? 1.0 : 0.0,
                e.eigenvalues[0].real(), e.eigenvalues[0].imag(), e.eigenvalues[1].real(),
                e.eigenvalues[1].imag()});
    t->AddRow(std::move(row));
  }
}

// The sweep's segments of constant (equilibria, stable) counts, extended by value v.
void ExtendSegments(double v, const EquilibriaResult& r, nlohmann::json* segments) {
  const int n = static_cast<int>(r.equilibria.size()), st = r.StableCount();
  if (!segments->empty() && segments->back()["equilibria"] == n &&
      segments->back()["stable"] == st) {
    segments->back()["to_a"] = v;
    return;
  }
  segments->push_back({{"from_a", v}, {"to_a", v}, {"equilibria", n}, {"stable", st}});
}

// One row of the approximate_roots table: the roots of Eq. (13), whether the paper's case
// expects each, and, where the exact count equals the expected one, each root's deviation from
// the exact root of the same letter (accumulated into *cmp).
std::vector<double> CompareApproximateRoots(const EquilibriaResult& r, const ApproximateRoots& ar,
                                            double v, RootComparison* cmp, double* deviation_sum) {
  std::vector<double> row = {v};
  for (double th : ar.theta_rad) row.push_back(th);
  int expected_count = 0;
  for (bool e : ar.expected) row.push_back(e ? 1.0 : 0.0), expected_count += e;
  ++cmp->points;
  std::array<double, 5> dev;
  dev.fill(kNaN);
  if (expected_count == static_cast<int>(r.equilibria.size())) {
    ++cmp->count_matches;
    for (const Equilibrium& e : r.equilibria) {
      const auto it =
          std::find(ApproximateRoots::kLabels.begin(), ApproximateRoots::kLabels.end(), e.label);
      if (it == ApproximateRoots::kLabels.end()) continue;
      const std::size_t j = static_cast<std::size_t>(it - ApproximateRoots::kLabels.begin());
      if (std::isnan(ar.theta_rad[j])) {
        ++cmp->missing_approximations;
        continue;
      }
      dev[j] = std::abs(e.theta_rad - ar.theta_rad[j]);
      ++cmp->compared_roots;
      *deviation_sum += dev[j];
      cmp->max_deviation_rad = std::max(cmp->max_deviation_rad, dev[j]);
      cmp->per_label[e.label] = std::max(cmp->per_label.value(e.label, 0.0), dev[j]);
    }
  }
  for (double d : dev) row.push_back(d);
  return row;
}

}  // namespace

nlohmann::json EquilibriaToJson(const EquilibriaResult& r) {
  nlohmann::json list = nlohmann::json::array();
  for (const Equilibrium& e : r.equilibria) {
    list.push_back({{"theta_rad", e.theta_rad},
                    {"stable", e.stable},
                    {"type", e.type},
                    {"label", e.label},
                    {"degenerate", e.degenerate},
                    {"residual_nm", e.residual_nm},
                    {"eigenvalues", {Complex(e.eigenvalues[0]), Complex(e.eigenvalues[1])}}});
  }
  return {{"equilibria", list}};
}

// --- equilibria -------------------------------------------------------------------------------

AnalysisOutput EquilibriaAnalysis::Run(const RunContext& ctx) const {
  const auto& a = *this;
  const Pendulum& p = ctx.pendulum;
  const ExperimentSpec& s = ctx.spec;
  AnalysisOutput out;
  const Currents c = s.drive.constant;
  const EquilibriaResult r = FindEquilibria(p, c, a.options);
  out.ok = r.ok;
  out.message = r.message;
  out.summary = EquilibriaToJson(r);
  out.summary["options"] = OptionsJson(a.options);
  out.summary["count"] = r.equilibria.size();
  out.summary["stable_count"] = r.StableCount();
  Table t = tables::kEquilibria.Make();
  AddEquilibriaRows(r, nullptr, &t);
  out.tables.push_back(std::move(t));
  return out;
}

// --- equilibrium sweep -------------------------------------------------------------------------

AnalysisOutput EquilibriumSweepAnalysis::Run(const RunContext& ctx) const {
  const auto& a = *this;
  const Pendulum& p = ctx.pendulum;
  const ExperimentSpec& s = ctx.spec;
  AnalysisOutput out;
  const bool sweep_i1 = a.parameter == "current_1_a";
  const std::string column = sweep_i1 ? "i1_a" : "i2_a";
  Table eq_table = tables::SweptEquilibria(column).Make();
  Table approx = tables::ApproximateRoots(column).Make();
  const bool approx_applies = s.model == ModelKind::kCharges;

  RootComparison cmp;
  double deviation_sum = 0.0;
  std::vector<Claim> per_point_claims;
  std::vector<double> swept;
  nlohmann::json segments = nlohmann::json::array();
  for (int k = 0; k < a.count; ++k) {
    const double v = a.from_a + (a.to_a - a.from_a) * k / (a.count - 1);
    Currents c = s.drive.constant;
    (sweep_i1 ? c.i1_a : c.i2_a) = v;
    const EquilibriaResult r = FindEquilibria(p, c, a.options);
    if (!r.ok) return AnalysisOutput::Failed(r.message);
    AddEquilibriaRows(r, &v, &eq_table);
    ExtendSegments(v, r, &segments);
    per_point_claims.push_back(EquilibriumCountClaim(r, c, std::nullopt));
    swept.push_back(v);
    if (!approx_applies) continue;
    approx.AddRow(CompareApproximateRoots(r, ComputeApproximateRoots(p.parameters(), c), v, &cmp,
                                          &deviation_sum));
  }
  cmp.mean_deviation_rad = cmp.compared_roots ? deviation_sum / cmp.compared_roots : 0.0;
  out.summary = {{"parameter", a.parameter},
                 {"from_a", a.from_a},
                 {"to_a", a.to_a},
                 {"count", a.count},
                 {"options", OptionsJson(a.options)},
                 {"segments", segments}};
  for (const Claim& c : AggregateSweepClaims(per_point_claims, swept, column))
    out.claims.push_back(c.ToJson());
  out.tables.push_back(std::move(eq_table));
  if (approx_applies) {
    constexpr double kTolerance = 0.02;  // rad, about 1.1°: agreement visible at the figure's scale
    const Claim claim = ApproximateRootsClaim(cmp, kTolerance);
    out.summary["approximate_roots"] = claim.evidence;
    out.claims.push_back(claim.ToJson());
    out.tables.push_back(std::move(approx));
  } else {
    out.summary["approximate_roots"] = "not applicable: Eqs. (11)–(13) are written for model 1";
  }
  return out;
}

// --- potential ---------------------------------------------------------------------------------

AnalysisOutput PotentialAnalysis::Run(const RunContext& ctx) const {
  const auto& a = *this;
  const Pendulum& p = ctx.pendulum;
  const ExperimentSpec& s = ctx.spec;
  AnalysisOutput out;
  const Currents c = s.drive.constant;
  const PotentialResult r = ComputePotential(p, c, a.options);
  out.ok = r.ok;
  out.message = r.message;
  if (!r.ok) return out;
  Table pot = tables::kPotential.Make();
  for (std::size_t k = 0; k < r.theta_rad.size(); ++k)
    pot.AddRow({r.theta_rad[k], r.potential_j[k]});
  Table ext = tables::kExtrema.Make();
  nlohmann::json extrema = nlohmann::json::array();
  for (const auto& e : r.extrema) {
    ext.AddRow({e.theta_rad, e.potential_j, e.minimum ? 1.0 : 0.0});
    extrema.push_back({{"theta_rad", e.theta_rad},
                       {"potential_j", e.potential_j},
                       {"kind", e.minimum ? "minimum" : "maximum"},
                       {"label", e.label}});
  }
  out.summary = {{"wells", r.wells},
                 {"shape", r.shape},
                 {"asymmetry", r.asymmetry},
                 {"extrema", extrema},
                 {"points", a.options.points}};
  out.claims.push_back(EquilibriumCountClaim(r.equilibria, c, r.asymmetry).ToJson());
  out.tables.push_back(std::move(pot));
  out.tables.push_back(std::move(ext));
  return out;
}

// --- rig view ----------------------------------------------------------------------------------

// The pose's geometry (the magnetic-charge model's: magnet at ℓ, coil faces at ℓ + r on ±α) and
// each coil's torque there; the figure draws the same pose (renderers/scene/rig_scene).
AnalysisOutput RigViewAnalysis::Run(const RunContext& ctx) const {
  const auto& a = *this;
  const Pendulum& p = ctx.pendulum;
  AnalysisOutput out;
  const PendulumParameters& q = p.parameters();
  const Currents c = p.drive().At(0.0);
  auto point = [](double radius, double angle) {
    return std::array<double, 3>{radius * std::sin(angle), 0.0, -radius * std::cos(angle)};
  };
  const std::array<double, 3> magnet = point(q.ell_m, a.theta_rad);
  const std::array<double, 3> faces[2] = {point(q.ell_m + q.r_m, q.alpha_rad),
                                          point(q.ell_m + q.r_m, -q.alpha_rad)};
  Table geometry = tables::kGeometry.Make();
  geometry.AddRow({0, 0.0, 0.0, 0.0});
  geometry.AddRow({1, magnet[0], magnet[1], magnet[2]});
  for (int k = 0; k < 2; ++k) geometry.AddRow({2.0 + k, faces[k][0], faces[k][1], faces[k][2]});
  nlohmann::json coils = nlohmann::json::array();
  for (int k = 0; k < 2; ++k) {
    const double dx = magnet[0] - faces[k][0], dz = magnet[2] - faces[k][2];
    const Currents only = k == 0 ? Currents{c.i1_a, 0.0} : Currents{0.0, c.i2_a};
    coils.push_back({{"coil", k + 1},
                     {"axis_rad", k == 0 ? q.alpha_rad : -q.alpha_rad},
                     {"current_a", k == 0 ? c.i1_a : c.i2_a},
                     {"magnet_distance_m", std::hypot(dx, dz)},
                     {"torque_nm", p.MagneticTorque(a.theta_rad, only)}});
  }
  out.summary = {{"theta_rad", a.theta_rad},
                 {"points", {"pivot", "magnet", "coil_1_face", "coil_2_face"}},
                 {"coils", coils},
                 {"magnetic_torque_nm", p.MagneticTorque(a.theta_rad, c)},
                 {"static_torque_nm", p.StaticTorque(a.theta_rad, c)}};
  out.tables.push_back(std::move(geometry));
  return out;
}

}  // namespace magpend
