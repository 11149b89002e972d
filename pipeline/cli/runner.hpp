// runner.hpp: run one validated experiment spec and write its output folder.
//
// Output: `<out>/<id>/result.json` (status, parameters, stages such as the σ fit, the analysis
// summary, claims, tables and provenance) and `<out>/<id>/data/<table>.csv`. The stale result.json
// is removed first and the new one written last, each file atomically, so a folder whose
// result.json exists is complete and current.
//
//   RunOutcome o = RunExperiment(LoadSpec("experiments/fig04a.yaml"), "build/out");
//   o.ok;  o.result["analysis"]["summary"];
#pragma once

#include <filesystem>
#include <string>

#include <nlohmann/json.hpp>

#include "pipeline/spec/spec.hpp"

namespace magpend {

struct RunOutcome {
  bool ok = false;
  bool bad_input = false;           // not ok because an input is bad or missing (exit status 2)
  std::string message;              // why not ok
  std::filesystem::path directory;  // <out>/<id>
  nlohmann::json result;            // what result.json holds
};

// Never throws for a failure of the run (ok = false with a message, and a result.json saying so):
// an exception anywhere in the run (a bad log, an unexpected error) becomes the run's failure.
// Throws FileError only when not even the failed result.json can be written.
RunOutcome RunExperiment(const ExperimentSpec& spec, const std::filesystem::path& out_root);

// The parameters with σ resolved: from the spec, or from the σ fit when the model needs it.
// `stage` receives the fit's JSON when a fit ran. Returns false (with `why`) when the fit failed.
bool ResolveSigma(const ExperimentSpec& spec, PendulumParameters* params, nlohmann::json* stage,
                  std::string* why);

// Software versions and the machine, for provenance.
nlohmann::json Provenance();

}  // namespace magpend
