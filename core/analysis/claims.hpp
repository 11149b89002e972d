// claims.hpp: the paper's claims (docs/model.md §5) as verdicts computed from results, never
// written by hand.
//
// A Claim carries its number in docs/model.md §5, a verdict ("holds", "does not hold", "partly",
// "not computed") and the numbers behind it; its statement is ClaimStatement(number), the one
// text of each claim. Every claim is a pure function of results: 1–3 (equilibrium counts and
// stability by current signs), 4 (approximate roots of Eq. (13) vs Newton–Raphson), 8–11 here; 5–7
// from period maps (period_map.hpp), 12 from the experiment's agreement (agreement.hpp).
//
//   Claim c = EquilibriumCountClaim(eq_result, currents, potential.asymmetry);
//   c.ToJson();   // {"claim": 3, "verdict": "holds", "evidence": {...}}
#pragma once

#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/analysis/equilibria.hpp"
#include "core/analysis/spectrum.hpp"

namespace magpend {

// The paper's twelve claims (docs/model.md §5), numbered as there: the one place their text is
// written. Computed claims carry this statement; the report's checklist prints it.
inline constexpr int kClaimCount = 12;
// The statement of claim `number` (1..12); "" for any other number.
const char* ClaimStatement(int number);
// Why claim `number` does not apply to model 2, or "" when it does: claims 4 and 11 are about
// the paper's approximations of model 1 (Eq. (13); the approximate model behind Eq. (20)).
const char* ClaimNotApplicableToModel2(int number);
// Why claim `number` does not apply to the experiment, or "" when it does: claims 4 and 11 set
// model 1's approximations against model 1, and claim 12 sets the experiment against each model
// (its verdicts stand in the models' columns).
const char* ClaimNotApplicableToExperiment(int number);
// What claim `number` is about, in a few words ("bistability for I₁, I₂ ≤ 0"), for sentences that
// name several claims; "" for any other number.
const char* ClaimTopic(int number);

struct Claim {
  int number = 0;  // docs/model.md §5 numbering
  std::string verdict = "not computed";
  nlohmann::json evidence = nlohmann::json::object();
  [[nodiscard]] nlohmann::json ToJson() const;
};

// Claims 1–3 for one current pair: which claim applies follows from the signs of I1, I2.
// `asymmetry` is PotentialResult::asymmetry (symmetric below 1e-9); without it, the potential is
// taken as symmetric exactly when I1 = I2 (the mirror θ → −θ swaps the coils).
Claim EquilibriumCountClaim(const EquilibriaResult& eq, Currents currents,
                            std::optional<double> asymmetry);

// Claims 1–3 along a sweep: per claim, the sweep points where it holds, the range of the swept
// value its sign region covers, and the ranges where it does not hold, each with the counts of
// equilibria and of stable ones found there. `values[k]` is the swept value of `per_point[k]`.
std::vector<Claim> AggregateSweepClaims(const std::vector<Claim>& per_point,
                                        const std::vector<double>& values,
                                        const std::string& unit_key);

// Claims 1–3 from a current ramp up and down (an experiment): at `compared` currents of the
// claim's sign region both directions have a settled reading, at `coexisting` of them the two
// differ by more than a jump (two stable states seen at one current). Bistability (claims 1, 2)
// holds where two states are seen at ≥ 90 % of the currents and partly where at fewer; a ramp
// visits at most two branches at a current, so claim 3 (three stable states) is at most partly
// confirmed. Where both directions stay on one branch the ramp cannot tell, and the claim is not
// computed (with that note), as it is with fewer than 3 compared currents.
Claim RampCoexistenceClaim(int number, int compared, int coexisting);
// The claim (1, 2 or 3) that the signs of the two currents select, EquilibriumCountClaim's rule:
// 1 when neither is positive, 2 when one is, 3 when both are.
int ClaimOfCurrents(double i1_a, double i2_a);

// Claim 4 from a sweep: where the exact count equals the count of the paper's case, each exact root
// is paired with the approximate root of the same letter; the largest |θ_approx − θ_exact| is
// compared with `tolerance_rad`, stated in the evidence. Points with another count are counted.
struct RootComparison {
  int points = 0;         // sweep points
  int count_matches = 0;  // points where the exact count equals the paper's expected count
  double max_deviation_rad = 0.0;
  double mean_deviation_rad = 0.0;
  int compared_roots = 0;
  int missing_approximations = 0;  // expected roots for which Eq. (13) has no real value
  nlohmann::json per_label = nlohmann::json::object();  // label → max deviation, rad
};
Claim ApproximateRootsClaim(const RootComparison& comparison, double tolerance_rad);

// |λ| below this (s⁻¹) is "zero" when the exponent is compared with the period code: periodic
// responses must have λ < +kLyapunovZero, responses of code 11 λ > −kLyapunovZero. Periodic orbits
// of the pendulum contract at about −(β+χMs)/(2J) ≈ −2 s⁻¹, far below.
inline constexpr double kLyapunovZero = 0.02;
// True when the exponent agrees with the period code (or there is nothing to compare).
bool LyapunovAgreesWithPeriod(int code, double lambda_per_s);

// Claim 8 from a bifurcation diagram: the values where the fixed-IC and continued-IC branches
// differ (class, or amplitude by more than 5 % + 1e-3 rad) among `compared` values, and the
// exponents that agree with the class among `lyapunov_compared`.
Claim MultistabilityClaim(int differ, int compared, int lyapunov_agree, int lyapunov_compared);
// Claim 8 from a stepped-sine experiment swept up and down in `swept` ("frequency" for Fig 8,
// "amplitude" for the caption reading of Figs 14-15): at `differ` of the
// `compared` values the rising and falling visits differ (hysteresis: two coexisting responses,
// the experiment's counterpart of fixed and continued initial states differing). Holds for the
// multistability the claim states when any value differs (>= 5 values compared), does not hold
// when none does; the Lyapunov half of the claim is not measured from a log (the evidence says so;
// the models compute it).
Claim HysteresisClaim(int differ, int compared, const std::string& swept);
// Claim 9 from forced responses: response k has period code codes[k], exponent lambdas[k] and
// attractor attractor[k] (0..distinct−1); `expected` chaotic attractors were named by the paper.
Claim ChaoticAttractorsClaim(const std::vector<int>& codes, const std::vector<double>& lambdas,
                             const std::vector<int>& attractor, int distinct, int expected);
// Claim 10 from one response's spectrum: the paper's named components (labels "f/2", …) among its
// largest peaks; `period_code` is the response's class.
Claim SpectralPeaksClaim(const std::vector<SpectralPeak>& peaks,
                         const std::vector<std::string>& expected, int period_code);
// What a forced response (simulated, or measured from logs) is asked: claim 10's components in
// the first response's spectrum, claim 9's number of coexisting chaotic attractors (0: not asked).
struct ResponseClaimSpec {
  std::vector<std::string> expected_peaks;  // "f/2", "3f/2", …
  int expected_chaotic_attractors = 0;
};
// The claims of `spec` from the responses: peaks of each (the first one's are claim 10's), period
// codes, exponents (NaN: not estimated, never chaotic), attractors and their number.
std::vector<Claim> ResponseClaims(const ResponseClaimSpec& spec,
                                  const std::vector<std::vector<SpectralPeak>>& peaks,
                                  const std::vector<int>& codes, const std::vector<double>& lambdas,
                                  const std::vector<int>& attractor, int distinct);
// Claim 11 from a harmonic-balance sweep: at `points_above` amplitudes above `threshold_a`, how
// many have a root of the paper's Eq. (20) (and of our balance) within `tolerance` (relative) of
// model 1's simulated f/2 amplitude.
Claim HarmonicBalanceClaim(double threshold_a, int points_above, int paper_agrees, int ours_agrees,
                           double tolerance);

}  // namespace magpend
