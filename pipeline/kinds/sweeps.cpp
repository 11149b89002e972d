// The analyses on the ensemble integrator (period maps, basins) as result summaries, claims and
// tables.
#include "pipeline/kinds/sweeps.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "core/analysis/basin_structure.hpp"
#include "core/analysis/claims.hpp"
#include "core/analysis/tables.hpp"
#include "core/model/pendulum.hpp"
#include "pipeline/spec/read_options.hpp"
#include "pipeline/spec/spec.hpp"

namespace magpend {

using spec_detail::MapReader;
using spec_detail::Range;

namespace {

nlohmann::json EngineJson(StepMethod method, const std::string& target, int lanes, int threads) {
  return {{"integrator", method == StepMethod::kDopri5
                             ? "Dormand-Prince 5(4) with a step per lane, SIMD across "
                               "trajectories (ensemble kernel)"
                             : "fixed-step RK4, SIMD across trajectories (ensemble kernel)"},
          {"simd_target", target},
          {"lanes", lanes},
          {"threads", threads}};
}

}  // namespace

// --- period map --------------------------------------------------------------------------------

namespace {

// The map's rows, the share of each class, the mean periods integrated and the early exits.
struct MapTable {
  Table map = tables::kPeriodMap.Make();
  nlohmann::json shares = nlohmann::json::object();
  double cells = 0, mean_periods = 0, exited_share = 0;
};

// Claims 5–7 read on one map, as JSON.
nlohmann::json MapClaims(const PeriodMapResult& m, double phase, const PeriodMapAnalysis& a) {
  nlohmann::json claims = nlohmann::json::array();
  for (const Claim& c : MapClaimsAt(m, phase, a.small_amplitude_a, a.sensitive_above_hz))
    claims.push_back(c.ToJson());
  return claims;
}

MapTable TabulateMap(const PeriodMapResult& m) {
  MapTable t;
  long periods = 0;
  int exits = 0;
  for (std::size_t fi = 0; fi < m.frequencies_hz.size(); ++fi) {
    for (std::size_t ai = 0; ai < m.amplitudes_a.size(); ++ai) {
      const std::size_t c = m.Index(fi, ai);
      t.map.AddRow({m.frequencies_hz[fi], m.amplitudes_a[ai], double(m.codes[c]),
                    m.amplitude_rad[c], m.closure_rad[c], double(m.periods_integrated[c]),
                    double(m.exit_period[c])});
      periods += m.periods_integrated[c];
      exits += m.exit_period[c] > 0;
    }
  }
  t.cells = static_cast<double>(m.codes.size());
  t.shares = ClassShares(m.codes);
  t.mean_periods = periods / t.cells;
  t.exited_share = exits / t.cells;
  return t;
}

// The SUNDIALS reference cells against the map.
Table ReferenceTable(const PeriodMapResult& m) {
  Table reference = tables::kPeriodMapReference.Make();
  const std::size_t na = m.amplitudes_a.size();
  for (std::size_t t = 0; t < m.reference_cells.size(); ++t) {
    const std::size_t c = m.reference_cells[t];
    reference.AddRow({m.frequencies_hz[c / na], m.amplitudes_a[c % na], double(m.codes[c]),
                      double(m.reference_codes[t])});
  }
  return reference;
}

nlohmann::json SensitivityJson(const PeriodMapResult& m, double* min_share) {
  nlohmann::json sensitivity = nlohmann::json::array();
  *min_share = 1.0;
  for (const SensitivityVariant& v : m.sensitivity) {
    sensitivity.push_back(
        {{"variant", v.name}, {"compared", v.compared}, {"kept", v.kept}, {"share", v.Share()}});
    *min_share = std::min(*min_share, v.Share());
  }
  return sensitivity;
}

nlohmann::json ReferenceJson(const PeriodMapOptions& o, const PeriodMapResult& m) {
  return {{"solver", o.reference_solver.Describe()},
          {"compared", m.reference_compared},
          {"same_class", m.reference_same_class},
          {"same_class_share",
           m.reference_compared > 0 ? double(m.reference_same_class) / m.reference_compared : 0.0},
          {"periodic_cycles_checked", m.reference_closures},
          {"periodic_cycles_closed", m.reference_closed},
          {"max_closure_rad", m.reference_max_closure_rad},
          {"seconds", m.reference_seconds}};
}

// How the map was made: grid, window, early exit, classification, engine.
nlohmann::json MapMethodJson(const PeriodMapOptions& o, const PeriodMapResult& m, double phase,
                             double alpha, double exited_share) {
  const StrobeCellsOptions& e = o.engine;
  return {{"grid",
           {{"frequency_hz", {o.frequency_from_hz, o.frequency_to_hz, o.frequency_count}},
            {"amplitude_a", {o.amplitude_from_a, o.amplitude_to_a, o.amplitude_count}},
            {"amplitudes", "Im1 = Im2"}}},
          {"phase_rad", phase},
          {"alpha_rad", alpha},
          {"initial_state", o.initial_state},
          {"transient_periods", e.transient_periods},
          {"sample_periods", e.sample_periods},
          {"method", StepMethodName(e.method)},
          {"steps_per_period_min", e.steps_per_period},
          {"max_step_s", e.method == StepMethod::kDopri5 ? e.control.max_step_s : e.max_step_s},
          {"rtol", e.method == StepMethod::kDopri5 ? nlohmann::json(e.control.rtol) : nullptr},
          {"atol", e.method == StepMethod::kDopri5 ? nlohmann::json(e.control.atol) : nullptr},
          {"early_exit",
           {{"enabled", e.early_exit},
            {"tolerance_rad", e.exit_tolerance_rad},
            {"repeats", e.exit_repeats},
            {"cells_exited_share", exited_share}}},
          {"tolerance_rad", o.classify.tolerance_rad},
          {"still_threshold_rad", o.classify.still_threshold_rad},
          {"velocity_scale_s", o.classify.velocity_scale_s},
          {"engine", EngineJson(e.method, m.target, m.lanes, m.threads)}};
}

}  // namespace

AnalysisOutput PeriodMapAnalysis::Run(const RunContext& ctx) const {
  const auto& a = *this;
  const Pendulum& p = ctx.pendulum;
  const ExperimentSpec& s = ctx.spec;
  AnalysisOutput out;
  const double phase = s.drive.phase_rad;
  PeriodMapOptions o = a.options;
  o.progress_label = s.id;
  const PeriodMapResult m = ComputePeriodMap(p, phase, o);
  MapTable t = TabulateMap(m);
  double min_share = 1.0;
  const nlohmann::json sensitivity = SensitivityJson(m, &min_share);

  const Claim c5 = NoOscillationClaim(m, a.small_amplitude_a);
  // An attractor map's companion grid reads the claims in its summary, beside the attractor
  // map's; the paper's claims come from the paper's maps.
  if (o.settle_cap_periods == 0) out.claims = MapClaims(m, phase, a);

  out.summary = MapMethodJson(o, m, phase, p.parameters().alpha_rad, t.exited_share);
  out.summary["cells"] = m.codes.size();
  out.summary["seconds"] = m.seconds;
  out.summary["cells_per_second"] = t.cells / m.seconds;
  out.summary["mean_periods_integrated"] = t.mean_periods;
  out.summary["class_shares"] = t.shares;
  out.summary["no_oscillation_share"] = c5.evidence["no_oscillation_share"];
  out.summary["small_amplitude_no_oscillation_share"] =
      c5.evidence["small_amplitude_no_oscillation_share"];
  out.summary["sensitivity"] = sensitivity;
  out.summary["sensitivity_min_share"] =
      m.sensitivity.empty() ? nlohmann::json() : nlohmann::json(min_share);
  out.summary["reference"] = ReferenceJson(o, m);
  out.tables.push_back(std::move(t.map));
  out.tables.push_back(ReferenceTable(m));
  if (o.settle_cap_periods > 0) {
    // The attractor map: its classes, and claims 5–7 read on it as on the map above.
    Table at = tables::kAttractorMap.Make();
    for (std::size_t fi = 0; fi < m.frequencies_hz.size(); ++fi)
      for (std::size_t ai = 0; ai < m.amplitudes_a.size(); ++ai) {
        const std::size_t c = m.Index(fi, ai);
        const bool late = m.codes[c] == kPeriodChaotic && m.settled_codes[c] != kPeriodChaotic;
        at.AddRow({m.frequencies_hz[fi], m.amplitudes_a[ai], double(m.settled_codes[c]),
                   late ? 1.0 : 0.0, double(m.settled_periods[c])});
      }
    const nlohmann::json shares = ClassShares(m.settled_codes);
    out.summary["attractor_map"] = {
        {"settle_cap_periods", o.settle_cap_periods},
        {"candidates", m.settle_candidates},
        {"settled_late", m.settled_late},
        {"settled_late_share",
         m.settle_candidates > 0 ? double(m.settled_late) / m.settle_candidates : 0.0},
        {"unclassified_share_fixed", t.shares.value("11", 0.0)},
        {"unclassified_share_attractor", shares.value("11", 0.0)},
        {"class_shares", shares},
        {"seconds", m.settle_seconds},
        {"claims_fixed_transient", MapClaims(m, phase, a)},
        {"claims_attractor_map", MapClaims(AttractorMap(m), phase, a)},
        {"method",
         "every cell of class 11 after the fixed transient runs again from the same initial "
         "state with settle_cap_periods transient periods (early exit on: it stops once its "
         "strobe repeats) and is classified from the window after them"}};
    out.tables.push_back(std::move(at));
  }
  return out;
}

// --- basins --------------------------------------------------------------------------------------

namespace {

// The basin map's structure as its summary holds it (alpha and its interval null where f(ε) could
// not be fitted).
nlohmann::json BasinStructureJson(const BasinStructure& s) {
  if (!s.ok) return {{"ok", false}, {"message", s.message}, {"basins", s.basins}};
  const bool fitted = s.alpha_hi > s.alpha_lo;
  return {{"ok", true},
          {"message", ""},
          {"basins", s.basins},
          {"box_cells", BasinStructureOptions{}.box},
          {"entropy", s.entropy},
          {"boundary_entropy", s.boundary_entropy},
          {"boxes", s.boxes},
          {"boundary_boxes", s.boundary_boxes},
          {"fractal_by_log2", s.fractal_by_log2},
          {"epsilons_cells", s.epsilons},
          {"uncertain_shares", s.uncertain},
          {"alpha", fitted ? nlohmann::json(s.alpha) : nullptr},
          {"alpha_ci95", fitted ? nlohmann::json({s.alpha_lo, s.alpha_hi}) : nullptr},
          {"dimension", fitted ? nlohmann::json(s.dimension) : nullptr},
          {"wada_distance_cells", s.wada_distance},
          {"wada", s.wada}};
}

}  // namespace

AnalysisOutput BasinsAnalysis::Run(const RunContext& ctx) const {
  const auto& a = *this;
  const Pendulum& p = ctx.pendulum;
  const ExperimentSpec& s = ctx.spec;
  AnalysisOutput out;
  BasinOptions o = a.options;
  o.progress_label = s.id;
  const BasinResult b = ComputeBasins(p, o);
  const std::size_t nt = b.thetas_rad.size(), nv = b.velocities_rad_per_s.size();
  Table basins = tables::kBasins.Make();
  Table times = tables::kCaptureTimes.Make();
  basins.rows.reserve(nt * nv);
  const bool want_times =
      std::find(s.tables.begin(), s.tables.end(), "capture_times") != s.tables.end();
  for (std::size_t vi = 0; vi < nv; ++vi) {
    for (std::size_t ti = 0; ti < nt; ++ti) {
      basins.rows.push_back({double(ti), double(vi), double(b.labels[vi * nt + ti])});
      if (want_times)
        times.rows.push_back({double(ti), double(vi), double(b.capture_time_s[vi * nt + ti])});
    }
  }
  Table eq = tables::kBasinEquilibria.Make();
  const Currents c = p.drive().At(0.0);
  nlohmann::json stable = nlohmann::json::array();
  for (std::size_t i = 0; i < b.equilibria.equilibria.size(); ++i) {
    const Equilibrium& e = b.equilibria.equilibria[i];
    const EquilibriumBasin w = BasinOf(b, i);
    if (w.label >= 0)
      stable.push_back({{"label", w.label}, {"theta_rad", e.theta_rad}, {"fraction", w.fraction}});
    eq.AddRow({e.theta_rad, e.stable ? 1.0 : 0.0, double(w.label), p.Potential(e.theta_rad, c),
               w.fraction});
  }
  const double n = static_cast<double>(b.labels.size());
  const bool adaptive = o.method == StepMethod::kDopri5;
  out.summary = {{"grid",
                  {{"theta_rad", {o.theta_min_rad, o.theta_max_rad, o.theta_count}},
                   {"velocity_rad_per_s",
                    {o.velocity_min_rad_per_s, o.velocity_max_rad_per_s, o.velocity_count}},
                   {"cells", "cell centres: from + (to - from) (index + 0.5) / count"}}},
                 {"currents_a", {c.i1_a, c.i2_a}},
                 {"method", StepMethodName(o.method)},
                 {"step_s", adaptive ? nullptr : nlohmann::json(o.step_s)},
                 {"check_steps", adaptive ? nullptr : nlohmann::json(o.check_steps)},
                 {"check_interval_s", o.CheckInterval()},
                 {"rtol", adaptive ? nlohmann::json(o.control.rtol) : nullptr},
                 {"atol", adaptive ? nlohmann::json(o.control.atol) : nullptr},
                 {"max_step_s", adaptive ? nlohmann::json(o.control.max_step_s) : nullptr},
                 {"accepted_steps", adaptive ? nlohmann::json(b.accepted_steps) : nullptr},
                 {"rejected_steps", adaptive ? nlohmann::json(b.rejected_steps) : nullptr},
                 {"max_time_s", o.max_time_s},
                 {"energy_exit", o.energy_exit},
                 {"mirror_symmetry_used", b.mirrored},
                 {"engine", EngineJson(o.method, b.target, b.lanes, b.threads)},
                 {"cells", b.labels.size()},
                 {"seconds", b.seconds},
                 {"cells_per_second", n / b.seconds},
                 {"stable_equilibria", stable},
                 {"none_fraction", b.none_fraction},
                 {"diverged_fraction", b.diverged_fraction},
                 {"instant_fraction", b.instant_fraction},
                 {"mean_capture_time_s", b.mean_capture_time_s},
                 {"exit_check",
                  {{"what", "the same cells integrated for max_time_s without the energy exit"},
                   {"compared", b.exit_check_compared},
                   {"agree", b.exit_check_agree}}},
                 {"reference",
                  {{"what", o.reference_solver.Describe() +
                                " for reference_time_s, then labelled by the same well test"},
                   {"reference_time_s", o.reference_time_s},
                   {"compared", b.reference_compared},
                   {"agree", b.reference_agree},
                   {"seconds", b.reference_seconds}}}};
  out.summary["basin_structure"] =
      BasinStructureJson(StructureOfBasins(b.labels, static_cast<int>(nt), static_cast<int>(nv)));
  out.tables.push_back(std::move(basins));
  out.tables.push_back(std::move(eq));
  if (want_times) out.tables.push_back(std::move(times));
  return out;
}

}  // namespace magpend
