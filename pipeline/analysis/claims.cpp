#include "analysis/claims.hpp"

namespace magpend {

nlohmann::json Claim::ToJson() const {
  return {
      {"claim", number}, {"statement", statement}, {"verdict", verdict}, {"evidence", evidence}};
}

Claim EquilibriumCountClaim(const EquilibriaResult& eq, Currents c,
                            std::optional<double> asymmetry) {
  Claim claim;
  const int n = static_cast<int>(eq.equilibria.size());
  const int stable = eq.StableCount();
  const bool outer_stable = n >= 2 && eq.equilibria.front().stable && eq.equilibria.back().stable;
  const bool symmetric = asymmetry ? *asymmetry < 1e-9 : c.i1_a == c.i2_a;
  claim.evidence = {{"current_1_a", c.i1_a},
                    {"current_2_a", c.i2_a},
                    {"equilibria", n},
                    {"stable", stable},
                    {"outer_two_stable", outer_stable},
                    {"symmetric", symmetric}};
  if (asymmetry) claim.evidence["potential_asymmetry"] = *asymmetry;
  if (!eq.ok) {
    claim.verdict = "not computed";
    claim.evidence["message"] = eq.message;
    return claim;
  }
  const bool p1 = c.i1_a > 0, p2 = c.i2_a > 0;
  if (!p1 && !p2) {
    claim.number = 1;
    claim.statement =
        "I1, I2 <= 0: three equilibria, outer two stable: bistable, symmetric when I1 = I2";
    const bool count_ok = n == 3 && stable == 2 && outer_stable;
    if (c.i1_a != c.i2_a) {
      claim.verdict = count_ok ? "holds" : "does not hold";
    } else {  // the symmetry part of the claim applies too
      claim.verdict =
          count_ok && symmetric ? "holds" : (count_ok || symmetric ? "partly" : "does not hold");
    }
  } else if (p1 != p2) {
    claim.number = 2;
    claim.statement = "currents of opposite sign: three equilibria, asymmetric bistable";
    const bool count_ok = n == 3 && stable == 2;
    claim.verdict = count_ok && !symmetric ? "holds" : (count_ok ? "partly" : "does not hold");
  } else {
    claim.number = 3;
    claim.statement = "I1, I2 > 0: five equilibria, three stable: tristable";
    claim.verdict =
        n == 5 && stable == 3 ? "holds" : (n == 5 || stable == 3 ? "partly" : "does not hold");
  }
  return claim;
}

std::vector<Claim> AggregateSweepClaims(const std::vector<Claim>& per_point,
                                        const std::vector<double>& values,
                                        const std::string& unit_key) {
  std::vector<Claim> out;
  for (int number : {1, 2, 3}) {
    Claim agg;
    agg.number = number;
    int points = 0, holds = 0;
    nlohmann::json failing = nlohmann::json::array();
    bool in_failure = false;
    for (std::size_t k = 0; k < per_point.size(); ++k) {
      const Claim& c = per_point[k];
      if (c.number != number) {
        in_failure = false;
        continue;
      }
      agg.statement = c.statement;
      ++points;
      if (c.verdict == "holds") {
        ++holds;
        in_failure = false;
      } else if (in_failure) {
        failing.back()["to"] = values[k];
      } else {
        failing.push_back({{"from", values[k]}, {"to", values[k]}});
        in_failure = true;
      }
    }
    if (points == 0) continue;
    agg.verdict = holds == points ? "holds" : (holds > 0 ? "partly" : "does not hold");
    agg.evidence = {{"sweep_points", points},
                    {"points_where_it_holds", holds},
                    {"failing_ranges_" + unit_key, failing}};
    out.push_back(std::move(agg));
  }
  return out;
}

Claim ApproximateRootsClaim(const RootComparison& r, double tolerance_rad) {
  Claim claim;
  claim.number = 4;
  claim.statement = "the approximate roots (EQUAT13) agree with Newton-Raphson";
  claim.evidence = {
      {"sweep_points", r.points},
      {"points_where_count_matches_paper_case", r.count_matches},
      {"deviations_measured_over", "points where the count matches, roots paired by letter"},
      {"compared_roots", r.compared_roots},
      {"expected_roots_without_real_approximation", r.missing_approximations},
      {"max_deviation_rad", r.max_deviation_rad},
      {"mean_deviation_rad", r.mean_deviation_rad},
      {"max_deviation_by_label_rad", r.per_label},
      {"tolerance_rad", tolerance_rad}};
  if (r.compared_roots == 0) return claim;
  const bool close = r.max_deviation_rad <= tolerance_rad && r.missing_approximations == 0;
  const bool counts = r.count_matches == r.points;
  claim.verdict = close && counts
                      ? "holds"
                      : (r.mean_deviation_rad <= tolerance_rad ? "partly" : "does not hold");
  return claim;
}

}  // namespace magpend
