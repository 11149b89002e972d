// claims.hpp: the paper's claims (NOTES §5) as verdicts computed from results, never written by
// hand.
//
// A Claim carries its number in NOTES §5, the statement, a verdict ("holds", "does not hold",
// "partly", "not computed") and the numbers behind it. This claims: 1–3 (equilibrium counts
// and stability by current signs) and 4 (approximate roots EQUAT13 vs Newton–Raphson).
//
//   Claim c = EquilibriumCountClaim(eq_result, currents, potential.asymmetry);
//   c.ToJson();   // {"claim": 3, "verdict": "holds", "evidence": {...}}
#pragma once

#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "analysis/equilibria.hpp"

namespace magpend {

struct Claim {
  int number = 0;         // NOTES §5 numbering
  std::string statement;  // the paper's claim in one line
  std::string verdict = "not computed";
  nlohmann::json evidence = nlohmann::json::object();
  [[nodiscard]] nlohmann::json ToJson() const;
};

// Claims 1–3 for one current pair: which claim applies follows from the signs of I1, I2.
// `asymmetry` is PotentialResult::asymmetry (symmetric below 1e-9); without it, the potential is
// taken as symmetric exactly when I1 = I2 (the mirror θ → −θ swaps the coils).
Claim EquilibriumCountClaim(const EquilibriaResult& eq, Currents currents,
                            std::optional<double> asymmetry);

// Claims 1–3 along a sweep: per claim, the share of sweep points where it holds and the ranges of
// the swept value where it does not. `values[k]` is the swept value of `per_point[k]`.
std::vector<Claim> AggregateSweepClaims(const std::vector<Claim>& per_point,
                                        const std::vector<double>& values,
                                        const std::string& unit_key);

// Claim 4 from a sweep: where the exact count equals the count of the paper's case, each exact root
// is paired with the approximate root of the same letter; the largest |θ_approx − θ_exact| is
// compared with `tolerance_rad`, stated in the evidence. Points with another count are counted.
struct RootComparison {
  int points = 0;         // sweep points
  int count_matches = 0;  // points where the exact count equals the paper's expected count
  double max_deviation_rad = 0.0;
  double mean_deviation_rad = 0.0;
  int compared_roots = 0;
  int missing_approximations = 0;  // expected roots for which EQUAT13 has no real value
  nlohmann::json per_label = nlohmann::json::object();  // label → max deviation, rad
};
Claim ApproximateRootsClaim(const RootComparison& comparison, double tolerance_rad);

}  // namespace magpend
