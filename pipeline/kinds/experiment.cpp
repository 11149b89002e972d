#include "pipeline/kinds/experiment.hpp"

#include <algorithm>
#include <cmath>

#include "core/analysis/tables.hpp"
#include "core/io/lvm.hpp"
#include "core/model/fit_parameters.hpp"
#include "core/model/pendulum.hpp"
#include "core/rig/virtual_rig.hpp"
#include "pipeline/spec/read_options.hpp"
#include "pipeline/spec/spec.hpp"

namespace magpend {

using spec_detail::MapReader;
using spec_detail::Range;

namespace {

// The drive frequency when the spec's drive is a sine, else 0 (free decays and ramps).
double DrivenFrequency(const ExperimentSpec& s) {
  return s.drive.kind == DriveSpec::Kind::kSine ? s.drive.frequency_hz : 0.0;
}

// The output of analysed logs, with the claims asked of them (claims 9 and 10, measured).
AnalysisOutput FromLogResponses(LogResponses r, const ResponseClaimSpec& claims) {
  AnalysisOutput out;
  out.ok = r.ok;
  out.bad_input = r.bad_input;
  out.message = std::move(r.message);
  out.summary = std::move(r.summary);
  out.tables = std::move(r.tables);
  if (out.ok)
    for (const Claim& c :
         ResponseClaims(claims, r.peaks, r.codes, r.lambdas, r.attractors, r.distinct))
      out.claims.push_back(c.ToJson());
  return out;
}

}  // namespace

// --- rig
// -------------------------------------------------------------------------------------------

AnalysisOutput RigAnalysis::Run(const RunContext& ctx) const {
  const auto& a = *this;
  const Pendulum& p = ctx.pendulum;
  const ExperimentSpec& s = ctx.spec;
  const bool sine = s.drive.kind == DriveSpec::Kind::kSine;
  RigBuild b;
  b.pendulum = p.parameters();
  b.bearing_friction_scale = a.bearing_friction_scale;
  if (a.as_model) {  // model 1's magnet, coils and bearing
    b.coil_1_angle_error_rad = b.coil_2_angle_error_rad = 0.0;
    b.coil_1_gain = b.coil_2_gain = 1.0;
    b.magnet_half_width_rad = 0.0;
  }
  std::vector<EncoderLog> logs;
  std::vector<std::pair<std::string, std::string>> files;
  nlohmann::json truths = nlohmann::json::array();
  for (std::size_t k = 0; k < a.initial_states.size(); ++k) {
    RigRun r;
    r.drive = sine ? "sine" : (a.ramp ? "ramp" : "none");
    r.frequency_hz = sine ? s.drive.frequency_hz : 1.0;
    r.amplitude_1_a = s.drive.amplitude_1_a;
    r.amplitude_2_a = s.drive.amplitude_2_a;
    r.phase_rad = s.drive.phase_rad;
    r.ramp_from_a = a.ramp_from_a;
    r.ramp_to_a = a.ramp_to_a;
    r.duration_s = a.duration_s;
    r.initial_state = a.initial_states[k];
    b.seed = a.seed + k;
    nlohmann::json truth;
    try {
      logs.push_back(SimulateRig(b, r, &truth));
    } catch (const std::exception& e) {
      return AnalysisOutput::Failed("rig run " + std::to_string(k) + ": " + e.what());
    }
    EncoderLog& log = logs.back();
    log.metadata["experiment"] = s.id;
    log.metadata["run"] = std::to_string(k);
    const std::string stem = "logs/run_" + std::to_string(k);
    log.source = stem + ".csv";
    files.emplace_back(stem + ".csv", FormatEncoderLog(log));
    if (a.write_lvm) files.emplace_back(stem + ".lvm", FormatLvm(log));
    truth["log"] = stem + ".csv";
    truths.push_back(truth);
  }
  files.emplace_back("logs/truth.json", nlohmann::json({{"runs", truths}}).dump(2) + "\n");
  AnalysisOutput out = FromLogResponses(
      AnalyseLogResponses(logs, a.initial_states, a.response, DrivenFrequency(s),
                          "virtual rig (simulated; docs/model.md §6), not a measurement"),
      a.claims);
  out.files = std::move(files);
  out.summary["drive"] = sine ? "sine" : (a.ramp ? "ramp" : "none");
  out.summary["ramp"] = a.ramp ? nlohmann::json({{"from_a", a.ramp_from_a}, {"to_a", a.ramp_to_a}})
                               : nlohmann::json(nullptr);
  out.summary["truth"] = "logs/truth.json";
  out.summary["method"]["duration_s"] = a.duration_s;
  out.summary["method"]["bearing_friction_scale"] = a.bearing_friction_scale;
  out.summary["method"]["as_model"] = a.as_model;
  for (std::size_t k = 0; k < out.summary["responses"].size(); ++k) {
    out.summary["responses"][k]["seed"] = a.seed + k;
    out.summary["responses"][k]["lvm"] =
        a.write_lvm ? nlohmann::json("logs/run_" + std::to_string(k) + ".lvm") : nullptr;
  }
  return out;
}

// --- logs
// ------------------------------------------------------------------------------------------

AnalysisOutput LogsAnalysis::Run(const RunContext& ctx) const {
  const auto& a = *this;
  const ExperimentSpec& s = ctx.spec;
  std::vector<EncoderLog> logs;
  std::vector<nlohmann::json> truths;
  nlohmann::json sources;
  std::string why;
  if (!LoadLogSources(a.logs, ctx.out_root, &logs, &truths, &sources, &why))
    return AnalysisOutput::BadInput(why);
  AnalysisOutput out = FromLogResponses(
      AnalyseLogResponses(logs, {}, a.response, DrivenFrequency(s), "logs"), a.claims);
  out.summary["logs"] = sources;
  return out;
}

// --- fit
// -------------------------------------------------------------------------------------------

AnalysisOutput FitAnalysis::Run(const RunContext& ctx) const {
  return RunFit(*this, ctx.parameters, ctx.spec, ctx.out_root);
}

}  // namespace magpend
