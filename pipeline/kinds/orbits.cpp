// The periodic-orbit kinds: shooting from close returns, and continuation with bifurcation points.
#include "pipeline/kinds/orbits.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <limits>
#include <memory>
#include <utility>
#include <vector>

#include "core/analysis/tables.hpp"
#include "core/io/csv.hpp"
#include "core/model/pendulum.hpp"
#include "pipeline/spec/read_options.hpp"
#include "pipeline/spec/spec.hpp"

namespace magpend {

using spec_detail::MapReader;
using spec_detail::Range;

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

double Seconds(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

}  // namespace

namespace {

std::string ShootingText(const ShootingOptions& s) {
  return s.nodes_per_period > 0
             ? "multiple shooting, " + std::to_string(s.nodes_per_period) +
                   " nodes per drive period: Newton on the segments' mismatches, monodromy the "
                   "product of the segments' variational solutions"
             : "Newton on P^n(x) - x, monodromy from the variational equations";
}

std::complex<double> Mu(const PeriodicOrbit& o, std::size_t k) {
  return MultiplierAt(o.multipliers, k);
}

}  // namespace

nlohmann::json MultipliersJson(const std::vector<std::complex<double>>& mu) {
  nlohmann::json a = nlohmann::json::array();
  for (const auto& m : mu)
    a.push_back({{"real", m.real()}, {"imag", m.imag()}, {"abs", std::abs(m)}});
  return a;
}

std::complex<double> MultiplierAt(const std::vector<std::complex<double>>& mu, std::size_t k) {
  return k < mu.size() ? mu[k] : std::complex<double>(kNaN, kNaN);
}

int EventCode(const std::string& kind) {
  return kind == "fold" ? 0 : kind == "branch_point" ? 1 : kind == "period_doubling" ? 2 : 3;
}

SystemAt PendulumFamily(const Pendulum& p, const std::string& parameter) {
  const auto& d = dynamic_cast<const SineDrive&>(p.drive());
  const ModelKind kind = p.kind();
  const PendulumParameters params = p.parameters();
  const double im1 = d.amplitude_1_a(), im2 = d.amplitude_2_a(), f0 = d.frequency_hz(),
               phase = d.phase_rad();
  return [=](double v) {
    double a1 = im1, a2 = im2, f = f0, ph = phase;
    PendulumParameters q = params;
    if (parameter == "frequency_hz")
      f = v;
    else if (parameter == "amplitude_a")
      a1 = a2 = v;
    else if (parameter == "phase_rad")
      ph = v;
    else
      q.alpha_rad = v;
    auto drive = std::make_shared<SineDrive>(a1, a2, f, ph);
    return SweptSystem{std::make_shared<Pendulum>(kind, q, drive), 1.0 / f};
  };
}

double PendulumParameterValue(const Pendulum& p, const std::string& parameter) {
  const auto& d = dynamic_cast<const SineDrive&>(p.drive());
  if (parameter == "frequency_hz") return d.frequency_hz();
  if (parameter == "amplitude_a") return d.amplitude_1_a();
  if (parameter == "phase_rad") return d.phase_rad();
  return p.parameters().alpha_rad;
}

IntegratorOptions ShootingSolver(const IntegratorOptions& spec_solver) {
  IntegratorOptions s = spec_solver;
  s.rtol = std::min(s.rtol, 1e-10);
  s.atol = std::min(s.atol, 1e-12);
  return s;
}

// --- periodic_orbit ----------------------------------------------------------------------------

AnalysisOutput PeriodicOrbitAnalysis::Run(const RunContext& ctx) const {
  const auto start = std::chrono::steady_clock::now();
  const Pendulum& p = ctx.pendulum;
  const auto& d = dynamic_cast<const SineDrive&>(p.drive());
  const double period = 1.0 / d.frequency_hz();
  OrbitSearchOptions o = search;
  o.shooting.solver = ShootingSolver(ctx.spec.solver);
  const OrbitSearchResult r = FindOrbits(p, period, 0.0, {initial_state[0], initial_state[1]}, o);
  if (!r.ok) return AnalysisOutput::Failed(r.message);
  AnalysisOutput out;
  Table orbits = tables::kOrbits.Make();
  Table mult = tables::kOrbitMultipliers.Make();
  Table samples = tables::kOrbitSamples.Make();
  nlohmann::json list = nlohmann::json::array();
  for (std::size_t k = 0; k < r.orbits.size(); ++k) {
    const PeriodicOrbit& q = r.orbits[k];
    const double mu_max = q.multipliers.empty() ? kNaN : std::abs(q.multipliers.front());
    orbits.AddRow({double(k), double(q.period), q.stable ? 1.0 : 0.0, q.state[0], q.state[1],
                   q.max_component0, q.min_component0, mu_max, q.residual, double(q.iterations)});
    for (std::size_t i = 0; i < q.multipliers.size(); ++i)
      mult.AddRow({double(k), double(i), q.multipliers[i].real(), q.multipliers[i].imag(),
                   std::abs(q.multipliers[i])});
    const int per = std::max(1, o.shooting.samples_per_period);
    for (std::size_t i = 0; i < q.times_s.size(); ++i)
      samples.AddRow({double(k), q.times_s[i], q.states[i][0], q.states[i][1],
                      i % std::size_t(per) == 0 ? 1.0 : 0.0});
    nlohmann::json strobe = nlohmann::json::array();
    for (const auto& s : q.strobe) strobe.push_back({s[0], s[1]});
    list.push_back({{"period", q.period},
                    {"stable", q.stable},
                    {"strobe", strobe},
                    {"multipliers", MultipliersJson(q.multipliers)},
                    {"residual", q.residual},
                    {"iterations", q.iterations},
                    {"theta_max_rad", q.max_component0}});
  }
  int stable = 0;
  for (const auto& q : r.orbits) stable += q.stable;
  // Per period: how many orbits, how many unstable, the range of their largest |μ|.
  nlohmann::json per_period = nlohmann::json::array();
  for (const OrbitsOfPeriod& n : OrbitsPerPeriod(r, o.max_period))
    per_period.push_back(
        {{"period", n.period},
         {"guesses", n.guesses},
         {"orbits", n.orbits},
         {"unstable", n.unstable},
         {"max_abs_multiplier_range", {n.min_abs_multiplier, n.max_abs_multiplier}},
         {"max_residual", n.max_residual}});
  out.summary = {{"orbits", list},
                 {"search", search_mode},
                 {"per_period", per_period},
                 {"strobe_points_searched", r.strobe.size()},
                 {"orbits_found", r.orbits.size()},
                 {"stable_orbits", stable},
                 {"guesses", r.guesses.size()},
                 {"initial_state", initial_state},
                 {"run_time_s", Seconds(start)},
                 {"method",
                  {{"transient_periods", o.transient_periods},
                   {"search_periods", o.search_periods},
                   {"max_period", o.max_period},
                   {"radius", o.radius},
                   {"tolerance", o.shooting.tolerance},
                   {"max_residual", o.shooting.max_residual},
                   {"max_guesses_per_period", o.max_guesses_per_period},
                   {"nodes_per_period", o.shooting.nodes_per_period},
                   {"solver", o.shooting.solver.Describe()},
                   {"shooting", ShootingText(o.shooting)}}}};
  out.tables = {std::move(orbits), std::move(mult), std::move(samples)};
  if (search_mode == "close_returns") {
    Table strobe = tables::kStrobe.Make();
    for (std::size_t k = 0; k < r.strobe.size(); ++k)
      strobe.AddRow({0.0, double(k), (o.transient_periods + double(k) + 1) * period, r.strobe[k][0],
                     r.strobe[k][1]});
    out.tables.push_back(std::move(strobe));
  }
  return out;
}

// --- continuation ------------------------------------------------------------------------------

namespace {

// A harmonic-balance experiment's simulations (its `simulated` table) of `model` against a
// continued branch in Im (its `branch` table): at each simulated Im inside the branch, the nearest
// θm of a stable stretch of the branch there (linear between the stretch's points); on the branch
// when within 0.01 rad. A simulation that settled elsewhere (another orbit, rest) is off it.
nlohmann::json SimulationCheck(const Table& sim, const Table& branch, ModelKind model) {
  const double code = model == ModelKind::kApproximate ? 0.0
                      : model == ModelKind::kCharges   ? 1.0
                                                       : 2.0;
  std::vector<double> a, t;  // this model's simulations
  const auto am = Column(sim, "amplitude_a"), m = Column(sim, "model"),
             tm = Column(sim, "theta_m_rad");
  for (std::size_t k = 0; k < am.size(); ++k)
    if (m[k] == code) a.push_back(am[k]), t.push_back(tm[k]);
  const BranchSimulationCheck c =
      CompareSimulationsWithBranch(a, t,
                                   {Column(branch, "amplitude_a"), Column(branch, "theta_half_rad"),
                                    Column(branch, "stable"), Column(branch, "branch")});
  nlohmann::json rows = nlohmann::json::array();
  for (const SimulatedOnBranch& v : c.values)
    rows.push_back({{"amplitude_a", v.parameter},
                    {"simulated_theta_m_rad", v.simulated},
                    {"branch_theta_m_rad", v.branch},
                    {"difference_rad", v.simulated - v.branch}});
  return {{"model", code},
          {"compared", c.values.size()},
          {"on_branch", c.on_branch},
          {"tolerance_rad", c.tolerance_rad},
          {"largest_difference_on_branch_rad", c.largest_difference_on_branch_rad},
          {"values", rows},
          {"method",
           "each simulated theta_m of the over experiment at an Im where the branch has a stable "
           "stretch, against the stretch's theta_m there (linear between its points)"}};
}

// The branch and events tables of a continuation and its events' summary.
struct ContinuationTables {
  Table branch, events;
  nlohmann::json events_json = nlohmann::json::array();
  std::string parameter;

  explicit ContinuationTables(const std::string& column)
      : branch(tables::ContinuationBranch(column).Make()),
        events(tables::ContinuationEvents(column).Make()),
        parameter(column) {}
  void AddPoint(double k, double index, const BranchPoint& b) {
    const PeriodicOrbit& q = b.orbit;
    branch.AddRow({k, index, b.parameter, double(q.period), q.stable ? 1.0 : 0.0, q.max_component0,
                   q.min_component0, q.state[0], q.state[1], Mu(q, 0).real(), Mu(q, 0).imag(),
                   Mu(q, 1).real(), Mu(q, 1).imag(),
                   q.multipliers.empty() ? kNaN : std::abs(q.multipliers.front()), b.test_fold,
                   b.test_period_doubling, q.residual, q.half_frequency_amplitude});
  }
  void AddEvent(double index, const BranchEvent& e) {
    const PeriodicOrbit& q = e.orbit;
    events.AddRow({double(events.rows.size()), index, double(EventCode(e.kind)), e.parameter,
                   double(q.period), q.max_component0, q.state[0], q.state[1], Mu(q, 0).real(),
                   Mu(q, 0).imag(), Mu(q, 1).real(), Mu(q, 1).imag(), e.located ? 1.0 : 0.0,
                   q.half_frequency_amplitude});
    events_json.push_back({{"kind", e.kind},
                           {"name", BranchEventName(e.kind)},
                           {"branch", static_cast<int>(index)},
                           {parameter, e.parameter},
                           {"period", q.period},
                           {"theta_max_rad", q.max_component0},
                           {"state", q.state},
                           {"multipliers", MultipliersJson(q.multipliers)},
                           {"located", e.located}});
  }
};

nlohmann::json CascadeJson(const std::vector<CascadeBranch>& switched) {
  nlohmann::json out = nlohmann::json::array();
  for (std::size_t c = 0; c < switched.size(); ++c) {
    const BranchSwitch& sw = switched[c].sw;
    const BranchCoverage cov = CoverageOf(sw.branch.points);
    out.push_back({{"branch", c + 1},
                   {"level", switched[c].level},
                   {"parent_branch", switched[c].parent + 1},
                   {"from_period", sw.from_period},
                   {"period", 2 * sw.from_period},
                   {"at", sw.parameter},
                   {"multiplier_at_switch", {sw.multiplier.real(), sw.multiplier.imag()}},
                   {"offset", sw.offset},
                   {"ok", sw.ok},
                   {"message", sw.message},
                   {"points", sw.branch.points.size()},
                   {"stable_points", cov.stable_points},
                   {"covered", {cov.from, cov.to}},
                   {"events", sw.branch.events.size()},
                   {"end", sw.branch.end_reason},
                   {"shots", sw.branch.shots}});
  }
  return out;
}

nlohmann::json ContinuationMethodJson(const ContinuationOptions& o, const CascadeOptions& cascade) {
  return {{"continuation", "pseudo-arclength, tangent from the bordered Jacobian"},
          {"shooting", ShootingText(o.shooting)},
          {"nodes_per_period", o.shooting.nodes_per_period},
          {"max_residual", o.shooting.max_residual},
          {"max_multiplier", o.max_multiplier},
          {"tolerance", o.shooting.tolerance},
          {"steps", {o.min_step, o.initial_step, o.max_step}},
          {"max_points", o.max_points},
          {"solver", o.shooting.solver.Describe()},
          {"test_functions",
           "det(M - I) fold/branch point, det(M + I) period "
           "doubling, prod(mu_i mu_j - 1) Neimark-Sacker"},
          {"switch_at_period_doubling", cascade.levels},
          {"branch_switching",
           "predictor (x_pd + s v, p_pd), v the eigenvector of the multiplier -1, "
           "corrector on P^2n(x) - x with v.(x - x_pd) = s"},
          {"switch_offset", cascade.offset}};
}

// Each period doubling found (the main branch's and the switched branches') against the nearest
// doubling of the period codes of the brute-force diagram in `file`: into summary.
void DoublingCheck(const std::filesystem::path& file, const std::string& column,
                   const std::vector<const BranchEvent*>& events,
                   const std::vector<CascadeBranch>& switched, nlohmann::json* summary) {
  const Table pts = ReadTable(file, tables::BifurcationPoints(column));
  const DiagramDoublings bf =
      DoublingsOfDiagram(Column(pts, "branch"), Column(pts, column), Column(pts, "period_code"));
  std::vector<std::pair<int, const BranchEvent*>> all;
  for (const BranchEvent* e : events) all.emplace_back(0, e);
  for (std::size_t c = 0; c < switched.size(); ++c)
    for (const BranchEvent& e : switched[c].sw.branch.events) all.emplace_back(int(c + 1), &e);
  const DoublingComparison cmp = CompareDoublings(all, bf);
  nlohmann::json& check = (*summary)["period_doubling_check"];
  for (const DoublingMatch& m : cmp.matches) {
    nlohmann::json c = {{"continuation", m.parameter}, {"period", m.period}, {"branch", m.branch}};
    if (m.matched) {
      c["brute_force"] = m.brute_force;
      c["brute_force_branch"] = m.brute_force_branch;
      c["difference"] = m.difference;
      c["sweep_step"] = bf.sweep_step;
      c["within_step"] = m.within_step;
    }
    check.push_back(c);
  }
  (*summary)["brute_force_doublings"] = bf.doublings.size();
  (*summary)["doublings_compared"] = cmp.compared;
  (*summary)["doublings_within_step"] = cmp.within_step;
}

// Against the experiment named by `over`: a harmonic balance's simulations (Fig 13: its
// simulations of this model against the branch's f/2 amplitude θm at the same Im, on the stable
// stretches), else a brute-force diagram's period doublings.
void OverCheck(const RunContext& ctx, const std::string& over, const std::string& parameter,
               const Table& branch, const std::vector<const BranchEvent*>& events,
               const std::vector<CascadeBranch>& switched, nlohmann::json* summary) {
  nlohmann::json& s = *summary;
  s["over"] = over;
  const std::filesystem::path simulated = ctx.out_root / over / "data" / "simulated.csv";
  if (parameter == "amplitude_a" && std::filesystem::exists(simulated)) {
    try {
      s["simulation_check"] =
          SimulationCheck(ReadTable(simulated, tables::kSimulated), branch, ctx.spec.model);
    } catch (const std::exception& ex) {
      s["over_error"] = ex.what();
    }
    return;
  }
  const std::filesystem::path file = ctx.out_root / over / "data" / "points.csv";
  s["period_doubling_check"] = nlohmann::json::array();
  if (!std::filesystem::exists(file)) {
    s["over_error"] = "no " + file.string() + " (run " + over + " first)";
    return;
  }
  try {
    DoublingCheck(file, parameter, events, switched, summary);
  } catch (const std::exception& ex) {
    s["over_error"] = ex.what();
  }
}

}  // namespace

AnalysisOutput ContinuationAnalysis::Run(const RunContext& ctx) const {
  const auto t_start = std::chrono::steady_clock::now();
  const Pendulum& p = ctx.pendulum;
  const SystemAt at = PendulumFamily(p, parameter);
  const double p0 = start_set ? start : PendulumParameterValue(p, parameter);
  OrbitSearchOptions so = search;
  so.shooting.solver = ShootingSolver(ctx.spec.solver);
  const SweptSystem s0 = at(p0);
  const OrbitSearchResult found =
      FindOrbits(*s0.system, s0.drive_period_s, 0.0, {initial_state[0], initial_state[1]}, so);
  if (!found.ok) return AnalysisOutput::Failed(found.message);
  const PeriodicOrbit* first = StartingOrbit(found.orbits);
  if (!first)
    return AnalysisOutput::Failed(
        "no periodic orbit of period up to " +
        std::to_string(so.only_period > 0 ? so.only_period : so.max_period) +
        " found at the start (" + std::to_string(found.guesses.size()) + " close returns shot)");
  ContinuationOptions o = options;
  o.shooting.solver = so.shooting.solver;
  o.direction = +1;
  const ContinuationResult up = ContinueOrbit(at, p0, *first, o);
  if (!up.ok) return AnalysisOutput::Failed(up.message);
  ContinuationResult down;
  if (both_directions) {
    o.direction = -1;
    down = ContinueOrbit(at, p0, *first, o);
    if (!down.ok) return AnalysisOutput::Failed(down.message);
  }
  const JoinedBranch joined = JoinBranches(down, up);
  // The period-2n branches switched onto at the period doublings, level by level.
  std::vector<CascadeBranch> switched;
  if (cascade.levels > 0) {
    ContinuationResult root;
    root.ok = true;
    root.period = up.period;
    for (const BranchEvent* e : joined.events) root.events.push_back(*e);
    switched = FollowCascade(at, root, o, cascade);
  }
  ContinuationTables t(parameter);
  for (std::size_t k = 0; k < joined.points.size(); ++k)
    t.AddPoint(double(k), 0.0, *joined.points[k]);
  for (const BranchEvent* e : joined.events) t.AddEvent(0.0, *e);
  for (std::size_t c = 0; c < switched.size(); ++c) {
    const ContinuationResult& b = switched[c].sw.branch;
    for (std::size_t k = 0; k < b.points.size(); ++k)
      t.AddPoint(double(k), double(c + 1), b.points[k]);
    for (const BranchEvent& e : b.events) t.AddEvent(double(c + 1), e);
  }
  const BranchCoverage cov = CoverageOf(joined.points);
  AnalysisOutput out;
  out.summary = {{"parameter", parameter},
                 {"start", p0},
                 {"from", options.from},
                 {"to", options.to},
                 {"period", first->period},
                 {"start_state", first->state},
                 {"start_stable", first->stable},
                 {"start_multipliers", MultipliersJson(first->multipliers)},
                 {"orbits_at_start", found.orbits.size()},
                 {"points", joined.points.size()},
                 {"stable_points", cov.stable_points},
                 {"covered", {cov.from, cov.to}},
                 {"events", t.events_json},
                 {"end_up", up.end_reason},
                 {"end_down", both_directions ? down.end_reason : std::string("not run")},
                 {"shots", up.shots + down.shots},
                 {"cascade", CascadeJson(switched)},
                 {"run_time_s", Seconds(t_start)},
                 {"method", ContinuationMethodJson(o, cascade)}};
  if (!over.empty())
    OverCheck(ctx, over, parameter, t.branch, joined.events, switched, &out.summary);
  out.tables = {std::move(t.branch), std::move(t.events)};
  return out;
}

}  // namespace magpend
