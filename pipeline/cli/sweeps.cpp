// sweeps.cpp: the analyses on the ensemble integrator (period maps, basins) as result summaries,
// claims and tables.
#include <cmath>
#include <cstdio>

#include "analysis/basins.hpp"
#include "analysis/claims.hpp"
#include "analysis/period_map.hpp"
#include "cli/analysis_output.hpp"

namespace magpend {

namespace {

std::string SolverText(const IntegratorOptions& o) {
  char buf[96];
  std::snprintf(buf, sizeof buf, "SUNDIALS %s, rtol %g, atol %g", MethodName(o.method), o.rtol,
                o.atol);
  return buf;
}

nlohmann::json EngineJson(const std::string& target, int lanes, int threads) {
  return {{"integrator", "fixed-step RK4, SIMD across trajectories (ensemble kernel)"},
          {"simd_target", target},
          {"lanes", lanes},
          {"threads", threads}};
}

}  // namespace

AnalysisOutput RunPeriodMap(const PeriodMapAnalysis& a, const Pendulum& p,
                            const ExperimentSpec& s) {
  AnalysisOutput out;
  const double phase = s.drive.phase_rad;
  PeriodMapOptions o = a.options;
  o.progress_label = s.id;
  const PeriodMapResult m = ComputePeriodMap(p, phase, o);

  Table map{"map",
            {"frequency_hz", "amplitude_a", "period_code", "amplitude_rad", "closure_rad",
             "periods_integrated", "exit_period"},
            {}};
  int counts[13] = {0};
  long periods = 0;
  int exits = 0;
  for (std::size_t fi = 0; fi < m.frequencies_hz.size(); ++fi) {
    for (std::size_t ai = 0; ai < m.amplitudes_a.size(); ++ai) {
      const std::size_t c = m.Index(fi, ai);
      map.AddRow({m.frequencies_hz[fi], m.amplitudes_a[ai], double(m.codes[c]), m.amplitude_rad[c],
                  m.closure_rad[c], double(m.periods_integrated[c]), double(m.exit_period[c])});
      ++counts[std::clamp(m.codes[c], -1, 11) + 1];
      periods += m.periods_integrated[c];
      exits += m.exit_period[c] > 0;
    }
  }
  const double cells = static_cast<double>(m.codes.size());
  nlohmann::json shares = nlohmann::json::object();
  for (int code = -1; code <= 11; ++code)
    if (counts[code + 1] > 0) shares[std::to_string(code)] = counts[code + 1] / cells;

  nlohmann::json sensitivity = nlohmann::json::array();
  double min_share = 1.0;
  for (const SensitivityVariant& v : m.sensitivity) {
    sensitivity.push_back(
        {{"variant", v.name}, {"compared", v.compared}, {"kept", v.kept}, {"share", v.Share()}});
    min_share = std::min(min_share, v.Share());
  }
  Table reference{"reference", {"frequency_hz", "amplitude_a", "map_code", "reference_code"}, {}};
  const std::size_t na = m.amplitudes_a.size();
  for (std::size_t t = 0; t < m.reference_cells.size(); ++t) {
    const std::size_t c = m.reference_cells[t];
    reference.AddRow({m.frequencies_hz[c / na], m.amplitudes_a[c % na], double(m.codes[c]),
                      double(m.reference_codes[t])});
  }

  const bool in_phase = std::abs(std::remainder(phase, 2 * M_PI)) < 1e-9;
  const bool out_of_phase = std::abs(std::remainder(phase - M_PI, 2 * M_PI)) < 1e-9;
  const Claim c5 = NoOscillationClaim(m, a.small_amplitude_a);
  if (in_phase) out.claims.push_back(c5.ToJson());
  if (out_of_phase) out.claims.push_back(PeriodOneClaim(m, a.small_amplitude_a).ToJson());
  out.claims.push_back(SensitivityClaim(m, a.sensitive_above_hz).ToJson());

  const StrobeCellsOptions& e = o.engine;
  out.summary = {
      {"grid",
       {{"frequency_hz", {o.frequency_from_hz, o.frequency_to_hz, o.frequency_count}},
        {"amplitude_a", {o.amplitude_from_a, o.amplitude_to_a, o.amplitude_count}},
        {"amplitudes", "Im1 = Im2"}}},
      {"phase_rad", phase},
      {"alpha_rad", p.parameters().alpha_rad},
      {"initial_state", o.initial_state},
      {"transient_periods", e.transient_periods},
      {"sample_periods", e.sample_periods},
      {"steps_per_period_min", e.steps_per_period},
      {"max_step_s", e.max_step_s},
      {"early_exit",
       {{"enabled", e.early_exit},
        {"tolerance_rad", e.exit_tolerance_rad},
        {"repeats", e.exit_repeats},
        {"cells_exited_share", exits / cells}}},
      {"tolerance_rad", o.classify.tolerance_rad},
      {"still_threshold_rad", o.classify.still_threshold_rad},
      {"velocity_scale_s", o.classify.velocity_scale_s},
      {"engine", EngineJson(m.target, m.lanes, m.threads)},
      {"cells", m.codes.size()},
      {"seconds", m.seconds},
      {"cells_per_second", cells / m.seconds},
      {"mean_periods_integrated", periods / cells},
      {"class_shares", shares},
      {"no_oscillation_share", c5.evidence["no_oscillation_share"]},
      {"small_amplitude_no_oscillation_share", c5.evidence["small_amplitude_no_oscillation_share"]},
      {"sensitivity", sensitivity},
      {"sensitivity_min_share",
       m.sensitivity.empty() ? nlohmann::json() : nlohmann::json(min_share)},
      {"reference",
       {{"solver", SolverText(o.reference_solver)},
        {"compared", m.reference_compared},
        {"same_class", m.reference_same_class},
        {"same_class_share",
         m.reference_compared > 0 ? double(m.reference_same_class) / m.reference_compared : 0.0},
        {"periodic_cycles_checked", m.reference_closures},
        {"periodic_cycles_closed", m.reference_closed},
        {"max_closure_rad", m.reference_max_closure_rad},
        {"seconds", m.reference_seconds}}}};
  out.tables.push_back(std::move(map));
  out.tables.push_back(std::move(reference));
  return out;
}

AnalysisOutput RunBasins(const BasinsAnalysis& a, const Pendulum& p, const ExperimentSpec& s) {
  AnalysisOutput out;
  BasinOptions o = a.options;
  o.progress_label = s.id;
  const BasinResult b = ComputeBasins(p, o);
  const std::size_t nt = b.thetas_rad.size(), nv = b.velocities_rad_per_s.size();
  Table basins{"basins", {"theta_index", "velocity_index", "label"}, {}};
  Table times{"capture_times", {"theta_index", "velocity_index", "capture_time_s"}, {}};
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
  Table eq{"equilibria", {"theta_rad", "stable", "label", "potential_j", "basin_fraction"}, {}};
  const Currents c = p.drive().At(0.0);
  nlohmann::json stable = nlohmann::json::array();
  for (std::size_t i = 0; i < b.equilibria.equilibria.size(); ++i) {
    const Equilibrium& e = b.equilibria.equilibria[i];
    double label = -1, fraction = NAN;
    for (std::size_t l = 0; l < b.stable.size(); ++l) {
      if (b.stable[l] == i) {
        label = double(l);
        fraction = b.fractions[l];
        stable.push_back({{"label", l}, {"theta_rad", e.theta_rad}, {"fraction", fraction}});
      }
    }
    eq.AddRow({e.theta_rad, e.stable ? 1.0 : 0.0, label, p.Potential(e.theta_rad, c), fraction});
  }
  const double n = static_cast<double>(b.labels.size());
  out.summary = {{"grid",
                  {{"theta_rad", {o.theta_min_rad, o.theta_max_rad, o.theta_count}},
                   {"velocity_rad_per_s",
                    {o.velocity_min_rad_per_s, o.velocity_max_rad_per_s, o.velocity_count}},
                   {"cells", "cell centres: from + (to - from) (index + 0.5) / count"}}},
                 {"currents_a", {c.i1_a, c.i2_a}},
                 {"step_s", o.step_s},
                 {"check_steps", o.check_steps},
                 {"max_time_s", o.max_time_s},
                 {"energy_exit", o.energy_exit},
                 {"mirror_symmetry_used", b.mirrored},
                 {"engine", EngineJson(b.target, b.lanes, b.threads)},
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
                  {{"what", SolverText(o.reference_solver) +
                                " for reference_time_s, then labelled by the same well test"},
                   {"reference_time_s", o.reference_time_s},
                   {"compared", b.reference_compared},
                   {"agree", b.reference_agree},
                   {"seconds", b.reference_seconds}}}};
  out.tables.push_back(std::move(basins));
  out.tables.push_back(std::move(eq));
  if (want_times) out.tables.push_back(std::move(times));
  return out;
}

}  // namespace magpend
