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
  std::string message;              // why not ok
  std::filesystem::path directory;  // <out>/<id>
  nlohmann::json result;            // what result.json holds
};

// Never throws for a computation failure (ok = false with a message); throws FileError when the
// outputs cannot be written.
RunOutcome RunExperiment(const ExperimentSpec& spec, const std::filesystem::path& out_root);

// The parameters with σ resolved: from the spec, or from the σ fit when the model needs it.
// `stage` receives the fit's JSON when a fit ran. Returns false (with `why`) when the fit failed.
bool ResolveSigma(const ExperimentSpec& spec, PendulumParameters* params, nlohmann::json* stage,
                  std::string* why);

// Software versions and the machine, for provenance.
nlohmann::json Provenance();

}  // namespace magpend
