// analysis_output.hpp: what one analysis run hands to the runner (private to pipeline/cli).
//
// The runner turns it into result.json ("analysis.summary", "claims") and data/<table>.csv.
#pragma once

#include <string>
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
};

// Sinusoidal drives (forced.cpp).
AnalysisOutput RunForcedResponse(const ForcedResponseAnalysis& a, const Pendulum& p,
                                 const ExperimentSpec& s);
AnalysisOutput RunBifurcation(const BifurcationAnalysis& a, const Pendulum& p,
                              const ExperimentSpec& s);
// Sweeps on the ensemble integrator (sweeps.cpp).
AnalysisOutput RunPeriodMap(const PeriodMapAnalysis& a, const Pendulum& p, const ExperimentSpec& s);
AnalysisOutput RunBasins(const BasinsAnalysis& a, const Pendulum& p, const ExperimentSpec& s);
AnalysisOutput RunHarmonicBalance(const HarmonicBalanceAnalysis& a, const Pendulum& p,
                                  const ExperimentSpec& s);

}  // namespace magpend
