#include "pipeline/kinds/quasi_static.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <numbers>

#include "core/analysis/claims.hpp"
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
  std::vector<double> current_a, theta_rad, stable, re1, im1, re2, im2;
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
    if (r["analysis"]["summary"].value("parameter", "") != parameter)
      return "model experiment '" + id + "' sweeps another current than " + parameter;
    if (std::abs(r["drive"].value(held_key, kNaN) - held) > 1e-9)
      return "model experiment '" + id + "' holds " + held_key + " at another value";
    ModelSweep m;
    m.id = id;
    m.label = "model " + r.value("model", std::string("?"));
    if (r.contains("parameter_sources")) m.label += ", fitted";
    Table t;
    if (std::string why = ReadComparedTable(ctx, id, r, "equilibria", &t); !why.empty()) return why;
    m.current_a = Column(t, t.columns.front());
    m.theta_rad = Column(t, "theta_rad");
    m.stable = Column(t, "stable");
    m.re1 = Column(t, "eig1_re_per_s");
    m.im1 = Column(t, "eig1_im_per_s");
    m.re2 = Column(t, "eig2_re_per_s");
    m.im2 = Column(t, "eig2_im_per_s");
    std::map<double, std::vector<double>> by_current;
    for (std::size_t k = 0; k < m.current_a.size(); ++k) {
      auto& v = by_current[m.current_a[k]];
      if (m.stable[k] > 0.5) v.push_back(m.theta_rad[k]);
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
    const ModelSweep& s = models[m];
    for (std::size_t k = 0; k < s.current_a.size(); ++k)
      t->AddRow({static_cast<double>(m), s.current_a[k], s.theta_rad[k], s.stable[k], s.re1[k],
                 s.im1[k], s.re2[k], s.im2[k]});
  }
}

nlohmann::json FoldJson(const RampFold& f) {
  return {{"direction", f.direction > 0 ? "rising" : "falling"},
          {"current_a", f.current_a},
          {"theta_before_rad", f.theta_before_rad},
          {"theta_after_rad", f.theta_after_rad}};
}

// The angle of the settled windows of one direction nearest `current_a` (within tol), else NaN.
double ReadingAt(const RampReading& r, int direction, double current_a, double tol) {
  double best = kNaN, dist = tol;
  for (const RampPoint& p : r.points)
    if (p.settled && p.direction == direction && std::abs(p.current_a - current_a) <= dist)
      dist = std::abs(p.current_a - current_a), best = p.theta_rad;
  return best;
}

// The claim (1, 2 or 3) that the signs of the two currents select (claims.cpp's rule).
int ClaimOfSigns(double i1_a, double i2_a) {
  const bool p1 = i1_a > 0, p2 = i2_a > 0;
  if (!p1 && !p2) return 1;
  return p1 != p2 ? 2 : 3;
}

}  // namespace

// --- equilibrium_ramp ----------------------------------------------------------------------------

EquilibriumRampAnalysis EquilibriumRampAnalysis::Read(MapReader& m, const ExperimentSpec& s) {
  EquilibriumRampAnalysis a;
  if (auto p = m.TakeChoice("parameter", {"current_1_a", "current_2_a"})) a.parameter = *p;
  a.from_a = m.RequireNumber("from_a", Range{-2.8, 2.8}).value_or(a.from_a);
  a.to_a = m.RequireNumber("to_a", Range{-2.8, 2.8}).value_or(a.to_a);
  if (a.from_a == a.to_a) m.Error("to_a", "the ramp's ends must differ");
  a.ramp_s = m.TakeNumber("ramp_s", a.ramp_s, Range{0, 3600, true});
  a.hold_s = m.TakeNumber("hold_s", a.hold_s, Range{0, 600});
  a.reading.window_s = m.TakeNumber("window_s", a.reading.window_s, Range{0, 60, true});
  a.reading.jump_rad = m.TakeNumber("jump_rad", a.reading.jump_rad, Range{0, 6.3, true});
  a.reading.settle_s = m.TakeNumber("settle_s", a.reading.settle_s, Range{0, 600});
  a.reading.skip_s = a.hold_s;
  ReadProtocolSource(m, s, &a.source);
  return a;
}

void EquilibriumRampAnalysis::Quick() {
  ramp_s = std::min(ramp_s, 20.0);
  hold_s = std::min(hold_s, 3.0);
  reading.skip_s = hold_s;
}

std::vector<TableSchema> EquilibriumRampAnalysis::Tables(const EquilibriumRampAnalysis&) {
  return {tables::kRamp, tables::kRampFolds, tables::kModelEquilibria, tables::kModelPaths,
          tables::kModelFolds};
}

Cost EquilibriumRampAnalysis::Estimate(const ExperimentSpec&) const {
  const double samples = (hold_s + 2 * ramp_s) * RigBuild{}.sample_rate_hz;
  return {.steps = source.rig ? 4.0 * samples : 0.0,
          .bytes = samples * (32.0 + 80.0),
          .what = Cost::Num(samples) + " encoder samples"};
}

AnalysisOutput EquilibriumRampAnalysis::Run(const RunContext& ctx) const {
  const auto& a = *this;
  const ExperimentSpec& s = ctx.spec;
  const bool coil_1 = a.parameter == "current_1_a";
  const std::size_t swept = coil_1 ? 0 : 1, other = 1 - swept;
  const double held = coil_1 ? s.drive.constant.i2_a : s.drive.constant.i1_a;
  RigRun run;
  {
    run.drive = "profile";
    run.duration_s = a.hold_s + 2 * a.ramp_s;
    for (const auto& [t, i] :
         {std::pair{0.0, a.from_a}, std::pair{a.hold_s, a.from_a},
          std::pair{a.hold_s + a.ramp_s, a.to_a}, std::pair{a.hold_s + 2 * a.ramp_s, a.from_a}}) {
      if (!run.profile_t_s.empty() && t <= run.profile_t_s.back()) continue;  // hold_s = 0
      std::array<double, 2> knot{};
      knot[swept] = i;
      knot[other] = held;
      run.profile_t_s.push_back(t);
      run.profile_a.push_back(knot);
    }
  }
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
  double lo = 1e300, hi = -1e300;
  for (const RampPoint& p : reading.points) {
    ramp.AddRow(
        {p.t_s, p.current_a, p.theta_rad, static_cast<double>(p.direction), p.settled ? 1.0 : 0.0});
    if (p.settled) lo = std::min(lo, p.current_a), hi = std::max(hi, p.current_a);
  }
  nlohmann::json exp_folds = nlohmann::json::array();
  for (const RampFold& f : reading.folds) {
    folds.AddRow({static_cast<double>(f.direction), f.current_a, f.theta_before_rad,
                  f.theta_after_rad, f.t_s});
    exp_folds.push_back(FoldJson(f));
  }
  AddModelEquilibria(models, &model_eq);

  // Coexisting states: the grid of currents where both directions have a settled reading.
  const double tol = 0.05;  // A: about two windows of the full profile's ramp
  const int first_dir = a.to_a > a.from_a ? 1 : -1;
  std::vector<double> grid;
  for (double c = std::ceil(lo / tol) * tol; c <= hi + 1e-12; c += tol) grid.push_back(c);
  auto claim_of = [&](double c) { return coil_1 ? ClaimOfSigns(c, held) : ClaimOfSigns(held, c); };
  std::map<int, std::array<int, 2>> exp_share;  // claim → {compared, coexisting}
  for (double c : grid) {
    const double up = ReadingAt(reading, 1, c, tol), down = ReadingAt(reading, -1, c, tol);
    if (std::isnan(up) || std::isnan(down)) continue;
    auto& e = exp_share[claim_of(c)];
    ++e[0];
    if (std::abs(up - down) > a.reading.jump_rad) ++e[1];
  }

  nlohmann::json per_model = nlohmann::json::array();
  const RampPoint* start = nullptr;
  for (const RampPoint& p : reading.points)
    if (p.settled) {
      start = &p;
      break;
    }
  for (std::size_t m = 0; m < models.size(); ++m) {
    BranchSet b = models[m].branches;
    // The ramp's range only: a model does not jump at a current the ramp never reaches.
    BranchSet in;
    for (std::size_t k = 0; k < b.current_a.size(); ++k)
      if (b.current_a[k] >= std::min(a.from_a, a.to_a) - 1e-9 &&
          b.current_a[k] <= std::max(a.from_a, a.to_a) + 1e-9) {
        in.current_a.push_back(b.current_a[k]);
        in.stable_theta_rad.push_back(b.stable_theta_rad[k]);
      }
    const QuasiStaticPath p1 =
        FollowStableBranch(in, start ? start->theta_rad : 0.0, first_dir, a.reading.jump_rad);
    const QuasiStaticPath p2 = FollowStableBranch(
        in, p1.theta_rad.empty() ? 0.0 : p1.theta_rad.back(), -first_dir, a.reading.jump_rad);
    nlohmann::json mf = nlohmann::json::array();
    for (const QuasiStaticPath* p : {&p1, &p2}) {
      const double dir = p == &p1 ? first_dir : -first_dir;
      for (std::size_t k = 0; k < p->current_a.size(); ++k)
        paths.AddRow({static_cast<double>(m), dir, p->current_a[k], p->theta_rad[k]});
      for (const RampFold& f : p->folds) {
        model_folds.AddRow({static_cast<double>(m), static_cast<double>(f.direction), f.current_a,
                            f.theta_before_rad, f.theta_after_rad});
        mf.push_back(FoldJson(f));
      }
    }
    auto path_of = [&](int dir) -> const QuasiStaticPath& { return dir == first_dir ? p1 : p2; };
    // RMS angle difference over the settled windows.
    double ss = 0.0, worst = 0.0;
    int n = 0;
    for (const RampPoint& p : reading.points) {
      if (!p.settled) continue;
      const double th = PathAngleAt(path_of(p.direction), p.current_a);
      if (std::isnan(th)) continue;
      ss += (p.theta_rad - th) * (p.theta_rad - th);
      worst = std::max(worst, std::abs(p.theta_rad - th));
      ++n;
    }
    // Folds paired by direction, nearest current.
    nlohmann::json pairs = nlohmann::json::array();
    std::vector<bool> used_model(mf.size(), false);
    for (const RampFold& f : reading.folds) {
      int best = -1;
      for (std::size_t k = 0; k < mf.size(); ++k) {
        const bool same = (mf[k]["direction"] == "rising") == (f.direction > 0);
        if (!same || used_model[k]) continue;
        if (best < 0 || std::abs(mf[k]["current_a"].get<double>() - f.current_a) <
                            std::abs(mf[best]["current_a"].get<double>() - f.current_a))
          best = static_cast<int>(k);
      }
      nlohmann::json pr = {{"direction", f.direction > 0 ? "rising" : "falling"},
                           {"experiment_a", f.current_a}};
      if (best >= 0) {
        used_model[static_cast<std::size_t>(best)] = true;
        const double mc = mf[best]["current_a"].get<double>();
        pr["model_a"] = mc;
        pr["difference_a"] = f.current_a - mc;
      } else {
        pr["model_a"] = nullptr;
        pr["difference_a"] = nullptr;
      }
      pairs.push_back(pr);
    }
    nlohmann::json unmatched = nlohmann::json::array();
    for (std::size_t k = 0; k < mf.size(); ++k)
      if (!used_model[k]) unmatched.push_back(mf[k]);
    // Where the model's own paths would show two states (the experiment's grid).
    std::map<int, std::array<int, 2>> share;
    for (double c : grid) {
      const double up = PathAngleAt(path_of(1), c), down = PathAngleAt(path_of(-1), c);
      if (std::isnan(up) || std::isnan(down)) continue;
      auto& e = share[claim_of(c)];
      ++e[0];
      if (std::abs(up - down) > a.reading.jump_rad) ++e[1];
    }
    nlohmann::json shares = nlohmann::json::object();
    for (const auto& [claim, e] : share)
      shares[std::to_string(claim)] = e[0] ? static_cast<double>(e[1]) / e[0] : 0.0;
    per_model.push_back({{"id", models[m].id},
                         {"model", models[m].label},
                         {"rms_theta_rad", n ? std::sqrt(ss / n) : kNaN},
                         {"max_abs_theta_rad", worst},
                         {"compared_windows", n},
                         {"folds", pairs},
                         {"model_folds_unmatched", unmatched},
                         {"two_states_share_by_claim", shares}});
  }
  nlohmann::json exp_shares = nlohmann::json::object();
  for (const auto& [claim, e] : exp_share) {
    exp_shares[std::to_string(claim)] = e[0] ? static_cast<double>(e[1]) / e[0] : 0.0;
    nlohmann::json model_shares = nlohmann::json::object();
    for (const auto& pm : per_model)
      model_shares[pm["id"].get<std::string>()] =
          pm["two_states_share_by_claim"].value(std::to_string(claim), kNaN);
    Claim c = RampCoexistenceClaim(claim, e[0], e[1]);
    c.evidence["held_current_a"] = held;
    c.evidence["swept"] = a.parameter;
    c.evidence["models_two_states_share"] = model_shares;
    out.claims.push_back(c.ToJson());
  }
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
                 {"two_states_share_by_claim", exp_shares},
                 {"agreement", per_model}};
  AddProtocolSource(a.source, &logged, &out);
  for (Table* t : {&ramp, &folds, &model_eq, &paths, &model_folds})
    out.tables.push_back(std::move(*t));
  return out;
}

// --- small_oscillations --------------------------------------------------------------------------

SmallOscillationsAnalysis SmallOscillationsAnalysis::Read(MapReader& m, const ExperimentSpec& s) {
  SmallOscillationsAnalysis a;
  if (auto p = m.TakeChoice("parameter", {"current_1_a", "current_2_a"})) a.parameter = *p;
  a.from_a = m.RequireNumber("from_a", Range{-2.8, 2.8}).value_or(a.from_a);
  a.to_a = m.RequireNumber("to_a", Range{-2.8, 2.8}).value_or(a.to_a);
  if (auto v = m.TakeInteger("levels", 2, 1000)) a.levels = static_cast<int>(*v);
  a.step_s = m.TakeNumber("step_s", a.step_s, Range{0, 600, true});
  a.settle_s = m.TakeNumber("settle_s", a.settle_s, Range{0, 600});
  a.tap_a = m.TakeNumber("tap_a", a.tap_a, Range{-2.8, 2.8});
  a.tap_s = m.TakeNumber("tap_s", a.tap_s, Range{0.011, 10});
  a.decay_s = m.TakeNumber("decay_s", a.decay_s, Range{0, 600, true});
  a.fit_skip_s = m.TakeNumber("fit_skip_s", a.fit_skip_s, Range{0, 600});
  if (!(a.fit_skip_s < a.decay_s)) m.Error("fit_skip_s", "must be below decay_s");
  if (!(a.to_a > a.from_a)) m.Error("to_a", "to_a must exceed from_a");
  ReadProtocolSource(m, s, &a.source);
  return a;
}

void SmallOscillationsAnalysis::Quick() {
  levels = std::min(levels, 5);
  settle_s = std::min(settle_s, 2.0);
  decay_s = std::min(decay_s, 2.0);
}

std::vector<double> SmallOscillationsAnalysis::VisitCurrents() const {
  std::vector<double> v;
  for (int k = 0; k < levels; ++k) v.push_back(from_a + (to_a - from_a) * k / (levels - 1));
  for (int k = levels - 2; k >= 0; --k) v.push_back(v[static_cast<std::size_t>(k)]);
  return v;
}

std::vector<TableSchema> SmallOscillationsAnalysis::Tables(const SmallOscillationsAnalysis&) {
  return {tables::kDecays, tables::kDecaySamples, tables::kModelEquilibria};
}

Cost SmallOscillationsAnalysis::Estimate(const ExperimentSpec&) const {
  const double samples = (2.0 * levels - 1) * VisitLength() * RigBuild{}.sample_rate_hz;
  return {
      .steps = source.rig ? 4.0 * samples : 0.0,
      .bytes = samples * (32.0 + 80.0),
      .what = Cost::Num(2.0 * levels - 1) + " taps, " + Cost::Num(samples) + " encoder samples"};
}

AnalysisOutput SmallOscillationsAnalysis::Run(const RunContext& ctx) const {
  const auto& a = *this;
  const ExperimentSpec& s = ctx.spec;
  const bool coil_1 = a.parameter == "current_1_a";
  const std::size_t swept = coil_1 ? 0 : 1, other = 1 - swept;
  const double held = coil_1 ? s.drive.constant.i2_a : s.drive.constant.i1_a;
  const std::vector<double> visits = a.VisitCurrents();
  const double len = a.VisitLength();
  constexpr double kEdge_s = 0.005;  // the tap's rise and fall
  RigRun run;
  {
    run.drive = "profile";
    run.duration_s = static_cast<double>(visits.size()) * len;
    // The tap: both coils' commands moved by tap_a towards zero (up from zero) for tap_s, so
    // that it moves the pendulum whichever coil it sits at.
    auto knot = [&](double t, double i, double tap = 0.0) {
      std::array<double, 2> k{};
      k[swept] = i + (i > 0 ? -tap : tap);
      k[other] = held + (held > 0 ? -tap : tap);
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
  }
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
  struct Measured {
    double current_a, theta_rad, re, im;
    int direction;
  };
  std::vector<Measured> measured;
  nlohmann::json per_decay = nlohmann::json::array();
  for (std::size_t v = 0; v < visits.size(); ++v) {
    const double from = static_cast<double>(v) * len + a.step_s + a.settle_s + a.tap_s;
    const double begin = from + a.fit_skip_s, end = static_cast<double>(v + 1) * len;
    std::vector<double> wt, wth;
    double sum_i = 0;
    int n_i = 0;
    for (std::size_t k = 0; k < t.size(); ++k) {
      if (t[k] < begin || t[k] >= end) continue;
      wt.push_back(t[k]);
      wth.push_back(theta[k]);
      if (std::isfinite(current[k])) sum_i += current[k], ++n_i;
    }
    const DecayFit f = FitFreeDecay(wt, wth);
    const double ci = n_i ? sum_i / n_i : kNaN;
    const int dir = v < static_cast<std::size_t>(a.levels) ? 1 : -1;
    decays.AddRow({static_cast<double>(v), static_cast<double>(dir), ci, f.theta_eq_rad, f.re_per_s,
                   f.im_per_s, f.amplitude_rad, f.rms_residual_rad, f.ok ? 1.0 : 0.0});
    for (std::size_t k = 0; k < wt.size(); k += 10)
      samples.AddRow(
          {static_cast<double>(v), wt[k], wth[k], f.ok ? DecayCurve(f, wt[k] - wt.front()) : kNaN});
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
    if (f.ok) measured.push_back({ci, f.theta_eq_rad, f.re_per_s, f.im_per_s, dir});
  }
  // Each decay against each model's stable equilibrium nearest it (current, then angle).
  nlohmann::json per_model = nlohmann::json::array();
  for (const ModelSweep& m : models) {
    double ss_re = 0, ss_im = 0, sum_re = 0, worst_f = 0, ss_rel = 0;
    int n = 0;
    nlohmann::json rows = nlohmann::json::array();
    for (const Measured& e : measured) {
      std::size_t best = m.current_a.size();
      double best_c = 1e300, best_th = 1e300;
      for (std::size_t k = 0; k < m.current_a.size(); ++k) {
        if (m.stable[k] < 0.5) continue;
        const double dc = std::abs(m.current_a[k] - e.current_a);
        const double dth = std::abs(m.theta_rad[k] - e.theta_rad);
        if (dc < best_c - 1e-12 || (std::abs(dc - best_c) <= 1e-12 && dth < best_th))
          best = k, best_c = dc, best_th = dth;
      }
      if (best == m.current_a.size()) continue;
      const double im = std::max(std::abs(m.im1[best]), std::abs(m.im2[best]));
      const double re = std::max(m.re1[best], m.re2[best]);
      const double d_re = e.re - re, d_im = e.im - im;
      ss_re += d_re * d_re;
      ss_im += d_im * d_im;
      sum_re += d_re;
      if (im > 0) {
        worst_f = std::max(worst_f, std::abs(d_im) / im);
        ss_rel += (d_im / im) * (d_im / im);
      }
      ++n;
      rows.push_back({{"current_a", e.current_a},
                      {"theta_eq_rad", e.theta_rad},
                      {"model_theta_rad", m.theta_rad[best]},
                      {"re_per_s", {{"experiment", e.re}, {"model", re}}},
                      {"im_per_s", {{"experiment", e.im}, {"model", im}}}});
    }
    per_model.push_back({{"id", m.id},
                         {"model", m.label},
                         {"compared_decays", n},
                         {"rms_re_difference_per_s", n ? std::sqrt(ss_re / n) : kNaN},
                         {"mean_re_difference_per_s", n ? sum_re / n : kNaN},
                         {"rms_im_difference_per_s", n ? std::sqrt(ss_im / n) : kNaN},
                         {"rms_frequency_difference_hz", n ? std::sqrt(ss_im / n) / kTwoPi : kNaN},
                         {"rms_relative_frequency_difference", n ? std::sqrt(ss_rel / n) : kNaN},
                         {"max_relative_frequency_difference", worst_f},
                         {"per_decay", rows}});
  }
  const std::string method =
      "each free decay fitted from fit_skip_s after its tap to theta_eq + exp(sigma t) (a cos "
      "omega t + b sin omega t) (variable projection); against each model's stable equilibrium "
      "at the nearest sweep value nearest theta_eq: Re = the larger real part, Im = |Im|";
  out.top_level["agreement"] = {{"models", per_model}, {"method", method}};
  int ok = 0;
  for (const auto& d : per_decay) ok += d.value("ok", false) ? 1 : 0;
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
