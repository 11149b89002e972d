#include "pipeline/kinds/quasi_static.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <numbers>

#include "core/analysis/claims.hpp"
#include "core/analysis/summaries/summary_of.hpp"
#include "core/analysis/tables.hpp"
#include "core/io/atomic_file.hpp"
#include "core/io/lvm.hpp"
#include "core/model/pendulum.hpp"
#include "core/rig/virtual_rig.hpp"
#include "pipeline/kinds/experiment.hpp"
#include "pipeline/spec/read_options.hpp"
#include "pipeline/spec/spec.hpp"

namespace magpend {

using spec_detail::MapReader;
using spec_detail::Range;

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kTwoPi = 2.0 * std::numbers::pi;

// The log's angle (its known offset removed) and the swept coil's logged current.
std::string Signals(const EncoderLog& log, bool coil_1, std::vector<double>* theta,
                    std::vector<double>* current) {
  *theta = ProtocolTheta(log);
  *current = coil_1 ? log.i1_a : log.i2_a;
  const bool any =
      std::any_of(current->begin(), current->end(), [](double v) { return std::isfinite(v); });
  if (current->size() != theta->size() || !any)
    return std::string("the log has no ")
        .append(coil_1 ? "i1_A" : "i2_A")
        .append(" column: the protocol is read against the swept coil's logged current");
  return "";
}

// One compared model: its equilibria along the sweep.
struct ModelSweep {
  std::string id, label;
  ModelEquilibria eq;
  BranchSet branches;
};

std::string LoadModels(const RunContext& ctx, const std::vector<std::string>& ids,
                       const std::string& parameter, std::vector<ModelSweep>* out) {
  const bool coil_1 = parameter == "current_1_a";
  const double held = coil_1 ? ctx.spec.drive.constant.i2_a : ctx.spec.drive.constant.i1_a;
  const char* held_key = coil_1 ? "current_2_a" : "current_1_a";
  for (const std::string& id : ids) {
    nlohmann::json r;
    if (std::string why = LoadCompared(ctx, id, "equilibrium_sweep", &r); !why.empty()) return why;
    if (SummaryOf<EquilibriumSweepSummary>(r).parameter != parameter)
      return "model experiment '" + id + "' sweeps another current than " + parameter;
    if (std::abs(r["drive"].value(held_key, kNaN) - held) > 1e-9)
      return "model experiment '" + id + "' holds " + held_key + " at another value";
    ModelSweep m;
    m.id = id;
    m.label = "model " + r.value("model", std::string("?"));
    if (r.contains("parameter_sources")) m.label += ", fitted";
    Table t;
    if (std::string why = ReadComparedTable(ctx, id, r, "equilibria", &t); !why.empty()) return why;
    ModelEquilibria& e = m.eq;
    e.current_a = Column(t, t.columns.front());
    e.theta_rad = Column(t, "theta_rad");
    e.stable = Column(t, "stable");
    e.re1_per_s = Column(t, "eig1_re_per_s");
    e.im1_per_s = Column(t, "eig1_im_per_s");
    e.re2_per_s = Column(t, "eig2_re_per_s");
    e.im2_per_s = Column(t, "eig2_im_per_s");
    std::map<double, std::vector<double>> by_current;
    for (std::size_t k = 0; k < e.current_a.size(); ++k) {
      auto& v = by_current[e.current_a[k]];
      if (e.stable[k] > 0.5) v.push_back(e.theta_rad[k]);
    }
    for (auto& [c, v] : by_current) {
      m.branches.current_a.push_back(c);
      std::sort(v.begin(), v.end());
      m.branches.stable_theta_rad.push_back(v);
    }
    out->push_back(std::move(m));
  }
  return "";
}

void AddModelEquilibria(const std::vector<ModelSweep>& models, Table* t) {
  for (std::size_t m = 0; m < models.size(); ++m) {
    const ModelEquilibria& s = models[m].eq;
    for (std::size_t k = 0; k < s.current_a.size(); ++k)
      t->AddRow({static_cast<double>(m), s.current_a[k], s.theta_rad[k], s.stable[k],
                 s.re1_per_s[k], s.im1_per_s[k], s.re2_per_s[k], s.im2_per_s[k]});
  }
}

nlohmann::json FoldJson(const RampFold& f) {
  return {{"direction", f.direction > 0 ? "rising" : "falling"},
          {"current_a", f.current_a},
          {"theta_before_rad", f.theta_before_rad},
          {"theta_after_rad", f.theta_after_rad}};
}

// The ramp's protocol: hold_s at from_a, to to_a in ramp_s and back in ramp_s, the other coil held.
RigRun RampRun(const EquilibriumRampAnalysis& a, std::size_t swept, double held) {
  RigRun run;
  run.drive = "profile";
  run.duration_s = a.hold_s + 2 * a.ramp_s;
  for (const auto& [t, i] :
       {std::pair{0.0, a.from_a}, std::pair{a.hold_s, a.from_a},
        std::pair{a.hold_s + a.ramp_s, a.to_a}, std::pair{a.hold_s + 2 * a.ramp_s, a.from_a}}) {
    if (!run.profile_t_s.empty() && t <= run.profile_t_s.back()) continue;  // hold_s = 0
    std::array<double, 2> knot{};
    knot[swept] = i;
    knot[1 - swept] = held;
    run.profile_t_s.push_back(t);
    run.profile_a.push_back(knot);
  }
  return run;
}

nlohmann::json SharesJson(const std::map<int, CoexistenceCount>& share) {
  nlohmann::json shares = nlohmann::json::object();
  for (const auto& [claim, e] : share) shares[std::to_string(claim)] = e.Share();
  return shares;
}

// One model against the ramp: its paths and folds into the tables, its agreement as JSON.
nlohmann::json RampModelJson(const RampReading& reading, const ModelSweep& model, double index,
                             const RampModelOptions& o, const std::vector<double>& grid,
                             const std::vector<int>& claims, Table* paths, Table* model_folds) {
  const RampModelComparison c = CompareRampToModel(reading, model.branches, o);
  for (const QuasiStaticPath* p : {&c.first, &c.second}) {
    const double dir = p == &c.first ? c.first_direction : -c.first_direction;
    for (std::size_t k = 0; k < p->current_a.size(); ++k)
      paths->AddRow({index, dir, p->current_a[k], p->theta_rad[k]});
    for (const RampFold& f : p->folds)
      model_folds->AddRow({index, static_cast<double>(f.direction), f.current_a, f.theta_before_rad,
                           f.theta_after_rad});
  }
  nlohmann::json pairs = nlohmann::json::array();
  for (const FoldPair& f : c.folds) {
    nlohmann::json pr = {{"direction", f.direction > 0 ? "rising" : "falling"},
                         {"experiment_a", f.experiment_a}};
    pr["model_a"] = f.matched ? nlohmann::json(f.model_a) : nlohmann::json(nullptr);
    pr["difference_a"] = f.matched ? nlohmann::json(f.difference_a) : nlohmann::json(nullptr);
    pairs.push_back(pr);
  }
  nlohmann::json unmatched = nlohmann::json::array();
  for (const RampFold& f : c.unmatched_model_folds) unmatched.push_back(FoldJson(f));
  // Where the model's own paths would show two states (the experiment's grid).
  std::vector<double> up, down;
  for (double i : grid) {
    up.push_back(PathAngleAt(c.PathOf(1), i));
    down.push_back(PathAngleAt(c.PathOf(-1), i));
  }
  return {
      {"id", model.id},
      {"model", model.label},
      {"rms_theta_rad", c.rms_theta_rad},
      {"max_abs_theta_rad", c.max_abs_theta_rad},
      {"compared_windows", c.compared_windows},
      {"folds", pairs},
      {"model_folds_unmatched", unmatched},
      {"two_states_share_by_claim", SharesJson(CountCoexistence(up, down, claims, o.jump_rad))}};
}

// Claims 1–3 of one sign region from the ramp, with the models' shares of two states there.
nlohmann::json RampClaimJson(int claim, const CoexistenceCount& e, const nlohmann::json& per_model,
                             double held, const std::string& swept) {
  nlohmann::json model_shares = nlohmann::json::object();
  for (const auto& pm : per_model)
    model_shares[pm["id"].get<std::string>()] =
        pm["two_states_share_by_claim"].value(std::to_string(claim), kNaN);
  Claim c = RampCoexistenceClaim(claim, e.compared, e.two_states);
  c.evidence["held_current_a"] = held;
  c.evidence["swept"] = swept;
  c.evidence["models_two_states_share"] = model_shares;
  return c.ToJson();
}

}  // namespace

// --- equilibrium_ramp ----------------------------------------------------------------------------

AnalysisOutput EquilibriumRampAnalysis::Run(const RunContext& ctx) const {
  const auto& a = *this;
  const ExperimentSpec& s = ctx.spec;
  const bool coil_1 = a.parameter == "current_1_a";
  const double held = coil_1 ? s.drive.constant.i2_a : s.drive.constant.i1_a;
  const RigRun run = RampRun(a, coil_1 ? 0 : 1, held);
  ProtocolLog logged;
  bool bad_input = false;
  if (const std::string why = LoadProtocolLog(ctx, a.source, run, &logged, &bad_input);
      !why.empty())
    return bad_input ? AnalysisOutput::BadInput(why) : AnalysisOutput::Failed(why);
  std::vector<double> theta, current;
  if (const std::string why = Signals(logged.log, coil_1, &theta, &current); !why.empty())
    return AnalysisOutput::BadInput(why);
  const RampReading reading = ReadRamp(logged.log.t_s, theta, current, a.reading);
  if (reading.points.size() < 4)
    return AnalysisOutput::BadInput("the log is too short for the ramp's windows");
  std::vector<ModelSweep> models;
  if (const std::string why = LoadModels(ctx, a.source.models, a.parameter, &models); !why.empty())
    return AnalysisOutput::BadInput(why);

  AnalysisOutput out;
  Table ramp = tables::kRamp.Make(), folds = tables::kRampFolds.Make(),
        model_eq = tables::kModelEquilibria.Make(), paths = tables::kModelPaths.Make(),
        model_folds = tables::kModelFolds.Make();
  for (const RampPoint& p : reading.points)
    ramp.AddRow(
        {p.t_s, p.current_a, p.theta_rad, static_cast<double>(p.direction), p.settled ? 1.0 : 0.0});
  nlohmann::json exp_folds = nlohmann::json::array();
  for (const RampFold& f : reading.folds) {
    folds.AddRow({static_cast<double>(f.direction), f.current_a, f.theta_before_rad,
                  f.theta_after_rad, f.t_s});
    exp_folds.push_back(FoldJson(f));
  }
  AddModelEquilibria(models, &model_eq);
  // Coexisting states: the grid of currents where both directions have a settled reading.
  const double tol = 0.05;  // A: about two windows of the full profile's ramp
  const std::vector<double> grid = SettledCurrentGrid(reading, tol);
  std::vector<double> up, down;
  std::vector<int> claims;
  for (double c : grid) {
    up.push_back(RampAngleAt(reading, 1, c, tol));
    down.push_back(RampAngleAt(reading, -1, c, tol));
    claims.push_back(coil_1 ? ClaimOfCurrents(c, held) : ClaimOfCurrents(held, c));
  }
  const auto exp_share = CountCoexistence(up, down, claims, a.reading.jump_rad);
  const RampModelOptions mo{.from_a = a.from_a, .to_a = a.to_a, .jump_rad = a.reading.jump_rad};
  nlohmann::json per_model = nlohmann::json::array();
  for (std::size_t m = 0; m < models.size(); ++m)
    per_model.push_back(RampModelJson(reading, models[m], static_cast<double>(m), mo, grid, claims,
                                      &paths, &model_folds));
  for (const auto& [claim, e] : exp_share)
    out.claims.push_back(RampClaimJson(claim, e, per_model, held, a.parameter));
  const std::string method =
      "window means of theta and the logged current; a step of the window mean > jump_rad is a "
      "jump (fold: the current before it); windows < settle_s after a jump left out; models: the "
      "stable equilibrium followed through the sweep (nearest the previous angle), starting on "
      "the experiment's first branch; RMS over the settled windows against the path of the same "
      "direction at the nearest sweep value";
  out.top_level["agreement"] = {
      {"experiment_folds", exp_folds}, {"models", per_model}, {"method", method}};
  out.summary = {{"parameter", a.parameter},
                 {"held_current_a", held},
                 {"from_a", a.from_a},
                 {"to_a", a.to_a},
                 {"ramp_s", a.ramp_s},
                 {"hold_s", a.hold_s},
                 {"window_s", a.reading.window_s},
                 {"jump_rad", a.reading.jump_rad},
                 {"settle_s", a.reading.settle_s},
                 {"folds", exp_folds},
                 {"two_states_share_by_claim", SharesJson(exp_share)},
                 {"agreement", per_model}};
  AddProtocolSource(a.source, &logged, &out);
  for (Table* t : {&ramp, &folds, &model_eq, &paths, &model_folds})
    out.tables.push_back(std::move(*t));
  return out;
}

// --- small_oscillations --------------------------------------------------------------------------

std::vector<double> SmallOscillationsAnalysis::VisitCurrents() const {
  std::vector<double> v;
  for (int k = 0; k < levels; ++k) v.push_back(from_a + (to_a - from_a) * k / (levels - 1));
  for (int k = levels - 2; k >= 0; --k) v.push_back(v[static_cast<std::size_t>(k)]);
  return v;
}

namespace {

// The taps' protocol: each visit steps to its current, settles, then both coils' commands move by
// tap_a towards zero (up from zero) for tap_s, so that the tap moves the pendulum whichever coil
// it sits at.
RigRun TapRun(const SmallOscillationsAnalysis& a, std::size_t swept, double held,
              const std::vector<double>& visits) {
  const double len = a.VisitLength();
  constexpr double kEdge_s = 0.005;  // the tap's rise and fall
  RigRun run;
  run.drive = "profile";
  run.duration_s = static_cast<double>(visits.size()) * len;
  auto knot = [&](double t, double i, double tap = 0.0) {
    std::array<double, 2> k{};
    k[swept] = i + (i > 0 ? -tap : tap);
    k[1 - swept] = held + (held > 0 ? -tap : tap);
    if (!run.profile_t_s.empty() && t <= run.profile_t_s.back()) return;
    run.profile_t_s.push_back(t);
    run.profile_a.push_back(k);
  };
  for (std::size_t v = 0; v < visits.size(); ++v) {
    const double t0 = static_cast<double>(v) * len, c = visits[v];
    const double t_tap = t0 + a.step_s + a.settle_s;
    knot(t0, v == 0 ? c : visits[v - 1]);
    knot(t0 + a.step_s, c);
    knot(t_tap, c);
    knot(t_tap + kEdge_s, c, a.tap_a);
    knot(t_tap + a.tap_s - kEdge_s, c, a.tap_a);
    knot(t_tap + a.tap_s, c);
  }
  knot(run.duration_s, visits.back());
  return run;
}

constexpr const char* kDecayMethod =
    "each free decay fitted from fit_skip_s after its tap to theta_eq + exp(sigma t) (a cos "
    "omega t + b sin omega t) (variable projection); against each model's stable equilibrium "
    "at the nearest sweep value nearest theta_eq: Re = the larger real part, Im = |Im|";

nlohmann::json DecayModelJson(const ModelSweep& m, const std::vector<MeasuredDecay>& measured) {
  const DecayComparison c = CompareDecays(measured, m.eq);
  nlohmann::json rows = nlohmann::json::array();
  for (const DecayPair& p : c.pairs)
    rows.push_back(
        {{"current_a", p.experiment.current_a},
         {"theta_eq_rad", p.experiment.theta_rad},
         {"model_theta_rad", p.model_theta_rad},
         {"re_per_s", {{"experiment", p.experiment.re_per_s}, {"model", p.model_re_per_s}}},
         {"im_per_s", {{"experiment", p.experiment.im_per_s}, {"model", p.model_im_per_s}}}});
  return {{"id", m.id},
          {"model", m.label},
          {"compared_decays", c.compared},
          {"rms_re_difference_per_s", c.rms_re_difference_per_s},
          {"mean_re_difference_per_s", c.mean_re_difference_per_s},
          {"rms_im_difference_per_s", c.rms_im_difference_per_s},
          {"rms_frequency_difference_hz", c.rms_frequency_difference_hz},
          {"rms_relative_frequency_difference", c.rms_relative_frequency_difference},
          {"max_relative_frequency_difference", c.max_relative_frequency_difference},
          {"per_decay", rows}};
}

}  // namespace

AnalysisOutput SmallOscillationsAnalysis::Run(const RunContext& ctx) const {
  const auto& a = *this;
  const ExperimentSpec& s = ctx.spec;
  const bool coil_1 = a.parameter == "current_1_a";
  const double held = coil_1 ? s.drive.constant.i2_a : s.drive.constant.i1_a;
  const std::vector<double> visits = a.VisitCurrents();
  const double len = a.VisitLength();
  const RigRun run = TapRun(a, coil_1 ? 0 : 1, held, visits);
  ProtocolLog logged;
  bool bad_input = false;
  if (const std::string why = LoadProtocolLog(ctx, a.source, run, &logged, &bad_input);
      !why.empty())
    return bad_input ? AnalysisOutput::BadInput(why) : AnalysisOutput::Failed(why);
  std::vector<double> theta, current;
  if (const std::string why = Signals(logged.log, coil_1, &theta, &current); !why.empty())
    return AnalysisOutput::BadInput(why);
  const std::vector<double>& t = logged.log.t_s;
  if (t.empty() || t.back() < static_cast<double>(visits.size()) * len - 1.0)
    return AnalysisOutput::BadInput("the log is shorter than the protocol (" +
                                    std::to_string(visits.size()) + " taps of " +
                                    std::to_string(len) + " s)");
  std::vector<ModelSweep> models;
  if (const std::string why = LoadModels(ctx, a.source.models, a.parameter, &models); !why.empty())
    return AnalysisOutput::BadInput(why);

  AnalysisOutput out;
  Table decays = tables::kDecays.Make(), samples = tables::kDecaySamples.Make(),
        model_eq = tables::kModelEquilibria.Make();
  AddModelEquilibria(models, &model_eq);
  std::vector<MeasuredDecay> measured;
  nlohmann::json per_decay = nlohmann::json::array();
  int ok = 0;
  for (std::size_t v = 0; v < visits.size(); ++v) {
    const double from = static_cast<double>(v) * len + a.step_s + a.settle_s + a.tap_s;
    const SampleWindow w =
        WindowOf(t, theta, current, from + a.fit_skip_s, static_cast<double>(v + 1) * len);
    const DecayFit f = FitFreeDecay(w.t_s, w.theta_rad);
    const double ci = w.mean_current_a;
    const int dir = v < static_cast<std::size_t>(a.levels) ? 1 : -1;
    decays.AddRow({static_cast<double>(v), static_cast<double>(dir), ci, f.theta_eq_rad, f.re_per_s,
                   f.im_per_s, f.amplitude_rad, f.rms_residual_rad, f.ok ? 1.0 : 0.0});
    for (std::size_t k = 0; k < w.t_s.size(); k += 10)
      samples.AddRow({static_cast<double>(v), w.t_s[k], w.theta_rad[k],
                      f.ok ? DecayCurve(f, w.t_s[k] - w.t_s.front()) : kNaN});
    nlohmann::json d = {{"level", v},
                        {"current_a", ci},
                        {"ok", f.ok},
                        {"theta_eq_rad", f.theta_eq_rad},
                        {"re_per_s", f.re_per_s},
                        {"im_per_s", f.im_per_s},
                        {"frequency_hz", f.im_per_s / kTwoPi},
                        {"amplitude_rad", f.amplitude_rad}};
    if (!f.ok) d["message"] = f.message;
    per_decay.push_back(d);
    if (f.ok) measured.push_back({ci, f.theta_eq_rad, f.re_per_s, f.im_per_s}), ++ok;
  }
  // Each decay against each model's stable equilibrium nearest it (current, then angle).
  nlohmann::json per_model = nlohmann::json::array();
  for (const ModelSweep& m : models) per_model.push_back(DecayModelJson(m, measured));
  out.top_level["agreement"] = {{"models", per_model}, {"method", std::string(kDecayMethod)}};
  out.summary = {{"parameter", a.parameter},
                 {"held_current_a", held},
                 {"from_a", a.from_a},
                 {"to_a", a.to_a},
                 {"levels", a.levels},
                 {"taps", visits.size()},
                 {"fitted", ok},
                 {"tap_a", a.tap_a},
                 {"tap_s", a.tap_s},
                 {"decay_s", a.decay_s},
                 {"decays", per_decay},
                 {"agreement", per_model}};
  AddProtocolSource(a.source, &logged, &out);
  out.tables.push_back(std::move(decays));
  out.tables.push_back(std::move(samples));
  out.tables.push_back(std::move(model_eq));
  return out;
}

}  // namespace magpend
