#include "cli/runner.hpp"

#include <unistd.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <limits>
#include <type_traits>

#include "analysis/agreement.hpp"
#include "analysis/claims.hpp"
#include "analysis/equilibria.hpp"
#include "analysis/potential.hpp"
#include "cli/analysis_output.hpp"
#include "fits/sigma_fit.hpp"
#include "fits/trajectory_fit.hpp"
#include "io/atomic_file.hpp"
#include "io/csv.hpp"
#include "renderers/figures/figures.hpp"
#include "renderers/plot/renderer.hpp"
#include "solve/integrator.hpp"
#include "version.hpp"

namespace magpend {
namespace {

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

Table EquilibriaTable(const std::string& sweep_column) {
  Table t{"equilibria", {}, {}};
  if (!sweep_column.empty()) t.columns.push_back(sweep_column);
  for (const char* c : {"index", "theta_rad", "stable", "degenerate", "eig1_re_per_s",
                        "eig1_im_per_s", "eig2_re_per_s", "eig2_im_per_s"})
    t.columns.push_back(c);
  return t;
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

AnalysisOutput Run(const EquilibriaAnalysis& a, const Pendulum& p, const ExperimentSpec& s) {
  AnalysisOutput out;
  const Currents c = s.drive.constant;
  const EquilibriaResult r = FindEquilibria(p, c, a.options);
  out.ok = r.ok;
  out.message = r.message;
  out.summary = EquilibriaToJson(r);
  out.summary["options"] = OptionsJson(a.options);
  out.summary["count"] = r.equilibria.size();
  out.summary["stable_count"] = r.StableCount();
  Table t = EquilibriaTable("");
  AddEquilibriaRows(r, nullptr, &t);
  out.tables.push_back(std::move(t));
  return out;
}

AnalysisOutput Run(const EquilibriumSweepAnalysis& a, const Pendulum& p, const ExperimentSpec& s) {
  AnalysisOutput out;
  const bool sweep_i1 = a.parameter == "current_1_a";
  const std::string column = sweep_i1 ? "i1_a" : "i2_a";
  Table eq_table = EquilibriaTable(column);
  Table approx{"approximate_roots", {column}, {}};
  for (const char* l : ApproximateRoots::kLabels)
    approx.columns.push_back(std::string("theta_") + l + "_rad");
  for (const char* l : ApproximateRoots::kLabels)
    approx.columns.push_back(std::string("expected_") + l);
  for (const char* l : ApproximateRoots::kLabels)
    approx.columns.push_back(std::string("deviation_") + l + "_rad");
  const bool approx_applies = s.model == ModelKind::kCharges;

  RootComparison cmp;
  double deviation_sum = 0.0;
  std::vector<Claim> per_point_claims;
  std::vector<double> swept;
  nlohmann::json segments = nlohmann::json::array();
  int seg_count = -1, seg_stable = -1;
  for (int k = 0; k < a.count; ++k) {
    const double v = a.from_a + (a.to_a - a.from_a) * k / (a.count - 1);
    Currents c = s.drive.constant;
    (sweep_i1 ? c.i1_a : c.i2_a) = v;
    const EquilibriaResult r = FindEquilibria(p, c, a.options);
    if (!r.ok) {
      out.ok = false;
      out.message = r.message;
      return out;
    }
    AddEquilibriaRows(r, &v, &eq_table);
    const int n = static_cast<int>(r.equilibria.size()), st = r.StableCount();
    if (n != seg_count || st != seg_stable) {
      segments.push_back({{"from_a", v}, {"to_a", v}, {"equilibria", n}, {"stable", st}});
      seg_count = n, seg_stable = st;
    } else {
      segments.back()["to_a"] = v;
    }
    per_point_claims.push_back(EquilibriumCountClaim(r, c, std::nullopt));
    swept.push_back(v);
    if (!approx_applies) continue;
    const ApproximateRoots ar = ComputeApproximateRoots(p.parameters(), c);
    std::vector<double> row = {v};
    for (double th : ar.theta_rad) row.push_back(th);
    int expected_count = 0;
    for (bool e : ar.expected) row.push_back(e ? 1.0 : 0.0), expected_count += e;
    ++cmp.points;
    std::array<double, 5> dev;
    dev.fill(kNaN);
    if (expected_count == n) {
      ++cmp.count_matches;
      for (const Equilibrium& e : r.equilibria) {
        const auto it =
            std::find(ApproximateRoots::kLabels.begin(), ApproximateRoots::kLabels.end(), e.label);
        if (it == ApproximateRoots::kLabels.end()) continue;
        const std::size_t j = static_cast<std::size_t>(it - ApproximateRoots::kLabels.begin());
        if (std::isnan(ar.theta_rad[j])) {
          ++cmp.missing_approximations;
          continue;
        }
        dev[j] = std::abs(e.theta_rad - ar.theta_rad[j]);
        ++cmp.compared_roots;
        deviation_sum += dev[j];
        cmp.max_deviation_rad = std::max(cmp.max_deviation_rad, dev[j]);
        cmp.per_label[e.label] = std::max(cmp.per_label.value(e.label, 0.0), dev[j]);
      }
    }
    for (double d : dev) row.push_back(d);
    approx.AddRow(std::move(row));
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
    out.summary["approximate_roots"] = "not applicable: EQUAT11-13 are written for model 1";
  }
  return out;
}

AnalysisOutput Run(const PotentialAnalysis& a, const Pendulum& p, const ExperimentSpec& s) {
  AnalysisOutput out;
  const Currents c = s.drive.constant;
  const PotentialResult r = ComputePotential(p, c, a.options);
  out.ok = r.ok;
  out.message = r.message;
  if (!r.ok) return out;
  Table pot{"potential", {"theta_rad", "potential_j"}, {}};
  for (std::size_t k = 0; k < r.theta_rad.size(); ++k)
    pot.AddRow({r.theta_rad[k], r.potential_j[k]});
  Table ext{"extrema", {"theta_rad", "potential_j", "minimum"}, {}};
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

AnalysisOutput Run(const TrajectoryAnalysis& a, const Pendulum& p, const ExperimentSpec& s) {
  AnalysisOutput out;
  TrajectoryRequest req;
  req.y0 = {a.initial_state[0], a.initial_state[1]};
  req.t_end = a.duration_s;
  const long n = static_cast<long>(std::floor(a.duration_s * a.sample_rate_hz + 1e-9));
  for (long k = 1; k <= n; ++k)
    req.output_times.push_back(static_cast<double>(k) / a.sample_rate_hz);
  if (req.output_times.empty() || req.output_times.back() < a.duration_s)
    req.output_times.push_back(a.duration_s);
  // Local maxima of θ: θ̇ crosses zero downwards.
  req.events.push_back({[](double, const double* y) { return y[1]; }, -1, false});
  const TrajectoryResult tr = Integrate(p, req, s.solver);
  out.ok = tr.ok();
  out.message = tr.message;
  const bool constant = p.drive().IsConstant();
  Table traj{
      "trajectory", {"t_s", "theta_rad", "velocity_rad_per_s", "i1_a", "i2_a", "energy_j"}, {}};
  auto row = [&](double t, const std::vector<double>& y) {
    const Currents c = p.drive().At(t);
    traj.AddRow({t, y[0], y[1], c.i1_a, c.i2_a, constant ? p.Energy(y[0], y[1], c) : kNaN});
  };
  row(0.0, req.y0);
  for (std::size_t k = 0; k < tr.times.size(); ++k) row(tr.times[k], tr.states[k]);
  Table maxima{"maxima", {"t_s", "theta_rad"}, {}};
  for (const EventHit& e : tr.events) maxima.AddRow({e.t, e.y.empty() ? kNaN : e.y[0]});
  double max_abs = 0.0;
  for (const auto& y : tr.states) max_abs = std::max(max_abs, std::abs(y[0]));
  out.summary = {{"samples", traj.rows.size()},
                 {"maxima", maxima.rows.size()},
                 {"max_abs_theta_rad", max_abs},
                 {"t_final_s", tr.t_final},
                 {"solver_stats",
                  {{"steps", tr.stats.steps},
                   {"rhs_evaluations", tr.stats.rhs_evaluations},
                   {"failed_steps", tr.stats.failed_steps}}}};
  if (constant && !tr.states.empty()) {
    const Currents c = p.drive().At(0.0);
    const double e0 = p.Energy(req.y0[0], req.y0[1], c);
    out.summary["energy_initial_j"] = e0;
    out.summary["energy_final_j"] = p.Energy(tr.y_final[0], tr.y_final[1], c);
  }
  out.tables.push_back(std::move(traj));
  out.tables.push_back(std::move(maxima));
  return out;
}

AnalysisOutput Run(const ForcedResponseAnalysis& a, const Pendulum& p, const ExperimentSpec& s) {
  return RunForcedResponse(a, p, s);
}

AnalysisOutput Run(const BifurcationAnalysis& a, const Pendulum& p, const ExperimentSpec& s) {
  return RunBifurcation(a, p, s);
}

AnalysisOutput Run(const HarmonicBalanceAnalysis& a, const Pendulum& p, const ExperimentSpec& s) {
  return RunHarmonicBalance(a, p, s);
}

AnalysisOutput Run(const PeriodMapAnalysis& a, const Pendulum& p, const ExperimentSpec& s) {
  return RunPeriodMap(a, p, s);
}

AnalysisOutput Run(const BasinsAnalysis& a, const Pendulum& p, const ExperimentSpec& s) {
  return RunBasins(a, p, s);
}

AnalysisOutput Run(const RigAnalysis& a, const Pendulum& p, const ExperimentSpec& s) {
  return RunRig(a, p, s);
}

// The pose's geometry (the magnetic-charge model's: magnet at ℓ, coil faces at ℓ + r on ±α) and
// each coil's torque there; the figure draws the same pose (renderers/scene/rig_scene).
AnalysisOutput Run(const RigViewAnalysis& a, const Pendulum& p, const ExperimentSpec&) {
  AnalysisOutput out;
  const PendulumParameters& q = p.parameters();
  const Currents c = p.drive().At(0.0);
  auto point = [](double radius, double angle) {
    return std::array<double, 3>{radius * std::sin(angle), 0.0, -radius * std::cos(angle)};
  };
  const std::array<double, 3> magnet = point(q.ell_m, a.theta_rad);
  const std::array<double, 3> faces[2] = {point(q.ell_m + q.r_m, q.alpha_rad),
                                          point(q.ell_m + q.r_m, -q.alpha_rad)};
  Table geometry{"geometry", {"point", "x_m", "y_m", "z_m"}, {}};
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

// The spec's parameters with its fit sources applied: each fit.json's values over the preset, in
// order, then the spec's own keys again (they win). *sources lists what was read.
bool ApplyFitSources(const ExperimentSpec& spec, const std::filesystem::path& out_root,
                     ExperimentSpec* resolved, nlohmann::json* sources, std::string* why) {
  *resolved = spec;
  *sources = nlohmann::json::array();
  if (spec.parameters_from_fit.empty()) return true;
  PendulumParameters p = spec.parameters;
  bool sigma_given = false;
  for (const auto& id : spec.parameters_from_fit) {
    const std::filesystem::path file = out_root / id / "fit.json";
    std::error_code ec;
    if (!std::filesystem::exists(file, ec)) {
      *why = "parameters.from_fit: fit '" + id + "' has not run (no " + file.string() + ")";
      return false;
    }
    try {
      const nlohmann::json fit = nlohmann::json::parse(ReadFile(file));
      if (!fit.value("ok", false)) {
        *why = "parameters.from_fit: fit '" + id + "' failed: " + fit.value("message", "");
        return false;
      }
      p = ParametersFromFitJson(fit, p);
      sigma_given = sigma_given || fit["parameter_values"].contains("sigma_nm_per_a");
      sources->push_back({{"fit", id},
                          {"file", file.string()},
                          {"model", fit.value("model", "")},
                          {"values", fit["parameter_values"]}});
    } catch (const std::exception& e) {
      *why = "parameters.from_fit: " + file.string() + ": " + e.what();
      return false;
    }
  }
  // The spec's own keys win over the fits'.
  for (const std::string& key : spec.parameter_keys_set) {
    if (key == "epsilon") {
      p.epsilon_override = spec.parameters.epsilon_override;
      continue;
    }
    for (const ParameterField& f : ParameterFields())
      if (key == f.key) p.*(f.member) = spec.parameters.*(f.member);
  }
  resolved->parameters = p;
  if (sigma_given && resolved->sigma_from_fit && p.HasSigma()) resolved->sigma_from_fit = false;
  return true;
}

std::string Hostname() {
  char buf[256] = {0};
  if (::gethostname(buf, sizeof buf - 1) != 0) return "unknown";
  return buf;
}

// Draws the figure of an experiment whose data files are written; a rendering failure fails the
// run.
template <class Output>
void RenderInto(const std::filesystem::path& dir, const RenderSpec& render, nlohmann::json* j,
                Output* out) {
  try {
    for (const std::string& f : figures::RenderExperiment(dir, *j, render))
      (*j)["figures"].push_back(f);
  } catch (const std::exception& e) {  // PlotError, FileError, invalid_argument
    out->ok = false;
    out->message = std::string("rendering the figure failed: ") + e.what();
  }
}

void AddProvenance(const ExperimentSpec& spec, std::chrono::steady_clock::time_point start,
                   nlohmann::json* j) {
  nlohmann::json prov = Provenance();
  prov["spec_file"] = spec.source_file.string();
  prov["spec_text"] = spec.source_text;
  prov["run_time_s"] =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  if (spec.render.enabled &&
      std::any_of(spec.render.figures.begin(), spec.render.figures.end(), figures::IsSceneFigure)) {
    try {
      prov["opengl"] = figures::SceneRenderer();
    } catch (const std::exception& e) {
      prov["opengl"] = std::string("unavailable: ") + e.what();
    }
  }
  (*j)["provenance"] = prov;
}

// A forced-response or rig experiment's responses, read back from its folder for comparison.
ResponseSet LoadResponses(const std::filesystem::path& dir) {
  const nlohmann::json result = nlohmann::json::parse(ReadFile(dir / "result.json"));
  if (result.value("status", "") != "ok")
    throw std::runtime_error("'" + dir.filename().string() +
                             "' failed: " + result.value("message", ""));
  const std::string kind = result["analysis"].value("kind", "");
  if (kind != "forced_response" && kind != "rig" && kind != "logs")
    throw std::runtime_error("'" + dir.filename().string() +
                             "' is neither a forced response nor a rig experiment");
  ResponseSet set;
  set.id = dir.filename().string();
  set.model = kind == "forced_response" ? result.value("model", "") : "experiment";
  set.paper_parameters = !result.contains("parameter_sources");
  set.distinct_attractors = result["analysis"]["summary"].value("distinct_attractors", 0);
  const Table resp = ReadCsv(dir / "data/responses.csv");
  const Table peaks = ReadCsv(dir / "data/peaks.csv");
  const Table spec = ReadCsv(dir / "data/spectrum.csv");
  const Table port = ReadCsv(dir / "data/portrait.csv");
  for (const auto& row : resp.rows) {  // ic, θ0, θ̇0, code, amplitude, λ, attractor
    ResponseSet::Response r;
    const double ic = row[0];
    r.period_code = static_cast<int>(row[3]);
    r.amplitude_rad = row[4];
    r.attractor = static_cast<int>(row[6]);
    double best = -1;
    for (const auto& p : peaks.rows)  // ic, f, amplitude, num, den
      if (p[0] == ic && p[2] > best) best = p[2], r.dominant_hz = p[1];
    std::vector<double> bins;
    for (const auto& b : spec.rows)
      if (b[0] == ic && bins.size() < 2) bins.push_back(b[1]);
    r.resolution_hz = bins.size() == 2 ? bins[1] - bins[0] : 0.0;
    for (const auto& q : port.rows)
      if (q[0] == ic) r.portrait.push_back({q[2], q[3]});
    set.responses.push_back(std::move(r));
  }
  return set;
}

// A composite figure: panels drawn from other experiments' folders, which must be complete.
RunOutcome RunComposite(const ExperimentSpec& spec, const std::filesystem::path& out_root,
                        std::chrono::steady_clock::time_point start, RunOutcome o) {
  nlohmann::json& j = o.result;
  j["id"] = spec.id;
  j["profile"] = spec.profile;
  j["kind"] = "composite";
  j["title"] = spec.title;
  j["paper_figure"] = spec.paper_figure;
  j["caption"] = spec.caption;
  j["note"] = spec.note;
  j["panels"] = spec.composite->panels;
  j["columns"] = spec.composite->columns;
  j["render"] = figures::RenderToJson(spec.render);
  j["figures"] = nlohmann::json::array();
  j["tables"] = nlohmann::json::array();
  j["claims"] = nlohmann::json::array();
  o.ok = true;
  std::vector<std::filesystem::path> dirs;
  std::vector<std::string> kinds;
  for (const std::string& panel : spec.composite->panels) {
    const std::size_t colon = panel.find(':');
    const std::string id = panel.substr(0, colon);
    kinds.push_back(colon == std::string::npos ? "" : panel.substr(colon + 1));
    const auto dir = out_root / id;
    if (!std::filesystem::exists(dir / "result.json")) {
      o.ok = false;
      o.message =
          "panel '" + id + "' has no result in " + out_root.string() + "; run its spec first";
      break;
    }
    const nlohmann::json panel_result = nlohmann::json::parse(ReadFile(dir / "result.json"));
    if (panel_result.value("status", "") != "ok") {
      o.ok = false;
      o.message = "panel '" + id + "' failed: " + panel_result.value("message", "");
      break;
    }
    dirs.push_back(dir);
  }
  if (o.ok && spec.composite->no_oscillation_grows_with_alpha.size() == 2) {
    // Claim 5's second half compares two in-phase maps' summaries (no physics re-run).
    std::vector<nlohmann::json> summaries;
    for (const std::string& id : spec.composite->no_oscillation_grows_with_alpha) {
      const auto file = out_root / id / "result.json";
      if (!std::filesystem::exists(file)) {
        o.ok = false;
        o.message = "claim 5 needs '" + id + "', which has no result; run its spec first";
        break;
      }
      summaries.push_back(nlohmann::json::parse(ReadFile(file))["analysis"]["summary"]);
    }
    if (o.ok) {
      Claim c = NoOscillationGrowsClaim(summaries[0], summaries[1]);
      c.evidence["maps"] = spec.composite->no_oscillation_grows_with_alpha;
      j["claims"].push_back(c.ToJson());
    }
  }
  if (o.ok && !spec.composite->agreement_experiment.empty()) {
    // Figs 17–21: each model against the experiment, and claim 12.
    try {
      const ResponseSet exp = LoadResponses(out_root / spec.composite->agreement_experiment);
      std::vector<ResponseSet> models;
      for (const auto& id : spec.composite->agreement_models)
        models.push_back(LoadResponses(out_root / id));
      const AgreementResult a = CompareWithExperiment(exp, models);
      j["agreement"] = {{"experiment", spec.composite->agreement_experiment},
                        {"models", a.per_model},
                        {"method",
                         "per initial state: period codes, dominant spectral frequency (within 1.5 "
                         "bins), amplitude, portrait distance = symmetric mean nearest-neighbour "
                         "distance in (theta, theta-dot / 10 s^-1), rad"}};
      Table t{"agreement",
              {"model_index", "ic", "code_experiment", "code_model", "dominant_hz_experiment",
               "dominant_hz_model", "amplitude_experiment_rad", "amplitude_model_rad",
               "portrait_distance_rad"},
              {}};
      for (std::size_t m = 0; m < a.per_model.size(); ++m)
        for (const auto& r : a.per_model[m]["per_initial_state"])
          t.AddRow({static_cast<double>(m), r["initial_state"].get<double>(),
                    r["period_code"]["experiment"].get<double>(),
                    r["period_code"]["model"].get<double>(),
                    r["dominant_hz"]["experiment"].get<double>(),
                    r["dominant_hz"]["model"].get<double>(),
                    r["amplitude_rad"]["experiment"].get<double>(),
                    r["amplitude_rad"]["model"].get<double>(),
                    r["portrait_distance_rad"].get<double>()});
      WriteCsv(t, o.directory / "data/agreement.csv");
      j["tables"].push_back({{"name", t.name},
                             {"file", "data/agreement.csv"},
                             {"columns", t.columns},
                             {"rows", t.rows.size()}});
      j["claims"].push_back(a.claim.ToJson());
    } catch (const std::exception& e) {
      o.ok = false;
      o.message = std::string("experiment agreement: ") + e.what();
    }
  }
  if (o.ok && spec.render.enabled) {
    try {
      for (const std::string& f : figures::RenderComposite(dirs, kinds, spec.composite->columns,
                                                           spec.render, o.directory, spec.id))
        j["figures"].push_back(f);
    } catch (const std::exception& e) {
      o.ok = false;
      o.message = std::string("rendering the composite failed: ") + e.what();
    }
  }
  j["status"] = o.ok ? "ok" : "failed";
  j["message"] = o.message;
  AddProvenance(spec, start, &j);
  WriteFileAtomically(o.directory / "result.json", j.dump(2) + "\n");
  return o;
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

nlohmann::json Provenance() {
  return {{"magpend_version", kVersion},
          {"git_revision", kGitRevision},
          {"sundials_version", SundialsVersion()},
          {"ceres_version", CeresVersion()},
          {"eigen_version", std::to_string(EIGEN_WORLD_VERSION) + "." +
                                std::to_string(EIGEN_MAJOR_VERSION) + "." +
                                std::to_string(EIGEN_MINOR_VERSION)},
          {"cairo_pango", plot::LibraryVersions()},
          {"compiler", __VERSION__},
          {"host", Hostname()}};
}

bool ResolveSigma(const ExperimentSpec& spec, PendulumParameters* params, nlohmann::json* stage,
                  std::string* why) {
  *params = spec.parameters;
  const bool needed = ModelNeedsSigma(spec.model);
  if (!needed || !spec.sigma_from_fit) return true;
  const SigmaFitResult fit = FitSigmaToModel2(spec.parameters, SigmaFitOptions{});
  *stage = fit.ToJson();
  if (!fit.ok) {
    *why = "sigma fit failed: " + fit.message;
    return false;
  }
  params->sigma_nm_per_a = fit.sigma_nm_per_a;
  return true;
}

RunOutcome RunExperiment(const ExperimentSpec& spec, const std::filesystem::path& out_root) {
  const auto start = std::chrono::steady_clock::now();
  RunOutcome o;
  o.directory = out_root / spec.id;
  std::error_code ec;
  std::filesystem::remove(o.directory / "result.json", ec);

  nlohmann::json& j = o.result;
  j["schema"] = "magpend-result/1";
  if (spec.composite) return RunComposite(spec, out_root, start, std::move(o));
  j["id"] = spec.id;
  j["profile"] = spec.profile;
  j["title"] = spec.title;
  j["paper_figure"] = spec.paper_figure;
  j["caption"] = spec.caption;
  j["note"] = spec.note;
  j["model"] = ModelName(spec.model);
  j["drive"] = spec.drive.Make()->Describe();
  j["stages"] = nlohmann::json::array();
  j["claims"] = nlohmann::json::array();
  j["tables"] = nlohmann::json::array();

  PendulumParameters params;
  nlohmann::json stage, sources;
  std::string why;
  AnalysisOutput out;
  ExperimentSpec resolved;
  if (!ApplyFitSources(spec, out_root, &resolved, &sources, &why) ||
      !ResolveSigma(resolved, &params, &stage, &why)) {
    out.ok = false;
    out.message = why;
  }
  if (!stage.is_null()) j["stages"].push_back(stage);
  if (!sources.empty()) j["parameter_sources"] = sources;
  j["parameters"] = ParametersToJson(params);
  if (out.ok) {
    try {
      const Pendulum pendulum(spec.model, params, spec.drive.Make());
      out = std::visit(
          [&](const auto& a) {
            if constexpr (std::is_same_v<std::decay_t<decltype(a)>, FitAnalysis>)
              return RunFit(a, params, spec, out_root);
            else if constexpr (std::is_same_v<std::decay_t<decltype(a)>, LogsAnalysis>)
              return RunLogs(a, spec, out_root);
            else
              return Run(a, pendulum, spec);
          },
          spec.analysis);
    } catch (const std::invalid_argument& e) {
      out.ok = false;
      out.message = e.what();
    }
  }
  j["analysis"] = {{"kind", AnalysisKindName(spec.analysis)}, {"summary", out.summary}};
  if (spec.analysis.index() == 3)
    j["solver"] = {{"method", MethodName(spec.solver.method)},
                   {"rtol", spec.solver.rtol},
                   {"atol", spec.solver.atol},
                   {"max_steps", spec.solver.max_steps}};
  j["claims"] = out.claims;
  for (const Table& t : out.tables) {
    if (std::find(spec.tables.begin(), spec.tables.end(), t.name) == spec.tables.end()) continue;
    const std::string rel = "data/" + t.name + ".csv";
    WriteCsv(t, o.directory / rel);
    j["tables"].push_back(
        {{"name", t.name}, {"file", rel}, {"columns", t.columns}, {"rows", t.rows.size()}});
  }
  if (!out.files.empty()) j["files"] = nlohmann::json::array();
  for (const auto& [rel, content] : out.files) {
    WriteFileAtomically(o.directory / rel, content);
    j["files"].push_back(rel);
  }
  j["render"] = figures::RenderToJson(spec.render);
  j["figures"] = nlohmann::json::array();
  if (out.ok && spec.render.enabled) RenderInto(o.directory, spec.render, &j, &out);
  o.ok = out.ok;
  o.message = out.message;
  j["status"] = out.ok ? "ok" : "failed";
  j["message"] = out.message;
  AddProvenance(spec, start, &j);
  WriteFileAtomically(o.directory / "result.json", j.dump(2) + "\n");
  return o;
}

}  // namespace magpend
