#include "core/analysis/claims.hpp"

#include <algorithm>
#include <cmath>
#include <set>

#include "core/analysis/strobe.hpp"

namespace magpend {

const char* ClaimStatement(int number) {
  static constexpr const char* kStatements[kClaimCount] = {
      "I1, I2 ≤ 0: three equilibria (θb, θo, θc), outer two stable: bistable, symmetric when "
      "I1 = I2",
      "Currents of opposite sign: three equilibria, asymmetric bistable",
      "I1, I2 > 0: five equilibria, three stable: tristable",
      "The approximate roots of Eq. (13) agree with Newton–Raphson",
      "In phase, small current amplitudes: no oscillation; that region grows with α",
      "Out of phase, small current amplitudes: period-1 at any frequency",
      "Above 4 Hz the response is very sensitive to f and Im",
      "Fixed-IC and continued-IC bifurcation diagrams differ (multistability), and the Lyapunov "
      "exponent agrees with the bifurcation diagram",
      "Four coexisting chaotic attractors at f = 1.35 Hz, in and out of phase",
      "Spectral content of Figs 10, 11, 12 (f/2, 3f/2; f/3, f, 5f/3; f, 3f)",
      "Harmonic balance agrees with simulation for Im > 0.5 A (α = π/10) and Im > 0.8 A "
      "(α = π/8)",
      "The experiment confirms the multistability of model 1 and model 2 (Figs 17–21)",
  };
  return number >= 1 && number <= kClaimCount ? kStatements[number - 1] : "";
}

const char* ClaimNotApplicableToModel2(int number) {
  if (number == 4) return "claim 4 is about Eq. (13), an approximation of model 1";
  if (number == 11)
    return "claim 11 is about Eq. (20), the harmonic balance of the approximate model built from "
           "model 1 (Eq. (17))";
  return "";
}

const char* ClaimNotApplicableToExperiment(int number) {
  if (number == 4) return "claim 4 compares Eq. (13) with model 1's exact equilibria";
  if (number == 11) return "claim 11 compares Eq. (20) with model 1's simulation";
  if (number == 12)
    return "claim 12 sets the experiment against each model: its verdicts stand in the models' "
           "columns";
  return "";
}

const char* ClaimTopic(int number) {
  static constexpr const char* kTopics[kClaimCount] = {
      "bistability for I₁, I₂ ≤ 0",
      "asymmetric bistability for currents of opposite sign",
      "tristability for I₁, I₂ > 0",
      "the approximate roots of Eq. (13)",
      "no oscillation in phase at small Im, growing with α",
      "period 1 out of phase at small Im",
      "sensitivity above 4 Hz",
      "multistability in the bifurcation diagrams",
      "four chaotic attractors at 1.35 Hz",
      "the spectra of Figs 10–12",
      "the harmonic balance",
      "the experiment's multistability",
  };
  return number >= 1 && number <= kClaimCount ? kTopics[number - 1] : "";
}

nlohmann::json Claim::ToJson() const {
  return {{"claim", number},
          {"statement", ClaimStatement(number)},
          {"verdict", verdict},
          {"evidence", evidence}};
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
  if (!eq.ok) {  // the claim the currents select, not computed
    claim.number = ClaimOfCurrents(c.i1_a, c.i2_a);
    claim.verdict = "not computed";
    claim.evidence["message"] = eq.message;
    return claim;
  }
  const bool p1 = c.i1_a > 0, p2 = c.i2_a > 0;
  if (!p1 && !p2) {
    claim.number = 1;
    const bool count_ok = n == 3 && stable == 2 && outer_stable;
    if (c.i1_a != c.i2_a) {
      claim.verdict = count_ok ? "holds" : "does not hold";
    } else {  // the symmetry part of the claim applies too
      claim.verdict =
          count_ok && symmetric ? "holds" : (count_ok || symmetric ? "partly" : "does not hold");
    }
  } else if (p1 != p2) {
    claim.number = 2;
    const bool count_ok = n == 3 && stable == 2;
    claim.verdict = count_ok && !symmetric ? "holds" : (count_ok ? "partly" : "does not hold");
  } else {
    claim.number = 3;
    claim.verdict =
        n == 5 && stable == 3 ? "holds" : (n == 5 || stable == 3 ? "partly" : "does not hold");
  }
  return claim;
}

int ClaimOfCurrents(double i1_a, double i2_a) {
  const bool p1 = i1_a > 0, p2 = i2_a > 0;
  if (!p1 && !p2) return 1;
  return p1 != p2 ? 2 : 3;
}

Claim RampCoexistenceClaim(int number, int compared, int coexisting) {
  Claim c;
  c.number = number;
  const double share = compared > 0 ? static_cast<double>(coexisting) / compared : 0.0;
  c.evidence = {{"source", "experiment: current ramp up and down"},
                {"compared_currents", compared},
                {"two_states_currents", coexisting},
                {"two_states_share", share},
                {"rule",
                 "two stable states seen where the rising and falling ramps settle on branches "
                 "more than a jump apart; holds at >= 90 % of the region's currents"}};
  if (compared < 3) return c;  // not computed
  if (coexisting == 0) {       // one branch throughout: the ramp cannot show a second one here
    c.evidence["note"] =
        "both directions settled on the same branch at every current of the region: a ramp "
        "shows no second stable state there, which it could only reach by a jump";
  } else if (number == 3) {
    c.verdict = "partly";
    c.evidence["note"] =
        "a ramp up and down visits at most two branches at one current: the third stable state "
        "of claim 3 cannot be seen";
  } else {
    c.verdict = share >= 0.9 ? "holds" : "partly";
  }
  return c;
}

std::vector<Claim> AggregateSweepClaims(const std::vector<Claim>& per_point,
                                        const std::vector<double>& values,
                                        const std::string& unit_key) {
  std::vector<Claim> out;
  for (int number : {1, 2, 3}) {
    Claim agg;
    agg.number = number;
    int points = 0, holds = 0;
    double lo = INFINITY, hi = -INFINITY;
    nlohmann::json failing = nlohmann::json::array();
    std::set<int> equilibria, stable;  // the counts found in the open failing range
    const auto close_range = [&] {
      if (failing.empty() || failing.back().contains("equilibria")) return;
      failing.back()["equilibria"] = std::vector<int>(equilibria.begin(), equilibria.end());
      failing.back()["stable"] = std::vector<int>(stable.begin(), stable.end());
    };
    bool in_failure = false;
    for (std::size_t k = 0; k < per_point.size(); ++k) {
      const Claim& c = per_point[k];
      if (c.number != number) {
        close_range();
        in_failure = false;
        continue;
      }
      ++points;
      lo = std::min(lo, values[k]);
      hi = std::max(hi, values[k]);
      if (c.verdict == "holds") {
        ++holds;
        close_range();
        in_failure = false;
        continue;
      }
      if (in_failure) {
        failing.back()["to"] = values[k];
      } else {
        failing.push_back({{"from", values[k]}, {"to", values[k]}});
        equilibria.clear();
        stable.clear();
        in_failure = true;
      }
      equilibria.insert(c.evidence.value("equilibria", 0));
      stable.insert(c.evidence.value("stable", 0));
    }
    close_range();
    if (points == 0) continue;
    agg.verdict = holds == points ? "holds" : (holds > 0 ? "partly" : "does not hold");
    agg.evidence = {{"sweep_points", points},
                    {"points_where_it_holds", holds},
                    {"range_" + unit_key, {lo, hi}},
                    {"failing_ranges_" + unit_key, failing}};
    out.push_back(std::move(agg));
  }
  return out;
}

Claim ApproximateRootsClaim(const RootComparison& r, double tolerance_rad) {
  Claim claim;
  claim.number = 4;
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

bool LyapunovAgreesWithPeriod(int code, double lambda) {
  if (std::isnan(lambda) || code < 0) return true;  // nothing to compare
  return code <= 10 ? lambda < kLyapunovZero : lambda > -kLyapunovZero;
}

Claim MultistabilityClaim(int differ, int compared, int lyapunov_agree, int lyapunov_compared) {
  Claim c;
  c.number = 8;
  const double share = static_cast<double>(lyapunov_agree) / lyapunov_compared;
  const bool multistable = differ > 0;
  c.verdict = multistable && share >= 0.9     ? "holds"
              : (multistable || share >= 0.9) ? "partly"
                                              : "does not hold";
  c.evidence = {{"values_where_fixed_and_continued_differ", differ},
                {"values_compared", compared},
                {"lyapunov_agreement_share", share},
                {"agreement_rule",
                 "period code 0-10 with lambda < 0.02 1/s, code 11 with lambda > -0.02 1/s"}};
  return c;
}

Claim HysteresisClaim(int differ, int compared, const std::string& swept) {
  Claim c;
  c.number = 8;
  c.evidence = {{"source", "experiment: stepped sine up and down in " + swept},
                {"values_compared", compared},
                {"values_where_rising_and_falling_differ", differ},
                {"scope",
                 "the multistability half of the claim (hysteresis between the two sweep "
                 "directions); the Lyapunov half is not measured from an encoder log"}};
  if (compared < 5) return c;  // not computed
  c.verdict = differ > 0 ? "holds" : "does not hold";
  return c;
}

Claim ChaoticAttractorsClaim(const std::vector<int>& codes, const std::vector<double>& lambdas,
                             const std::vector<int>& attractor, int distinct, int expected) {
  Claim c;
  c.number = 9;
  int chaotic = 0;
  std::vector<bool> counted(static_cast<std::size_t>(distinct), false);
  for (std::size_t k = 0; k < codes.size(); ++k) {
    const auto a = static_cast<std::size_t>(attractor[k]);
    if (codes[k] == 11 && lambdas[k] > kLyapunovZero && !counted[a]) counted[a] = true, ++chaotic;
  }
  c.verdict = distinct == expected && chaotic == distinct ? "holds"
              : (chaotic > 0 || distinct > 1)             ? "partly"
                                                          : "does not hold";
  c.evidence = {{"expected", expected},
                {"distinct_attractors", distinct},
                {"chaotic_distinct_attractors", chaotic},
                {"lyapunov_zero_per_s", kLyapunovZero}};
  return c;
}

std::vector<Claim> ResponseClaims(const ResponseClaimSpec& spec,
                                  const std::vector<std::vector<SpectralPeak>>& peaks,
                                  const std::vector<int>& codes, const std::vector<double>& lambdas,
                                  const std::vector<int>& attractor, int distinct) {
  std::vector<Claim> out;
  if (!spec.expected_peaks.empty() && !peaks.empty())
    out.push_back(SpectralPeaksClaim(peaks.front(), spec.expected_peaks, codes.front()));
  if (spec.expected_chaotic_attractors > 0)
    out.push_back(ChaoticAttractorsClaim(codes, lambdas, attractor, distinct,
                                         spec.expected_chaotic_attractors));
  return out;
}

Claim SpectralPeaksClaim(const std::vector<SpectralPeak>& peaks,
                         const std::vector<std::string>& expected, int period_code) {
  Claim c;
  c.number = 10;
  std::vector<SpectralPeak> byamp = peaks;
  std::sort(byamp.begin(), byamp.end(),
            [](auto& x, auto& y) { return x.amplitude_rad > y.amplitude_rad; });
  std::vector<std::string> top, all;
  for (std::size_t j = 0; j < byamp.size(); ++j) {
    all.push_back(byamp[j].label);
    if (j < expected.size()) top.push_back(byamp[j].label);
  }
  auto contains = [](const std::vector<std::string>& v, const std::string& x) {
    return std::find(v.begin(), v.end(), x) != v.end();
  };
  int in_top = 0, anywhere = 0;
  for (const auto& e : expected) in_top += contains(top, e), anywhere += contains(all, e);
  const int n = static_cast<int>(expected.size());
  c.verdict = in_top == n ? "holds" : anywhere > 0 ? "partly" : "does not hold";
  c.evidence = {{"expected", expected},
                {"largest_peaks", top},
                {"all_peaks_by_amplitude", all},
                {"period", PeriodCodeName(period_code)}};
  return c;
}

Claim HarmonicBalanceClaim(double threshold_a, int points_above, int paper_agrees, int ours_agrees,
                           double tolerance) {
  Claim c;
  c.number = 11;
  c.verdict = points_above == 0              ? "not computed"
              : paper_agrees == points_above ? "holds"
              : paper_agrees > 0             ? "partly"
                                             : "does not hold";
  c.evidence = {{"threshold_a", threshold_a},
                {"points_above", points_above},
                {"paper_polynomial_within_tolerance", paper_agrees},
                {"our_balance_within_tolerance", ours_agrees},
                {"tolerance_relative", tolerance},
                {"simulated_reference", "model 1, f/2 amplitude"}};
  return c;
}

}  // namespace magpend
