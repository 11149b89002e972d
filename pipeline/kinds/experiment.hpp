// experiment.hpp: the analysis kinds of the experimental side: runs of the virtual rig written
// as encoder logs (docs/model.md §6) and analysed from them, logs analysed as a measurement, and
// fits of model 1 or 2 to logs (Figs 17–21).
//
//   analysis: {kind: fit, logs: [{experiment: rig_decay}], free: [beta_nm_s_per_rad, mc_nm]}
#pragma once

#include <array>
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "core/analysis/claims.hpp"
#include "core/analysis/responses.hpp"
#include "core/analysis/summaries/experiment.hpp"
#include "fits/trajectory_fit.hpp"
#include "pipeline/kinds/kind.hpp"
#include "pipeline/kinds/log_source.hpp"

namespace magpend {

// The virtual rig (docs/model.md §6): one run per initial state, each written as a magpend CSV
// log (and an LVM copy) beside the rig's truth, and analysed from the logs alone like a
// measurement (the experiment panel of Figs 17–21). The spec's parameters (model 1, σ resolved)
// are the rig's mechanics and magnet; the drive is its sine command, or a constant zero for free
// decays and ramps.
struct RigAnalysis {
  static constexpr KindInfo kInfo{"rig",
                                  DriveNeed::kAny,
                                  {"phase_portrait", "time_series", "spectrum"},
                                  {},
                                  "the virtual rig's runs written as logs and analysed from them "
                                  "like a measurement",
                                  "model: 1\n"
                                  "drive: {kind: constant}\n"
                                  "analysis: {kind: rig}\n",
                                  {report::Source::kRig}};
  using Summary = RigSummary;
  std::vector<std::array<double, 2>> initial_states = {{0.0, 0.0}};  // (θ0 rad, θ̇0 rad/s) each
  double duration_s = 30.0;                                          // each run, s
  bool ramp = false;                           // a current ramp instead of the drive
  std::array<double, 2> ramp_from_a = {0, 0};  // coil commands at t = 0, A
  std::array<double, 2> ramp_to_a = {0, 0};    // coil commands at the end, A
  std::uint64_t seed = 1;                      // run k uses seed + k
  bool write_lvm = true;                       // an LVM copy of every log
  double bearing_friction_scale = 1.15;        // the rig's Stribeck levels over the table's
  // The rig reduced to model 1 (a point magnet, coils at their nominal angles with unit gain, the
  // bearing at the table's levels), its coils' electrics, encoder and noise kept: logs of the
  // model itself, against which a fit's intervals can be checked (estimation error alone).
  bool as_model = false;
  LogResponseOptions response;
  ResponseClaimSpec claims;  // claims 9 and 10 from the measured responses

  static RigAnalysis Read(spec_detail::MapReader& m, const ExperimentSpec& s);
  void Quick(){};
  [[nodiscard]] AnalysisOutput Run(const RunContext& c) const;
  static std::vector<TableSchema> Tables(const RigAnalysis& a);
  [[nodiscard]] Cost Estimate(const ExperimentSpec& s) const;
};

// A measurement: the user's logs (or a rig experiment's) analysed exactly as the rig's are, one
// response per log; the initial state of each is read from its first samples. The drive of the
// spec (sine, or constant zero) says how.
struct LogsAnalysis {
  static constexpr KindInfo kInfo{"logs",
                                  DriveNeed::kAny,
                                  {"phase_portrait", "time_series", "spectrum"},
                                  {},
                                  "a user's (or a rig experiment's) logs analysed as a "
                                  "measurement",
                                  "model: 1\n"
                                  "drive: {kind: constant}\n"
                                  "analysis: {kind: logs, logs: [{experiment: rig_decay}]}\n",
                                  {report::Source::kLogs}};
  using Summary = LogsSummary;
  std::vector<LogSource> logs;
  LogResponseOptions response;
  ResponseClaimSpec claims;  // claims 9 and 10 from the measured responses

  static LogsAnalysis Read(spec_detail::MapReader& m, const ExperimentSpec& s);
  void Quick(){};
  [[nodiscard]] AnalysisOutput Run(const RunContext& c) const;
  static std::vector<TableSchema> Tables(const LogsAnalysis& a);
  [[nodiscard]] Cost Estimate(const ExperimentSpec& s) const;
};

// Fits model 1 or 2 (the spec's model; its parameters are the start values) to logs. Writes
// fit.json, which other specs name as `parameters: {from_fit: <id>}`.
struct FitAnalysis {
  static constexpr KindInfo kInfo{
      "fit",
      DriveNeed::kFromLogs,
      {"fit_trace", "fit_residual"},
      {},
      "model 1 or 2 fitted to logs by multiple shooting (Ceres), "
      "with intervals",
      "model: 2\n"
      "analysis: {kind: fit, logs: [{experiment: rig_decay}], free: [beta]}\n",
      {report::Source::kFit}};
  using Summary = FitSummary;
  std::vector<LogSource> logs;
  TrajectoryFitOptions options;

  static FitAnalysis Read(spec_detail::MapReader& m, const ExperimentSpec& s);
  void Quick();
  [[nodiscard]] AnalysisOutput Run(const RunContext& c) const;
  static std::vector<TableSchema> Tables(const FitAnalysis& a);
  [[nodiscard]] Cost Estimate(const ExperimentSpec& s) const;
};

// Reads the logs a spec names: rig experiments' runs under out_root (with the rig's
// model-equivalent truth per log) or files (truth null). False with *why on any error
// (fit_command.cpp).
bool LoadLogSources(const std::vector<LogSource>& sources, const std::filesystem::path& out_root,
                    std::vector<EncoderLog>* logs, std::vector<nlohmann::json>* truths,
                    nlohmann::json* described, std::string* why);
// A trajectory fit to logs of rig experiments under out_root or to files (fit_command.cpp).
AnalysisOutput RunFit(const FitAnalysis& a, const PendulumParameters& start,
                      const ExperimentSpec& s, const std::filesystem::path& out_root);

}  // namespace magpend
