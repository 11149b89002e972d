#include "pipeline/cli/composite.hpp"

#include <algorithm>
#include <string>
#include <vector>

#include "core/analysis/agreement.hpp"
#include "core/analysis/claims.hpp"
#include "core/analysis/period_map.hpp"
#include "core/analysis/summaries/shared.hpp"
#include "core/analysis/summaries/summary_of.hpp"
#include "core/analysis/tables.hpp"
#include "core/io/atomic_file.hpp"
#include "core/io/json_file.hpp"
#include "core/io/table_schema.hpp"
#include "pipeline/kinds/registry.hpp"
#include "renderers/figures/figures.hpp"

namespace magpend {
namespace {

namespace fs = std::filesystem;

nlohmann::json CompositeHeader(const ExperimentSpec& spec) {
  return {{"schema", "magpend-result/1"},
          {"id", spec.id},
          {"profile", spec.profile},
          {"kind", "composite"},
          {"title", spec.title},
          {"paper_figure", spec.paper_figure},
          {"caption", spec.caption},
          {"note", spec.note},
          {"panels", spec.composite->panels},
          {"columns", spec.composite->columns},
          {"render", figures::RenderToJson(spec.render)},
          {"figures", nlohmann::json::array()},
          {"tables", nlohmann::json::array()},
          {"claims", nlohmann::json::array()}};
}

// The panels' folders and figure kinds ("" = the panel's first); "" or why a panel is not ready.
std::string PanelDirs(const CompositeSpec& c, const fs::path& out_root, std::vector<fs::path>* dirs,
                      std::vector<std::string>* kinds, bool* missing) {
  for (const std::string& panel : c.panels) {
    const std::size_t colon = panel.find(':');
    const std::string id = panel.substr(0, colon);
    kinds->push_back(colon == std::string::npos ? "" : panel.substr(colon + 1));
    const auto dir = out_root / id;
    if (!fs::exists(dir / "result.json")) {
      *missing = true;
      return "panel '" + id + "' has no result in " + out_root.string() + "; run its spec first";
    }
    const nlohmann::json panel_result = ReadJsonObject(dir / "result.json");
    if (panel_result.value("status", "") != "ok")
      return "panel '" + id + "' failed: " + panel_result.value("message", "");
    dirs->push_back(dir);
  }
  return "";
}

// Claim 5's second half compares two in-phase maps' summaries; "" or why it cannot.
std::string AddGrowsClaim(const CompositeSpec& c, const fs::path& out_root, nlohmann::json* j,
                          bool* missing) {
  std::vector<NoOscillationView> summaries;
  for (const std::string& id : c.no_oscillation_grows_with_alpha) {
    const auto file = out_root / id / "result.json";
    if (!fs::exists(file)) {
      *missing = true;
      return "claim 5 needs '" + id + "', which has no result; run its spec first";
    }
    summaries.push_back(SummaryOf<NoOscillationView>(ReadJsonObject(file), kView));
  }
  Claim claim = NoOscillationGrowsClaim(summaries[0], summaries[1]);
  claim.evidence["maps"] = c.no_oscillation_grows_with_alpha;
  (*j)["claims"].push_back(claim.ToJson());
  return "";
}

// A forced-response or rig experiment's responses, read back from its folder for comparison.
ResponseSet LoadResponses(const std::filesystem::path& dir) {
  const nlohmann::json result = ReadJsonObject(dir / "result.json");
  if (result.value("status", "") != "ok")
    throw std::runtime_error("'" + dir.filename().string() +
                             "' failed: " + result.value("message", ""));
  // A response set is what a kind writes with the responses table (forced_response, rig, logs);
  // its descriptor says whether it is a model's or a measurement.
  const nlohmann::json& written = result.value("tables", nlohmann::json::array());
  const bool responses = std::any_of(written.begin(), written.end(), [](const nlohmann::json& t) {
    return t.value("name", "") == tables::kResponses.name;
  });
  const KindInfo* kind = FindKind(result["analysis"].value("kind", ""));
  if (!responses || kind == nullptr)
    throw std::runtime_error("'" + dir.filename().string() +
                             "' is neither a forced response nor a rig experiment");
  ResponseSet set;
  set.id = dir.filename().string();
  set.model =
      kind->role.source == report::Source::kModel ? result.value("model", "") : "experiment";
  set.paper_parameters = !result.contains("parameter_sources");
  set.distinct_attractors =
      static_cast<int>(SummaryOf<ResponsesView>(result, kView).distinct_attractors);
  const Table resp = ReadTable(dir / "data/responses.csv", tables::kResponses);
  const Table peaks = ReadTable(dir / "data/peaks.csv", tables::kPeaks);
  const Table spec = ReadTable(dir / "data/spectrum.csv", tables::kSpectrum);
  const Table port = ReadTable(dir / "data/portrait.csv", tables::kPortrait);
  const std::size_t r_ic = ColumnIndex(resp, "ic"), r_code = ColumnIndex(resp, "period_code"),
                    r_amp = ColumnIndex(resp, "amplitude_rad"),
                    r_att = ColumnIndex(resp, "attractor");
  const std::size_t p_ic = ColumnIndex(peaks, "ic"), p_f = ColumnIndex(peaks, "frequency_hz"),
                    p_amp = ColumnIndex(peaks, "amplitude_rad");
  const std::size_t s_ic = ColumnIndex(spec, "ic"), s_f = ColumnIndex(spec, "frequency_hz");
  const std::size_t q_ic = ColumnIndex(port, "ic"), q_th = ColumnIndex(port, "theta_rad"),
                    q_v = ColumnIndex(port, "velocity_rad_per_s");
  for (const auto& row : resp.rows) {
    ResponseSet::Response r;
    const double ic = row[r_ic];
    r.period_code = static_cast<int>(row[r_code]);
    r.amplitude_rad = row[r_amp];
    r.attractor = static_cast<int>(row[r_att]);
    double best = -1;
    for (const auto& q : peaks.rows)
      if (q[p_ic] == ic && q[p_amp] > best) best = q[p_amp], r.dominant_hz = q[p_f];
    std::vector<double> bins;
    for (const auto& b : spec.rows)
      if (b[s_ic] == ic && bins.size() < 2) bins.push_back(b[s_f]);
    r.resolution_hz = bins.size() == 2 ? bins[1] - bins[0] : 0.0;
    for (const auto& q : port.rows)
      if (q[q_ic] == ic) r.portrait.push_back({q[q_th], q[q_v]});
    set.responses.push_back(std::move(r));
  }
  return set;
}

// Figs 9–12, 14–15 and 17–21: each model against the experiment (data/agreement.csv), and claim
// 12 where there are several initial states.
void AddAgreement(const CompositeSpec& c, const fs::path& out_root, const fs::path& dir,
                  nlohmann::json* j) {
  const ResponseSet exp = LoadResponses(out_root / c.agreement_experiment);
  std::vector<ResponseSet> models;
  for (const auto& id : c.agreement_models) models.push_back(LoadResponses(out_root / id));
  const AgreementResult a = CompareWithExperiment(exp, models);
  (*j)["agreement"] = {{"experiment", c.agreement_experiment},
                       {"models", a.per_model},
                       {"method",
                        "per initial state: period codes, dominant spectral frequency (within 1.5 "
                        "bins), amplitude, portrait distance = symmetric mean nearest-neighbour "
                        "distance in (theta, theta-dot / 10 s^-1), rad"}};
  Table t = tables::kAgreement.Make();
  for (std::size_t m = 0; m < a.per_model.size(); ++m)
    for (const auto& r : a.per_model[m]["per_initial_state"])
      t.AddRow(
          {static_cast<double>(m), r["initial_state"].get<double>(),
           r["period_code"]["experiment"].get<double>(), r["period_code"]["model"].get<double>(),
           r["dominant_hz"]["experiment"].get<double>(), r["dominant_hz"]["model"].get<double>(),
           r["amplitude_rad"]["experiment"].get<double>(),
           r["amplitude_rad"]["model"].get<double>(), r["portrait_distance_rad"].get<double>()});
  (*j)["tables"].push_back(WriteTable(t, dir));
  // Claim 12, per model (its column of the checklist), is about coexisting responses: one initial
  // state (Figs 10-15) does not address it.
  if (exp.responses.size() >= 2)
    for (const auto& [model, claim] : a.model_claims) {
      nlohmann::json cj = claim.ToJson();
      cj["model"] = model;
      (*j)["claims"].push_back(std::move(cj));
    }
}

}  // namespace

RunOutcome RunComposite(const ExperimentSpec& spec, const fs::path& out_root,
                        std::chrono::steady_clock::time_point start, RunOutcome o) {
  const CompositeSpec& c = *spec.composite;
  o.result = CompositeHeader(spec);
  std::vector<fs::path> dirs;
  std::vector<std::string> kinds;
  // A panel that has not run is a missing input (exit status 2); one that failed is not.
  o.message = PanelDirs(c, out_root, &dirs, &kinds, &o.bad_input);
  if (o.message.empty() && c.no_oscillation_grows_with_alpha.size() == 2)
    o.message = AddGrowsClaim(c, out_root, &o.result, &o.bad_input);
  if (o.message.empty() && !c.agreement_experiment.empty()) {
    try {
      AddAgreement(c, out_root, o.directory, &o.result);
    } catch (const std::exception& e) {
      o.message = std::string("experiment agreement: ") + e.what();
    }
  }
  if (o.message.empty() && spec.render.enabled) {
    try {
      nlohmann::json lint;
      for (const std::string& f : figures::RenderComposite(dirs, kinds, c.columns, spec.render,
                                                           o.directory, spec.id, &lint))
        o.result["figures"].push_back(f);
      o.result["figure_lint"] = lint;
    } catch (const std::exception& e) {
      o.message = std::string("rendering the composite failed: ") + e.what();
    }
  }
  o.ok = o.message.empty();
  FinishResult(spec, start, &o);
  return o;
}

}  // namespace magpend
