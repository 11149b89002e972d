#include "core/analysis/agreement.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace magpend {

namespace {

constexpr double kOmega0 = 10.0;  // rad/s, scales θ̇ into the units of θ
constexpr std::size_t kMaxPoints = 1500;

std::vector<std::array<double, 2>> Thin(const std::vector<std::array<double, 2>>& p) {
  if (p.size() <= kMaxPoints) return p;
  std::vector<std::array<double, 2>> out;
  const double step = static_cast<double>(p.size()) / kMaxPoints;
  for (std::size_t k = 0; k < kMaxPoints; ++k) out.push_back(p[static_cast<std::size_t>(k * step)]);
  return out;
}

double MeanNearest(const std::vector<std::array<double, 2>>& a,
                   const std::vector<std::array<double, 2>>& b) {
  double sum = 0;
  for (const auto& p : a) {
    double best = INFINITY;
    for (const auto& q : b) {
      const double d = std::hypot(p[0] - q[0], (p[1] - q[1]) / kOmega0);
      best = std::min(best, d);
    }
    sum += best;
  }
  return sum / static_cast<double>(a.size());
}

}  // namespace

double PortraitDistance(const std::vector<std::array<double, 2>>& a,
                        const std::vector<std::array<double, 2>>& b) {
  if (a.empty() || b.empty()) return NAN;
  const auto ta = Thin(a), tb = Thin(b);
  return 0.5 * (MeanNearest(ta, tb) + MeanNearest(tb, ta));
}

AgreementResult CompareWithExperiment(const ResponseSet& e,
                                      const std::vector<ResponseSet>& models) {
  AgreementResult out;
  const std::size_t n = e.responses.size();
  for (const ResponseSet& m : models) {
    if (m.responses.size() != n)
      throw std::invalid_argument("'" + m.id + "' has " + std::to_string(m.responses.size()) +
                                  " initial states, the experiment '" + e.id + "' " +
                                  std::to_string(n));
    nlohmann::json per_ic = nlohmann::json::array();
    int codes = 0, freqs = 0;
    double distance = 0;
    for (std::size_t k = 0; k < n; ++k) {
      const auto& a = e.responses[k];
      const auto& b = m.responses[k];
      const double tol = 1.5 * std::max(a.resolution_hz, b.resolution_hz);
      const bool same_f = std::abs(a.dominant_hz - b.dominant_hz) <= tol;
      const bool same_code = a.period_code == b.period_code;
      const double d = PortraitDistance(a.portrait, b.portrait);
      codes += same_code, freqs += same_f, distance += d / static_cast<double>(n);
      per_ic.push_back(
          {{"initial_state", k},
           {"period_code", {{"experiment", a.period_code}, {"model", b.period_code}}},
           {"dominant_hz", {{"experiment", a.dominant_hz}, {"model", b.dominant_hz}}},
           {"dominant_frequency_agrees", same_f},
           {"amplitude_rad", {{"experiment", a.amplitude_rad}, {"model", b.amplitude_rad}}},
           {"amplitude_relative_difference",
            a.amplitude_rad > 0 ? (b.amplitude_rad - a.amplitude_rad) / a.amplitude_rad : NAN},
           {"portrait_distance_rad", d}});
    }
    // Pairs of initial states grouped alike (same attractor on both sides, or different on both).
    int pairs = 0, alike = 0;
    for (std::size_t i = 0; i < n; ++i)
      for (std::size_t j = i + 1; j < n; ++j, ++pairs)
        alike += (e.responses[i].attractor == e.responses[j].attractor) ==
                 (m.responses[i].attractor == m.responses[j].attractor);
    out.per_model.push_back(
        {{"id", m.id},
         {"model", m.model},
         {"parameters", m.paper_parameters ? "paper" : "fitted to the rig"},
         {"period_codes_agree", codes},
         {"dominant_frequencies_agree", freqs},
         {"initial_states", n},
         {"mean_portrait_distance_rad", distance},
         {"distinct_attractors",
          {{"experiment", e.distinct_attractors}, {"model", m.distinct_attractors}}},
         {"pairs_grouped_alike", alike},
         {"pairs", pairs},
         {"per_initial_state", per_ic}});
  }
  // Claim 12: the experiment shows the multistability the models (paper parameters) show.
  Claim& c = out.claim;
  c.number = 12;
  nlohmann::json counts = {{"experiment", e.distinct_attractors}};
  std::vector<int> paper_counts;
  for (const ResponseSet& m : models)
    if (m.paper_parameters) {
      counts["model_" + m.model] = m.distinct_attractors;
      paper_counts.push_back(m.distinct_attractors);
    }
  c.evidence = {{"experiment", e.id},
                {"initial_states", n},
                {"distinct_attractors", counts},
                {"rule",
                 "holds: the experiment and every paper-parameter model reach >= 2 attractors; "
                 "partly: the experiment and some models do; does not hold: the experiment reaches "
                 "one while a model reaches several, or no side is multistable"}};
  const bool exp_multi = e.distinct_attractors >= 2;
  for (const ResponseSet& m : models) {
    if (!m.paper_parameters) continue;
    Claim mc;
    mc.number = 12;
    mc.evidence = {{"experiment", e.id},
                   {"model", m.id},
                   {"initial_states", n},
                   {"distinct_attractors",
                    {{"experiment", e.distinct_attractors}, {"model", m.distinct_attractors}}},
                   {"rule",
                    "holds: the experiment and this model (paper parameters) both reach >= 2 "
                    "attractors from the initial states; otherwise does not hold"}};
    if (n >= 2) mc.verdict = exp_multi && m.distinct_attractors >= 2 ? "holds" : "does not hold";
    out.model_claims.emplace_back(m.model, std::move(mc));
  }
  if (n < 2) {
    c.verdict = "not computed";
    c.evidence["why"] = "one initial state cannot show multistability";
    return out;
  }
  const int multi_models = static_cast<int>(
      std::count_if(paper_counts.begin(), paper_counts.end(), [](int x) { return x >= 2; }));
  if (exp_multi && multi_models == static_cast<int>(paper_counts.size()) && multi_models > 0)
    c.verdict = "holds";
  else if (exp_multi && multi_models > 0)
    c.verdict = "partly";
  else
    c.verdict = "does not hold";
  return out;
}

}  // namespace magpend
