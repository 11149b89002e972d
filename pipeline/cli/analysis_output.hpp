// analysis_output.hpp: what one analysis run hands to the runner (private to pipeline/cli).
//
// The runner turns it into result.json ("analysis.summary", "claims") and data/<table>.csv.
#pragma once

#include <filesystem>
#include <string>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "io/csv.hpp"
#include "model/pendulum.hpp"
#include "spec/spec.hpp"

namespace magpend {

struct AnalysisOutput {
  bool ok = true;
  std::string message;
  nlohmann::json summary = nlohmann::json::object();
  nlohmann::json claims = nlohmann::json::array();
  std::vector<Table> tables;
  // Other files of the experiment's folder (logs, fit.json): path relative to it → content,
  // written atomically and listed in result.json "files".
  std::vector<std::pair<std::string, std::string>> files;
};

// Sinusoidal drives (forced.cpp).
AnalysisOutput RunForcedResponse(const ForcedResponseAnalysis& a, const Pendulum& p,
                                 const ExperimentSpec& s);
AnalysisOutput RunBifurcation(const BifurcationAnalysis& a, const Pendulum& p,
                              const ExperimentSpec& s);
// Sweeps on the ensemble integrator (sweeps.cpp).
AnalysisOutput RunPeriodMap(const PeriodMapAnalysis& a, const Pendulum& p, const ExperimentSpec& s);
AnalysisOutput RunBasins(const BasinsAnalysis& a, const Pendulum& p, const ExperimentSpec& s);
// The virtual rig's runs, analysed from their logs (forced.cpp).
AnalysisOutput RunRig(const RigAnalysis& a, const Pendulum& p, const ExperimentSpec& s);
// Logs analysed as a measurement, like the rig's (forced.cpp).
AnalysisOutput RunLogs(const LogsAnalysis& a, const ExperimentSpec& s,
                       const std::filesystem::path& out_root);
// Reads the logs a spec names: rig experiments' runs under out_root (with the rig's
// model-equivalent truth per log) or files (truth null). False with *why on any error
// (fit_command.cpp).
bool LoadLogSources(const std::vector<LogSource>& sources, const std::filesystem::path& out_root,
                    std::vector<EncoderLog>* logs, std::vector<nlohmann::json>* truths,
                    nlohmann::json* described, std::string* why);
// A trajectory fit to logs of rig experiments under out_root or to files (fit_command.cpp).
AnalysisOutput RunFit(const FitAnalysis& a, const PendulumParameters& start,
                      const ExperimentSpec& s, const std::filesystem::path& out_root);
AnalysisOutput RunHarmonicBalance(const HarmonicBalanceAnalysis& a, const Pendulum& p,
                                  const ExperimentSpec& s);

}  // namespace magpend
