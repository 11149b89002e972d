#include "cli/probe.hpp"

#include <cstdio>
#include <stdexcept>

#include "analysis/equilibria.hpp"
#include "cli/runner.hpp"

namespace magpend {

nlohmann::json Probe(const ProbeRequest& q) {
  ExperimentSpec spec;
  spec.model = q.model;
  spec.parameters = PaperParameters();
  for (const auto& [key, value] : q.overrides) {
    bool found = false;
    for (const ParameterField& f : ParameterFields()) {
      if (key == f.key) {
        spec.parameters.*(f.member) = value;
        found = true;
      }
    }
    if (!found) {
      std::vector<std::string> keys;
      for (const ParameterField& f : ParameterFields()) keys.push_back(f.key);
      const std::string hint = DidYouMean(key, keys);
      throw std::invalid_argument("unknown parameter '" + key + "'" +
                                  (hint.empty() ? "" : " (did you mean '" + hint + "'?)"));
    }
  }
  if (q.alpha_rad) spec.parameters.alpha_rad = *q.alpha_rad;
  if (q.sigma_nm_per_a) spec.parameters.sigma_nm_per_a = *q.sigma_nm_per_a;
  spec.sigma_from_fit = !spec.parameters.HasSigma();
  std::string why;
  if (!spec.parameters.IsValid(&why)) throw std::invalid_argument(why);

  PendulumParameters params;
  nlohmann::json stage;
  if (!ResolveSigma(spec, &params, &stage, &why)) throw std::runtime_error(why);
  const Pendulum p(q.model, params, std::make_shared<ConstantDrive>(q.currents));
  const EquilibriaResult r = FindEquilibria(p, q.currents, EquilibriaOptions{});
  if (!r.ok) throw std::runtime_error(r.message);
  nlohmann::json j = EquilibriaToJson(r);
  j["model"] = ModelName(q.model);
  j["alpha_rad"] = params.alpha_rad;
  j["currents_a"] = {q.currents.i1_a, q.currents.i2_a};
  j["sigma_nm_per_a"] =
      params.HasSigma() ? nlohmann::json(params.sigma_nm_per_a) : nlohmann::json(nullptr);
  j["sigma_source"] = !ModelNeedsSigma(q.model) ? "unused" : (stage.is_null() ? "given" : "fit");
  j["stable_count"] = r.StableCount();
  return j;
}

std::string FormatProbe(const nlohmann::json& j) {
  std::string out;
  char buf[256];
  std::snprintf(buf, sizeof buf, "model %s, alpha = %.6g rad, I1 = %g A, I2 = %g A\n",
                j["model"].get<std::string>().c_str(), j["alpha_rad"].get<double>(),
                j["currents_a"][0].get<double>(), j["currents_a"][1].get<double>());
  out += buf;
  out += "  theta_rad      stable  type             eigenvalues (1/s)\n";
  for (const auto& e : j["equilibria"]) {
    const auto& ev = e["eigenvalues"];
    std::snprintf(buf, sizeof buf, "  %+.9f  %-6s  %-15s  %+.4g%+.4gi, %+.4g%+.4gi  %s\n",
                  e["theta_rad"].get<double>(), e["stable"].get<bool>() ? "yes" : "no",
                  e["type"].get<std::string>().c_str(), ev[0][0].get<double>(),
                  ev[0][1].get<double>(), ev[1][0].get<double>(), ev[1][1].get<double>(),
                  e["label"].get<std::string>().c_str());
    out += buf;
  }
  return out;
}

}  // namespace magpend
