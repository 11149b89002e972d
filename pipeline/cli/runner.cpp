#include "pipeline/cli/runner.hpp"

#include <unistd.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <limits>
#include <type_traits>

#include "core/analysis/agreement.hpp"
#include "core/analysis/claims.hpp"
#include "core/analysis/equilibria.hpp"
#include "core/analysis/potential.hpp"
#include "core/analysis/tables.hpp"
#include "core/ensemble/distributed.hpp"
#include "core/io/atomic_file.hpp"
#include "core/io/csv.hpp"
#include "core/io/encoder_log.hpp"
#include "core/io/json_file.hpp"
#include "core/solve/integrator.hpp"
#include "core/version.hpp"
#include "fits/sigma_fit.hpp"
#include "fits/trajectory_fit.hpp"
#include "pipeline/cli/composite.hpp"
#include "renderers/figures/figures.hpp"
#include "renderers/plot/renderer.hpp"

namespace magpend {
namespace {

// The spec's parameters with its fit sources applied: each fit.json's values over the preset, in
// order, then the spec's own keys again (they win). *sources lists what was read.
bool ApplyFitSources(const ExperimentSpec& spec, const std::filesystem::path& out_root,
                     ExperimentSpec* resolved, nlohmann::json* sources, std::string* why,
                     bool* missing) {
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
      *missing = true;
      return false;
    }
    try {
      const nlohmann::json fit = ReadJsonObject(file);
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

// The ranks of an MPI job and their hosts (one rank on this host without MPI).
nlohmann::json ClusterProvenance() {
  nlohmann::json c = {{"ranks", cluster::Size()}, {"hosts", cluster::Hosts()}};
  if (const std::string lib = cluster::Library(); !lib.empty()) c["mpi"] = lib;
  return c;
}

// Draws the figure of an experiment whose data files are written; a rendering failure fails the
// run.
template <class Output>
void RenderInto(const std::filesystem::path& dir, const RenderSpec& render, nlohmann::json* j,
                Output* out) {
  try {
    nlohmann::json lint;
    for (const std::string& f : figures::RenderExperiment(dir, *j, render, &lint))
      (*j)["figures"].push_back(f);
    (*j)["figure_lint"] = lint;
  } catch (const std::exception& e) {  // PlotError, FileError, invalid_argument
    out->ok = false;
    out->message = std::string("rendering the figure failed: ") + e.what();
  }
}

}  // namespace

void AddProvenance(const ExperimentSpec& spec, std::chrono::steady_clock::time_point start,
                   nlohmann::json* j) {
  nlohmann::json prov = Provenance();
  prov["spec_file"] = spec.source_file.string();
  prov["spec_text"] = spec.source_text;
  prov["run_time_s"] =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  prov["processes"] = ClusterProvenance();
  if (const auto counts = cluster::TakeTileCounts(); !counts.empty())
    prov["processes"]["tiles_per_rank"] = counts;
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

nlohmann::json WriteTable(const Table& t, const std::filesystem::path& dir) {
  const std::string rel = "data/" + t.name + ".csv";
  WriteCsv(t, dir / rel);
  return {{"name", t.name}, {"file", rel}, {"columns", t.columns}, {"rows", t.rows.size()}};
}

void FinishResult(const ExperimentSpec& spec, std::chrono::steady_clock::time_point start,
                  RunOutcome* o) {
  nlohmann::json& j = o->result;
  j["status"] = o->ok ? "ok" : "failed";
  j["message"] = o->message;
  AddProvenance(spec, start, &j);
  WriteFileAtomically(o->directory / "result.json", j.dump(2) + "\n");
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

namespace {

// The part of result.json that says what the experiment is.
nlohmann::json ResultHeader(const ExperimentSpec& spec) {
  return {{"schema", "magpend-result/1"},
          {"id", spec.id},
          {"profile", spec.profile},
          {"title", spec.title},
          {"paper_figure", spec.paper_figure},
          {"caption", spec.caption},
          {"note", spec.note},
          {"model", ModelName(spec.model)},
          {"drive", spec.drive.Make()->Describe()},
          {"stages", nlohmann::json::array()},
          {"claims", nlohmann::json::array()},
          {"tables", nlohmann::json::array()}};
}

// Fit sources and σ resolved, then the analysis kind run; never throws for bad parameters.
AnalysisOutput RunAnalysis(const ExperimentSpec& spec, const std::filesystem::path& out_root,
                           nlohmann::json* j) {
  PendulumParameters params;
  nlohmann::json stage, sources;
  std::string why;
  AnalysisOutput out;
  ExperimentSpec resolved;
  bool missing = false;  // an experiment it reads has not run: an input problem
  if (!ApplyFitSources(spec, out_root, &resolved, &sources, &why, &missing) ||
      !ResolveSigma(resolved, &params, &stage, &why))
    out = missing ? AnalysisOutput::BadInput(why) : AnalysisOutput::Failed(why);
  if (!stage.is_null()) (*j)["stages"].push_back(stage);
  if (!sources.empty()) (*j)["parameter_sources"] = sources;
  (*j)["parameters"] = ParametersToJson(params);
  if (!out.ok) return out;
  try {
    const Pendulum pendulum(spec.model, params, spec.drive.Make());
    AnalysisOutput run = RunKind(spec.analysis, RunContext{pendulum, params, spec, out_root});
    // A summary that does not fit its kind's declaration is a fault of the kind, never of the
    // input: the run fails with the key, so no reader meets it.
    if (const std::string bad = run.ok ? SummaryMismatch(spec.analysis, run.summary) : "";
        !bad.empty())
      return AnalysisOutput::Failed("internal: " + bad + " (core/analysis/summaries)");
    return run;
  } catch (const std::invalid_argument& e) {  // parameters the model refuses
    return AnalysisOutput::BadInput(e.what());
  }
}

// The analysis's summary, claims, the tables the spec asks for and its other files.
void WriteAnalysis(const ExperimentSpec& spec, const AnalysisOutput& out,
                   const std::filesystem::path& dir, nlohmann::json* j) {
  (*j)["analysis"] = {{"kind", AnalysisKindName(spec.analysis)}, {"summary", out.summary}};
  for (const auto& [key, value] : out.top_level.items()) (*j)[key] = value;
  (*j)["claims"] = out.claims;
  for (const Table& t : out.tables)
    if (std::find(spec.tables.begin(), spec.tables.end(), t.name) != spec.tables.end())
      (*j)["tables"].push_back(WriteTable(t, dir));
  if (!out.files.empty()) (*j)["files"] = nlohmann::json::array();
  for (const auto& [rel, content] : out.files) {
    WriteFileAtomically(dir / rel, content);
    (*j)["files"].push_back(rel);
  }
}

}  // namespace

namespace {

RunOutcome RunOrThrow(const ExperimentSpec& spec, const std::filesystem::path& out_root,
                      std::chrono::steady_clock::time_point start) {
  RunOutcome o;
  o.directory = out_root / spec.id;
  std::error_code ec;
  if (OutputsWritten()) std::filesystem::remove(o.directory / "result.json", ec);
  if (spec.composite) return RunComposite(spec, out_root, start, std::move(o));

  o.result = ResultHeader(spec);
  AnalysisOutput out = RunAnalysis(spec, out_root, &o.result);
  WriteAnalysis(spec, out, o.directory, &o.result);
  o.result["render"] = figures::RenderToJson(spec.render);
  o.result["figures"] = nlohmann::json::array();
  // Figures are drawn where they are written (rank 0 of an MPI job).
  if (out.ok && spec.render.enabled && OutputsWritten())
    RenderInto(o.directory, spec.render, &o.result, &out);
  o.ok = out.ok;
  o.bad_input = out.bad_input;
  o.message = out.message;
  FinishResult(spec, start, &o);
  return o;
}

// The result.json of a run that ended in an exception: what the spec is and why it failed. Text
// that is not UTF-8 is replaced (U+FFFD) rather than failing again in the JSON writer.
RunOutcome FailedRun(const ExperimentSpec& spec, const std::filesystem::path& out_root,
                     std::chrono::steady_clock::time_point start, const std::string& why,
                     bool bad_input) {
  RunOutcome o;
  o.directory = out_root / spec.id;
  o.ok = false;
  o.bad_input = bad_input;
  o.message = why;
  o.result = {{"schema", "magpend-result/1"},
              {"id", spec.id},
              {"profile", spec.profile},
              {"title", spec.title},
              {"paper_figure", spec.paper_figure},
              {"caption", spec.caption},
              {"note", spec.note},
              {"status", "failed"},
              {"message", why},
              {"stages", nlohmann::json::array()},
              {"claims", nlohmann::json::array()},
              {"tables", nlohmann::json::array()},
              {"figures", nlohmann::json::array()}};
  if (spec.composite) o.result["kind"] = "composite";
  AddProvenance(spec, start, &o.result);
  WriteFileAtomically(
      o.directory / "result.json",
      o.result.dump(2, ' ', false, nlohmann::json::error_handler_t::replace) + "\n");
  return o;
}

}  // namespace

RunOutcome RunExperiment(const ExperimentSpec& spec, const std::filesystem::path& out_root) {
  const auto start = std::chrono::steady_clock::now();
  try {
    return RunOrThrow(spec, out_root, start);
  } catch (const LogError& e) {  // an input the spec names
    return FailedRun(spec, out_root, start, e.what(), true);
  } catch (const std::invalid_argument& e) {
    return FailedRun(spec, out_root, start, e.what(), true);
  } catch (const std::exception& e) {  // FileError of an output, JSON, bad_alloc, …
    return FailedRun(spec, out_root, start, std::string("the run stopped: ") + e.what(), false);
  }
}

}  // namespace magpend
