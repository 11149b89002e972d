// probe.hpp: answer one parameter point from the command line (`magpend probe`).
//
// Constant currents: the equilibria with stability and eigenvalues, ordered by θ. The JSON keys
// ("equilibria", "theta_rad", "stable", "eigenvalues" as [[re, im], [re, im]]) are stable: later
// drives (AC) extend the object, never rename them.
//
//   ProbeRequest q;  q.model = ModelKind::kCharges;  q.currents = {1, 1};
//   nlohmann::json j = Probe(q);   // throws std::invalid_argument for bad input
#pragma once

#include <map>
#include <optional>
#include <string>

#include <nlohmann/json.hpp>

#include "model/drive.hpp"
#include "model/pendulum.hpp"

namespace magpend {

struct ProbeRequest {
  ModelKind model = ModelKind::kCharges;
  std::optional<double> alpha_rad;          // default: the preset's π/6
  Currents currents;                        // constant coil currents, A
  std::optional<double> sigma_nm_per_a;     // default: identified by the σ fit
  std::map<std::string, double> overrides;  // any ParameterFields() key → value
};

nlohmann::json Probe(const ProbeRequest& request);

// A plain-text table of Probe's JSON for people.
std::string FormatProbe(const nlohmann::json& probe);

}  // namespace magpend
