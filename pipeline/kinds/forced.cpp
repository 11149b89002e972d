#include "pipeline/kinds/forced.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <limits>
#include <map>
#include <memory>

#include "core/analysis/claims.hpp"
#include "core/analysis/lyapunov.hpp"
#include "core/analysis/periodic_orbit.hpp"
#include "core/analysis/responses.hpp"
#include "core/analysis/tables.hpp"
#include "core/ensemble/thread_pool.hpp"
#include "core/model/pendulum.hpp"
#include "pipeline/kinds/orbits.hpp"
#include "pipeline/spec/profile.hpp"
#include "pipeline/spec/read_options.hpp"
#include "pipeline/spec/spec.hpp"

namespace magpend {

using spec_detail::MapReader;
using spec_detail::Range;

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

const SineDrive& Sine(const Pendulum& p) { return dynamic_cast<const SineDrive&>(p.drive()); }

}  // namespace

// --- forced response ---------------------------------------------------------------------------

namespace {

// One response's entry of the summary.
nlohmann::json ResponseJson(const std::array<double, 2>& y0, const StrobeResult& st, double lambda,
                            double convergence, int attractor, const nlohmann::json& peaks,
                            double resolution_hz) {
  nlohmann::json strobe_json = nlohmann::json::array();
  for (std::size_t j = 0; j < std::min<std::size_t>(st.strobe.size(), 12); ++j)
    strobe_json.push_back({st.strobe[j][0], st.strobe[j][1]});
  auto number = [](double v) {
    return std::isnan(v) ? nlohmann::json(nullptr) : nlohmann::json(v);
  };
  return {{"initial_state", {y0[0], y0[1]}},
          {"period_code", st.period_code},
          {"period", PeriodCodeName(st.period_code)},
          {"closure_rad", st.closure_rad},
          {"amplitude_rad", st.amplitude_rad},
          {"lyapunov_per_s", number(lambda)},
          {"lyapunov_convergence_per_s", number(convergence)},
          {"lyapunov_agrees_with_period", LyapunovAgreesWithPeriod(st.period_code, lambda)},
          {"attractor", AttractorLetter(attractor)},
          {"strobe_first", strobe_json},
          {"spectrum_peaks", peaks},
          {"spectrum_resolution_hz", resolution_hz}};
}

nlohmann::json ForcedMethodJson(const ForcedResponseAnalysis& a, const StrobeOptions& so) {
  return {{"transient_periods", so.transient_periods},
          {"sample_periods", so.sample_periods},
          {"samples_per_period", so.samples_per_period},
          {"tolerance_rad", so.tolerance_rad},
          {"still_threshold_rad", so.still_threshold_rad},
          {"spectrum_window", a.spectrum.window},
          {"lyapunov_periods", a.lyapunov ? a.lyapunov_periods : 0},
          {"lyapunov_convention",
           "largest exponent of the flow of the non-autonomous system "
           "in its 2-D state space (time is not a state), 1/s"},
          {"attractors_told_apart_by",
           "strobe points (periodic) or strobe-cloud mean and "
           "spread (period > 10 or chaotic)"}};
}

// The portrait and strobe rows of response ic.
void AddWindow(double ic, const StrobeResult& st, ResponseTables* tables) {
  for (std::size_t j = 0; j < st.times_s.size(); ++j)
    tables->portrait.AddRow({ic, st.times_s[j], st.states[j][0], st.states[j][1]});
  for (std::size_t j = 0; j < st.strobe.size(); ++j)
    tables->strobe.AddRow(
        {ic, static_cast<double>(j), st.strobe_times_s[j], st.strobe[j][0], st.strobe[j][1]});
}

}  // namespace

AnalysisOutput ForcedResponseAnalysis::Run(const RunContext& ctx) const {
  const auto& a = *this;
  const Pendulum& p = ctx.pendulum;
  const ExperimentSpec& s = ctx.spec;
  AnalysisOutput out;
  const double f = Sine(p).frequency_hz(), T = 1.0 / f;
  StrobeOptions so = a.strobe;
  so.solver = s.solver;
  ResponseTables tables;
  nlohmann::json list = nlohmann::json::array();
  std::vector<double> lambdas;
  std::vector<std::vector<SpectralPeak>> peaks;
  for (std::size_t k = 0; k < a.initial_states.size(); ++k) {
    const StrobeResult st = Stroboscope(p, T, 0.0, a.initial_states[k], so);
    if (!st.ok)
      return AnalysisOutput::Failed("initial state " + std::to_string(k) + ": " + st.message);
    const double ic = static_cast<double>(k);
    AddWindow(ic, st, &tables);
    SpectrumResult sp = SpectrumOfWindow(st, T, so.samples_per_period, a.spectrum);
    if (!sp.ok) return AnalysisOutput::Failed("spectrum: " + sp.message);
    const nlohmann::json pk = tables.AddSpectrum(ic, sp);
    double lambda = kNaN, convergence = kNaN;
    if (a.lyapunov) {
      const LyapunovResult ly = LyapunovAfterStrobe(p, st, T, a.lyapunov_periods, s.solver);
      if (!ly.ok) return AnalysisOutput::Failed("Lyapunov exponent: " + ly.message);
      lambda = ly.exponent_per_s;
      convergence = ly.convergence_per_s;
    }
    const int id = tables.AddAttractor(st, so);
    lambdas.push_back(lambda);
    tables.responses.AddRow({ic, a.initial_states[k][0], a.initial_states[k][1],
                             static_cast<double>(st.period_code), st.amplitude_rad, lambda,
                             static_cast<double>(id)});
    list.push_back(
        ResponseJson(a.initial_states[k], st, lambda, convergence, id, pk, sp.resolution_hz));
    peaks.push_back(std::move(sp.peaks));
  }
  const int distinct = tables.Distinct();
  out.summary = {{"frequency_hz", f},
                 {"drive_period_s", T},
                 {"responses", list},
                 {"distinct_attractors", distinct},
                 {"method", ForcedMethodJson(a, so)}};
  std::vector<int> codes;
  for (const StrobeCloud& c : tables.clouds) codes.push_back(c.code);
  for (const Claim& c : ResponseClaims(a.claims, peaks, codes, lambdas, tables.attractor, distinct))
    out.claims.push_back(c.ToJson());
  out.tables = tables.Take();
  return out;
}

// --- bifurcation -------------------------------------------------------------------------------

namespace {

// The maxima and points rows of every branch, its class histogram, and the exponents that agree
// with the class.
struct BranchTables {
  Table maxima, points;
  nlohmann::json branches = nlohmann::json::array();
  const BifurcationBranch* fixed = nullptr;
  const BifurcationBranch* up = nullptr;
  int agree = 0, compared = 0;
  BranchDifference difference{};  // fixed against up (both present)
};

BranchTables TabulateBranches(const BifurcationResult& r, const std::string& column) {
  BranchTables t{tables::BifurcationMaxima(column).Make(),
                 tables::BifurcationPoints(column).Make()};
  const BranchClassCounts counts = CountClasses(r);
  for (std::size_t b = 0; b < r.branches.size(); ++b) {
    const BifurcationBranch& br = r.branches[b];
    const double code = br.mode == "fixed" ? 0 : br.mode == "up" ? 1 : 2;
    if (br.mode == "fixed") t.fixed = &br;
    if (br.mode == "up") t.up = &br;
    for (const BifurcationPoint& q : br.points) {
      for (double m : q.maxima_rad) t.maxima.AddRow({code, q.value, m});
      t.points.AddRow({code, q.value, static_cast<double>(q.period_code), q.amplitude_rad,
                       q.lyapunov_per_s, q.ok ? 1.0 : 0.0});
    }
    t.branches.push_back({{"mode", br.mode}, {"period_code_counts", counts.period_code_counts[b]}});
  }
  t.agree = counts.lyapunov_agree;
  t.compared = counts.lyapunov_compared;
  if (t.fixed && t.up) t.difference = CompareFixedAndContinued(*t.fixed, *t.up);
  return t;
}

nlohmann::json SweepEngineJson(const std::string& engine, const BifurcationOptions& o,
                               const BifurcationResult& r) {
  char solver[96];
  std::snprintf(solver, sizeof solver, "SUNDIALS %s, rtol %g, atol %g",
                MethodName(o.strobe.solver.method), o.strobe.solver.rtol, o.strobe.solver.atol);
  const bool kernel_lyapunov = engine == "ensemble" && o.lyapunov_on_kernel;
  nlohmann::json j = {
      {"engine", engine},
      {"threads", r.threads},
      {"sweep_seconds", r.sweep_seconds},  // wall time; the ensemble's λ run inside it
      {"lyapunov_thread_seconds", r.lyapunov_seconds},
      {"lyapunov_integrator",
       kernel_lyapunov
           ? std::string(o.engine.method == StepMethod::kDopri5 ? "Dormand-Prince 5(4)" : "RK4")
                 .append(" on the sweep's steps, tangent by forward-mode derivatives "
                         "of the equation of motion, renormalised every period")
           : std::string(solver)},
      {"lyapunov_tolerance_per_s", o.lyapunov_tolerance_per_s}};
  if (engine == "ensemble") {
    const StrobeCellsOptions& e = o.engine;
    const bool adaptive = e.method == StepMethod::kDopri5;
    j["integrator"] =
        std::string(adaptive ? "Dormand-Prince 5(4) with a step per lane (error control per "
                               "lane, steps clipped to every period end)"
                             : "fixed-step RK4")
            .append(
                ", SIMD across values (ensemble kernel, per-lane drive); continued branches "
                "as chains advanced beside the fixed branch");
    j["method"] = StepMethodName(e.method);
    j["simd_target"] = r.target;
    j["lanes"] = r.lanes;
    j["accepted_steps"] = r.accepted_steps;
    if (adaptive) {
      j["rtol"] = e.control.rtol;
      j["atol"] = e.control.atol;
      j["max_step_s"] = e.control.max_step_s;
      j["rejected_steps"] = r.rejected_steps;
    } else {
      j["steps_per_period_min"] = e.steps_per_period;
      j["max_step_s"] = e.max_step_s;
    }
    j["early_exit"] = {{"enabled", e.early_exit},
                       {"tolerance_rad", e.exit_tolerance_rad},
                       {"repeats", e.exit_repeats}};
  } else {
    j["integrator"] = solver;
  }
  return j;
}

nlohmann::json SweepReferenceJson(const BifurcationOptions& o, const SweepReference& ref) {
  char solver[96];
  std::snprintf(solver, sizeof solver, "SUNDIALS %s, rtol %g, atol %g",
                MethodName(o.reference_solver.method), o.reference_solver.rtol,
                o.reference_solver.atol);
  nlohmann::json rows = nlohmann::json::array();
  for (const SweepReferenceRow& row : ref.rows)
    rows.push_back({{"branch", row.mode},
                    {"value", row.value},
                    {"code", row.code},
                    {"reference_code", row.reference_code},
                    {"maxima_difference_rad", row.maxima_difference_rad},
                    {"closure_rad", row.closure_rad}});
  return {{"what",
           "a seeded sample of values of every branch rerun through SUNDIALS (Stroboscope, "
           "maxima as events) from the state the ensemble started that value from"},
          {"solver", solver},
          {"values_per_branch", o.reference_sample},
          {"compared", ref.compared},
          {"same_class", ref.same_class},
          {"same_class_share", ref.compared > 0 ? double(ref.same_class) / ref.compared : 0.0},
          {"periodic_compared", ref.periodic_compared},
          {"maxima_within_tolerance", ref.maxima_agree},
          {"maxima_tolerance_rad", o.maxima_tolerance_rad},
          {"max_maxima_difference_rad", ref.max_maxima_difference_rad},
          {"periodic_cycles_checked", ref.cycles_checked},
          {"periodic_cycles_closed", ref.cycles_closed},
          {"max_closure_rad", ref.max_closure_rad},
          {"seconds", ref.seconds},
          {"rows", rows}};
}

// Every value whose class and λ₁ disagree, shot from its last strobe point (the window ends at a
// strobe time, so t0 = 0 is its phase), and the robust periodic values confirmed; the classes
// after the check, and claim 8 read on them: into summary["class_checks"] and the checks' table.
void CheckClasses(const BifurcationAnalysis& a, const SystemAt& at, const BifurcationResult& r,
                  const IntegratorOptions& spec_solver, int threads, AnalysisOutput* out) {
  const ClassCheckSelection sel = SelectClassChecks(r, a.max_checks);
  ClassCheckOptions co;
  co.shooting.solver = ShootingSolver(spec_solver);
  std::vector<ClassCheck> checks(sel.candidates.size());
  const auto check_start = std::chrono::steady_clock::now();
  RunParallel(sel.candidates.size(), threads, [&](std::size_t i) {
    const BifurcationPoint& q =
        r.branches[sel.candidates[i].branch].points[sel.candidates[i].point];
    const SweptSystem sys = at(q.value);
    checks[i] =
        CheckClassByShooting(*sys.system, sys.drive_period_s, {q.final_state[0], q.final_state[1]},
                             q.period_code, q.lyapunov_per_s, co);
  });
  // The robust periodic values: each must have a stable orbit of its period.
  std::vector<ClassCheck> confirmations(sel.robust.size());
  RunParallel(sel.robust.size(), threads, [&](std::size_t i) {
    const BifurcationPoint& q = r.branches[sel.robust[i].branch].points[sel.robust[i].point];
    const SweptSystem sys = at(q.value);
    confirmations[i] = ConfirmPeriodicClass(
        *sys.system, sys.drive_period_s, {q.final_state[0], q.final_state[1]}, q.period_code, co);
  });
  const ConfirmationTally robust = TallyConfirmations(confirmations);
  Table ct = tables::BifurcationClassChecks(a.parameter).Make();
  for (std::size_t i = 0; i < sel.candidates.size(); ++i) {
    const ClassCheck& c = checks[i];
    const BifurcationPoint& q =
        r.branches[sel.candidates[i].branch].points[sel.candidates[i].point];
    const std::string& mode = r.branches[sel.candidates[i].branch].mode;
    ct.AddRow({mode == "fixed" ? 0.0
               : mode == "up"  ? 1.0
                               : 2.0,
               q.value, double(q.period_code), q.lyapunov_per_s, double(c.refined_code),
               c.converged ? 1.0 : 0.0, double(c.orbit_period), c.stable ? 1.0 : 0.0,
               c.max_multiplier, c.residual});
  }
  const RefinedDiagram after = ApplyClassChecks(r, sel.candidates, checks);
  const BranchTables t2 = TabulateBranches(
      after.diagram, a.parameter == "frequency_hz" ? "frequency_hz" : "amplitude_a");
  nlohmann::json claim = nullptr;
  if (t2.fixed && t2.up && t2.compared > 0)
    claim = MultistabilityClaim(t2.difference.differ, t2.difference.compared, t2.agree, t2.compared)
                .ToJson();
  out->summary["class_checks"] = {
      {"disagreeing", sel.disagreeing},
      {"at_rest_on_an_unstable_equilibrium", sel.unstable_rest},
      {"checked", sel.candidates.size()},
      {"changed", after.changed},
      {"outcomes", after.outcomes},
      {"lyapunov_agrees_with_period_after", t2.agree},
      // Values consistent after the check: λ₁ agrees with the refined class, or a stable orbit
      // of the refined class was shot there (λ₁ over the short accumulation is then wrong).
      {"consistent_after", t2.agree + after.stable_orbit},
      {"stable_orbit_found", after.stable_orbit},
      {"branches_after", t2.branches},
      {"claim_8_after", claim},
      {"robust_periodic",
       {{"values", sel.robust_periodic},
        {"shot", sel.robust.size()},
        {"stable_orbit", robust.stable},
        {"shorter_period", robust.shorter_period},
        {"unstable_orbit", robust.unstable},
        {"not_converged", robust.not_converged},
        {"largest_multiplier", robust.largest_multiplier},
        {"method",
         "every value of a periodic class n whose lambda1 agrees with it (below -kLyapunovZero) "
         "is shot at period n from its last strobe point: a stable orbit confirms it "
         "(shorter_period: its minimal period divides n)"}}},
      {"seconds",
       std::chrono::duration<double>(std::chrono::steady_clock::now() - check_start).count()},
      {"method",
       "values of a periodic class or class 11 whose class and lambda1 disagree (claims.hpp: "
       "kLyapunovZero) are shot from "
       "their last strobe point: a periodic class n must have a stable orbit of period n there "
       "(else it becomes 11); class 11 gets the period of the first stable orbit found from the "
       "close returns of 24 strobe points (else it stays 11); Newton: 12 iterations, residual "
       "below 1e-6"}};
  out->tables.push_back(std::move(ct));
}

}  // namespace

AnalysisOutput BifurcationAnalysis::Run(const RunContext& ctx) const {
  const auto& a = *this;
  const Pendulum& p = ctx.pendulum;
  const ExperimentSpec& s = ctx.spec;
  AnalysisOutput out;
  const auto start = std::chrono::steady_clock::now();
  const SineDrive& d = Sine(p);
  const double im1 = d.amplitude_1_a(), im2 = d.amplitude_2_a(), f0 = d.frequency_hz(),
               phase = d.phase_rad();
  const bool by_frequency = a.parameter == "frequency_hz";
  const ModelKind kind = p.kind();
  const PendulumParameters params = p.parameters();
  const SystemAt at = [&](double v) {
    const double f = by_frequency ? v : f0;
    auto drive =
        std::make_shared<SineDrive>(by_frequency ? im1 : v, by_frequency ? im2 : v, f, phase);
    return SweptSystem{std::make_shared<Pendulum>(kind, params, drive), 1.0 / f};
  };
  BifurcationOptions o = a.options;
  o.strobe.solver = s.solver;
  o.strobe.samples_per_period = 0;
  if (a.engine == "ensemble") o.strobe.transient_periods = std::ceil(o.strobe.transient_periods);
  PendulumSweep sweep;
  sweep.kind = kind;
  sweep.parameters = params;
  sweep.by_frequency = by_frequency;
  sweep.amplitude_1_a = im1;
  sweep.amplitude_2_a = im2;
  sweep.frequency_hz = f0;
  sweep.phase_rad = phase;
  const BifurcationResult r =
      a.engine == "ensemble" ? EnsembleBifurcation(sweep, o) : Bifurcation(at, o);
  if (!r.ok) return AnalysisOutput::Failed(r.message);
  BranchTables t = TabulateBranches(r, by_frequency ? "frequency_hz" : "amplitude_a");
  const int differ = t.difference.differ, both = t.difference.compared;
  out.summary = {
      {"parameter", a.parameter},
      {"from", o.from},
      {"to", o.to},
      {"count", o.count},
      {"branches", t.branches},
      {"failed_points", r.failed_points},
      {"values_where_fixed_and_continued_differ", differ},
      {"values_compared", both},
      {"lyapunov_agrees_with_period", t.agree},
      {"lyapunov_compared", t.compared},
      {"lyapunov_zero_per_s", kLyapunovZero},
      {"run_time_s",
       std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count()},
      {"method",
       {{"transient_periods", o.strobe.transient_periods},
        {"sample_periods", o.strobe.sample_periods},
        {"tolerance_rad", o.strobe.tolerance_rad},
        {"lyapunov_periods", o.lyapunov ? o.lyapunov_periods : 0},
        {"rest_kick_rad", o.rest_kick_rad},
        {"maxima", a.engine == "ensemble"
                       ? "theta-dot = 0 on each RK4 step's cubic Hermite interpolant"
                       : "events of the integrator: theta-dot crossing zero downwards"}}},
      {"engine", SweepEngineJson(a.engine, o, r)}};
  if (a.engine == "ensemble") out.summary["reference"] = SweepReferenceJson(o, r.reference);
  if (t.fixed && t.up && o.lyapunov && t.compared > 0)
    out.claims.push_back(MultistabilityClaim(differ, both, t.agree, t.compared).ToJson());
  out.tables = {std::move(t.maxima), std::move(t.points)};
  if (a.check_by_shooting) CheckClasses(a, at, r, s.solver, o.threads, &out);
  return out;
}

// --- harmonic balance --------------------------------------------------------------------------

AnalysisOutput HarmonicBalanceAnalysis::Run(const RunContext& ctx) const {
  const auto& a = *this;
  const Pendulum& p = ctx.pendulum;
  const ExperimentSpec& s = ctx.spec;
  AnalysisOutput out;
  const double f = Sine(p).frequency_hz(), phase = Sine(p).phase_rad();
  std::vector<double> currents(a.count);
  for (int k = 0; k < a.count; ++k)
    currents[k] = a.from_a + (a.to_a - a.from_a) * k / (a.count - 1);
  HbSweepOptions so = a.sweep;
  so.simulation.solver = s.solver;
  const HbSweepResult r = SweepHarmonicBalance(p.parameters(), f, phase, currents, so);
  if (!r.ok) {
    out.ok = false;
    out.message = r.message;
    return out;
  }
  // balance: kind 0 = our branch (stable 0/1), 1 = a root of the paper's Eq. (20) (stable NaN).
  Table balance = tables::kBalance.Make();
  // simulated: model 0 = approximate (hb), 1 = model 1, 2 = model 2; NaN amplitude when escaped.
  Table simulated = tables::kSimulated.Make();
  int above = 0, paper_agrees = 0, ours_agrees = 0;
  nlohmann::json points = nlohmann::json::array();
  for (const HbSweepPoint& q : r.points) {
    const double im = q.current_amplitude_a;
    for (const HbBranch& b : q.balance.branches)
      if (!b.trivial) balance.AddRow({im, 0, b.amplitude_rad, b.stable ? 1.0 : 0.0});
    for (double root : q.balance.paper_roots_rad) balance.AddRow({im, 1, root, kNaN});
    double model1 = kNaN;
    for (std::size_t m = 0; m < q.simulated.size(); ++m) {
      const SubharmonicAmplitude& sa = q.simulated[m];
      const ModelKind mk = so.simulated_models[m];
      const double code = mk == ModelKind::kCharges ? 1 : mk == ModelKind::kFitted ? 2 : 0;
      simulated.AddRow({im, code, sa.ok ? sa.amplitude_rad : kNaN, sa.escaped ? 1.0 : 0.0});
      if (mk == ModelKind::kCharges && sa.ok) model1 = sa.amplitude_rad;
    }
    points.push_back({{"amplitude_a", im},
                      {"paper_roots_rad", q.balance.paper_roots_rad},
                      {"branches", q.balance.branches.size()},
                      {"comparison", q.balance.comparison},
                      {"max_disagreement_relative", q.balance.max_disagreement_relative}});
    if (a.claim_above_a >= 0 && im > a.claim_above_a && !std::isnan(model1)) {
      ++above;
      auto close = [&](double x) { return std::abs(x - model1) <= a.claim_tolerance * model1; };
      paper_agrees +=
          std::any_of(q.balance.paper_roots_rad.begin(), q.balance.paper_roots_rad.end(), close);
      ours_agrees +=
          std::any_of(q.balance.branches.begin(), q.balance.branches.end(),
                      [&](const HbBranch& b) { return !b.trivial && close(b.amplitude_rad); });
    }
  }
  out.summary = {
      {"frequency_hz", f},
      {"phase_rad", phase},
      {"from_a", a.from_a},
      {"to_a", a.to_a},
      {"count", a.count},
      {"points", points},
      {"method",
       {{"ansatz", "theta = A cos(wt/2) + B sin(wt/2) (Eq. (19))"},
        {"quadrature_points", so.balance.quadrature_points},
        {"newton_starts", so.balance.start_amplitudes * so.balance.start_phases + 1},
        {"stability", "Floquet multipliers of the approximate model about the ansatz orbit"},
        {"simulation", "f/2 component of theta after the transient"},
        {"transient_periods", so.simulation.transient_drive_periods},
        {"sample_response_periods", so.simulation.sample_response_periods}}}};
  if (a.claim_above_a >= 0)
    out.claims.push_back(
        HarmonicBalanceClaim(a.claim_above_a, above, paper_agrees, ours_agrees, a.claim_tolerance)
            .ToJson());
  out.tables = {std::move(balance), std::move(simulated)};
  return out;
}

}  // namespace magpend
