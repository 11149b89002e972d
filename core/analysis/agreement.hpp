// agreement.hpp: how far a model's responses are from the experiment's (Figs 17–21), and claim 12.
//
// Both sides are described the same way, per initial state: the period code, the amplitude, the
// dominant spectral frequency (the largest peak of θ's spectrum) and the phase portrait over the
// sampled window. Per model and initial state: whether the codes and the dominant frequencies
// agree (within 1.5 spectral bins of the coarser spectrum), the relative amplitude difference, and
// a portrait distance: the symmetric mean nearest-neighbour distance between the two portraits in
// (θ, θ̇/ω0), ω0 = 10 rad/s (about the small-oscillation frequency), in rad. Attractors: the number
// each side reaches from the initial states, and whether two initial states that share an
// attractor on one side share one on the other.
//
//   AgreementResult a = CompareWithExperiment(experiment, {model_1, model_2});
#pragma once

#include <array>
#include <string>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/analysis/claims.hpp"

namespace magpend {

struct ResponseSet {
  std::string id;                // the experiment's id, for the evidence
  bool paper_parameters = true;  // false when the parameters come from fits
  std::string model;             // "1", "2" or "experiment"
  struct Response {
    int period_code = -1;
    int attractor = 0;
    double amplitude_rad = 0.0;
    double dominant_hz = 0.0;
    double resolution_hz = 0.0;
    std::vector<std::array<double, 2>> portrait;  // (θ, θ̇) over the window
  };
  std::vector<Response> responses;  // one per initial state, in the same order on every side
  int distinct_attractors = 0;
};

struct AgreementResult {
  nlohmann::json per_model = nlohmann::json::array();  // numbers per model and initial state
  Claim claim;                                         // claim 12 for this figure, all models
  // Claim 12 per paper-parameter model ("1", "2"): holds when the experiment and that model both
  // reach >= 2 attractors, else does not hold (not computed from one initial state).
  std::vector<std::pair<std::string, Claim>> model_claims;
};

// Throws std::invalid_argument when a model's initial states do not match the experiment's count.
AgreementResult CompareWithExperiment(const ResponseSet& experiment,
                                      const std::vector<ResponseSet>& models);

// The portrait distance described above (each cloud thinned to at most 1500 points).
double PortraitDistance(const std::vector<std::array<double, 2>>& a,
                        const std::vector<std::array<double, 2>>& b);

}  // namespace magpend
