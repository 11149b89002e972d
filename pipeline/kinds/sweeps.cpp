// The analyses on the ensemble integrator (period maps, basins) as result summaries, claims and
// tables.
#include "pipeline/kinds/sweeps.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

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

PeriodMapAnalysis PeriodMapAnalysis::Read(MapReader& m, const ExperimentSpec&) {
  using namespace spec_detail;
  PeriodMapAnalysis a;
  PeriodMapOptions& o = a.options;
  ReadAxis(m.TakeMap("frequency_hz"), Range{0, 1e3, true}, 100000, &o.frequency_from_hz,
           &o.frequency_to_hz, &o.frequency_count);
  ReadAxis(m.TakeMap("amplitude_a"), Range{0, 10}, 100000, &o.amplitude_from_a, &o.amplitude_to_a,
           &o.amplitude_count);
  o.initial_state = ReadState(m, "initial_state", o.initial_state);
  o.shifted_initial_state = ReadState(m, "shifted_initial_state", o.shifted_initial_state);
  StrobeCellsOptions& e = o.engine;
  if (auto v = m.TakeInteger("transient_periods", 0, 10000000)) e.transient_periods = int(*v);
  if (auto v = m.TakeInteger("sample_periods", 2, 100000)) e.sample_periods = int(*v);
  if (auto v = m.TakeInteger("steps_per_period", 8, 1000000)) e.steps_per_period = int(*v);
  e.max_step_s = m.TakeNumber("max_step_s", e.max_step_s, Range{0, 1, true});
  if (auto v = m.TakeBool("early_exit")) e.early_exit = *v;
  e.exit_tolerance_rad =
      m.TakeNumber("exit_tolerance_rad", e.exit_tolerance_rad, Range{0, 1e-3, true});
  if (auto v = m.TakeInteger("exit_repeats", 2, 1000)) e.exit_repeats = int(*v);
  ReadKernelMethod(m, &e.method, &e.control);
  o.classify.tolerance_rad =
      m.TakeNumber("tolerance_rad", o.classify.tolerance_rad, Range{0, 1, true});
  o.classify.still_threshold_rad =
      m.TakeNumber("still_threshold_rad", o.classify.still_threshold_rad, Range{0, 1});
  o.classify.velocity_scale_s =
      m.TakeNumber("velocity_scale_s", o.classify.velocity_scale_s, Range{0, 10});
  e.velocity_scale_s = o.classify.velocity_scale_s;
  o.classify.transient_periods = e.transient_periods;
  o.classify.sample_periods = e.sample_periods;
  if (auto v = m.TakeInteger("sensitivity_sample", 0, 1000000)) o.sensitivity_sample = int(*v);
  if (auto v = m.TakeInteger("reference_sample", 0, 100000)) o.reference_sample = int(*v);
  if (auto v = m.TakeInteger("threads", 0, 1024)) o.threads = static_cast<int>(*v);
  if (auto v = m.TakeInteger("tile_cells", 1, 100000)) o.tile_cells = static_cast<int>(*v);
  if (auto v = m.TakeInteger("settle_cap_periods", 0, 1000000))
    o.settle_cap_periods = static_cast<int>(*v);
  ReadMapClaims(m, &a.small_amplitude_a, &a.sensitive_above_hz);
  std::string why;
  // Axis errors are reported by ReadAxis already.
  const bool axes =
      o.frequency_to_hz > o.frequency_from_hz && o.amplitude_to_a > o.amplitude_from_a;
  if (axes && !o.IsValid(&why)) m.Error("sample_periods", why);
  return a;
}

Cost PeriodMapAnalysis::Estimate(const ExperimentSpec&) const {
  const PeriodMapOptions& o = options;
  const StrobeCellsOptions& e = o.engine;
  const double periods = static_cast<double>(e.transient_periods) + e.sample_periods;
  // RK4 steps per cell, summed over the frequency axis: at least steps_per_period per period, and
  // no step longer than max_step_s (slow drives need many).
  double per_amplitude = 0.0;
  for (int k = 0; k < o.frequency_count; ++k) {
    const double f = o.frequency_from_hz + (o.frequency_to_hz - o.frequency_from_hz) * k /
                                               std::max(1, o.frequency_count - 1);
    per_amplitude +=
        periods * std::max<double>(e.steps_per_period, std::ceil(1.0 / (f * e.max_step_s)));
  }
  const double cells = static_cast<double>(o.frequency_count) * o.amplitude_count;
  const double per_cell = per_amplitude / std::max(1, o.frequency_count);
  // The sensitivity variants (five, one with a doubled transient) and the SUNDIALS reference.
  const double checks = o.sensitivity_sample * 6.0 * per_cell +
                        o.reference_sample * Cost::AdaptiveSteps(periods / o.frequency_from_hz, 0);
  // The attractor map: at worst every cell again with the long transient.
  const double settle =
      o.settle_cap_periods > 0
          ? per_amplitude * o.amplitude_count * (o.settle_cap_periods + e.sample_periods) / periods
          : 0.0;
  return {.steps = per_amplitude * o.amplitude_count + checks + settle,
          .bytes = cells * 40.0 + Cost::TableBytes(cells, 7),
          .what = Cost::Num(cells) + " cells × " + Cost::Num(periods) + " periods × " +
                  Cost::Num(per_cell / std::max(1.0, periods)) + " RK4 steps (mean)"};
}

void PeriodMapAnalysis::Quick() {
  PeriodMapOptions& o = options;
  o.frequency_count = std::min(o.frequency_count, 36);
  o.amplitude_count = std::min(o.amplitude_count, 36);
  o.engine.transient_periods = std::min(o.engine.transient_periods, 100);
  o.engine.sample_periods = std::min(o.engine.sample_periods, 2 * o.engine.max_period + 4);
  o.sensitivity_sample = std::min(o.sensitivity_sample, 24);
  o.reference_sample = std::min(o.reference_sample, 4);
  if (o.settle_cap_periods > 0) {  // an attractor map: every unclassified cell runs again
    o.frequency_count = std::min(o.frequency_count, 24);
    o.amplitude_count = std::min(o.amplitude_count, 24);
    o.settle_cap_periods =
        std::max(o.engine.transient_periods + 1, std::min(o.settle_cap_periods, 1000));
  }
}

std::vector<TableSchema> PeriodMapAnalysis::Tables(const PeriodMapAnalysis& a) {
  if (a.options.settle_cap_periods > 0)
    return {tables::kPeriodMap, tables::kPeriodMapReference, tables::kAttractorMap};
  return {tables::kPeriodMap, tables::kPeriodMapReference};
}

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

BasinsAnalysis BasinsAnalysis::Read(MapReader& m, const ExperimentSpec&) {
  using namespace spec_detail;
  BasinsAnalysis a;
  BasinOptions& o = a.options;
  ReadAxis(m.TakeMap("theta_rad"), Range{-10 * kPi, 10 * kPi}, 100000, &o.theta_min_rad,
           &o.theta_max_rad, &o.theta_count);
  ReadAxis(m.TakeMap("velocity_rad_per_s"), Range{-1000, 1000}, 100000, &o.velocity_min_rad_per_s,
           &o.velocity_max_rad_per_s, &o.velocity_count);
  o.step_s = m.TakeNumber("step_s", o.step_s, Range{0, 0.1, true});
  if (auto v = m.TakeInteger("check_steps", 1, 100000)) o.check_steps = static_cast<int>(*v);
  ReadKernelMethod(m, &o.method, &o.control);
  o.check_interval_s = m.TakeNumber("check_interval_s", o.check_interval_s, Range{0, 1e5, true});
  o.max_time_s = m.TakeNumber("max_time_s", o.max_time_s, Range{0, 1e5, true});
  if (auto v = m.TakeBool("energy_exit")) o.energy_exit = *v;
  if (auto v = m.TakeBool("use_symmetry")) o.use_symmetry = *v;
  if (auto v = m.TakeInteger("exit_check_sample", 0, 1000000)) o.exit_check_sample = int(*v);
  if (auto v = m.TakeInteger("reference_sample", 0, 100000)) o.reference_sample = int(*v);
  o.reference_time_s = m.TakeNumber("reference_time_s", o.reference_time_s, Range{0, 1e5, true});
  if (auto v = m.TakeInteger("threads", 0, 1024)) o.threads = static_cast<int>(*v);
  std::string why;
  const bool axes =
      o.theta_max_rad > o.theta_min_rad && o.velocity_max_rad_per_s > o.velocity_min_rad_per_s;
  if (axes && !o.IsValid(&why)) m.Error("step_s", why);
  return a;
}

Cost BasinsAnalysis::Estimate(const ExperimentSpec& s) const {
  const BasinOptions& o = options;
  const double cells = static_cast<double>(o.theta_count) * o.velocity_count;
  // At most: every cell to max_time_s (the energy exit ends most of them early).
  const bool adaptive = o.method == StepMethod::kDopri5;
  const double per_cell =
      adaptive ? Cost::AdaptiveSteps(o.max_time_s, 0) : std::ceil(o.max_time_s / o.step_s);
  const bool times = std::find(s.tables.begin(), s.tables.end(), "capture_times") != s.tables.end();
  return {.steps = (cells + o.exit_check_sample) * per_cell +
                   o.reference_sample * Cost::AdaptiveSteps(o.reference_time_s, 0),
          .bytes = cells * 8.0 + Cost::TableBytes(cells, 3) * (times ? 2 : 1),
          .what = Cost::Num(cells) + " cells × at most " + Cost::Num(per_cell) +
                  (adaptive ? " adaptive steps at about one per ms" : " RK4 steps")};
}

void BasinsAnalysis::Quick() {
  options.theta_count = std::min(options.theta_count, 120);
  options.velocity_count = std::min(options.velocity_count, 120);
  options.exit_check_sample = std::min(options.exit_check_sample, 24);
  options.reference_sample = std::min(options.reference_sample, 4);
  options.reference_time_s = std::min(options.reference_time_s, 20.0);
}

std::vector<TableSchema> BasinsAnalysis::Tables(const BasinsAnalysis&) {
  return {tables::kBasins, tables::kBasinEquilibria, tables::kCaptureTimes};
}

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
  out.tables.push_back(std::move(basins));
  out.tables.push_back(std::move(eq));
  if (want_times) out.tables.push_back(std::move(times));
  return out;
}

}  // namespace magpend
