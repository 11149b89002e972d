// Every claim's evidence, as the analyses write it, is read into sentences without a JSON key.
#include "reports/claim_text.hpp"

#include <regex>

#include <gtest/gtest.h>

#include "core/analysis/agreement.hpp"
#include "core/analysis/claims.hpp"
#include "core/analysis/period_map.hpp"
#include "core/analysis/summaries/shared.hpp"

namespace magpend::report {
namespace {

using json = nlohmann::json;

EquilibriaResult Found(int n, int stable) {
  EquilibriaResult r;
  for (int k = 0; k < n; ++k) {
    Equilibrium e;
    e.theta_rad = 0.1 * k;
    // The outer ones stable first, as for the paper's bistable cases.
    e.stable = k < stable / 2 || k >= n - (stable - stable / 2);
    r.equilibria.push_back(e);
  }
  return r;
}

// A 4 × 4 map over f = 1…7 Hz and Im = 0.1…1.6 A with the given classes.
PeriodMapResult Map(std::vector<int> codes) {
  PeriodMapResult m;
  m.frequencies_hz = {1, 3, 5, 7};
  m.amplitudes_a = {0.1, 0.6, 1.1, 1.6};
  m.codes = std::move(codes);
  return m;
}

// Every claim shape the analyses and the pipeline write, with verdicts of each kind.
std::vector<Claim> EveryShape() {
  std::vector<Claim> out;
  out.push_back(EquilibriumCountClaim(Found(3, 2), {-1, -1}, 0.0));
  out.push_back(EquilibriumCountClaim(Found(1, 1), {-1, -0.5}, std::nullopt));
  out.push_back(EquilibriumCountClaim(Found(3, 2), {-1, 1}, 0.8));
  out.push_back(EquilibriumCountClaim(Found(5, 3), {1, 1}, 0.0));
  EquilibriaResult failed;
  failed.ok = false;
  failed.message = "Newton did not converge";
  out.push_back(EquilibriumCountClaim(failed, {1, 1}, std::nullopt));
  // A sweep of I₂ at I₁ = −1 A: one equilibrium between −0.1 and 0 A, two where I₂ > 0.
  std::vector<Claim> points;
  std::vector<double> values;
  for (int k = 0; k <= 20; ++k) {
    const double i2 = -1 + 0.1 * k;
    const bool one = i2 > -0.15 && i2 <= 0;
    points.push_back(
        EquilibriumCountClaim(one ? Found(1, 1) : Found(3, 2), {-1, i2}, std::nullopt));
    values.push_back(i2);
  }
  for (const Claim& c : AggregateSweepClaims(points, values, "i2_a")) out.push_back(c);
  for (const auto& [n, compared, two] : std::vector<std::tuple<int, int, int>>{
           {1, 47, 47}, {2, 30, 3}, {2, 29, 0}, {3, 30, 5}, {1, 2, 0}}) {
    Claim c = RampCoexistenceClaim(n, compared, two);
    c.evidence["held_current_a"] = -1.0;  // as the ramp kind adds them
    c.evidence["swept"] = "current_2_a";
    c.evidence["models_two_states_share"] = {{"fig02a", 0.94}, {"fig02a_m2", 0.0}};
    out.push_back(c);
  }
  RootComparison roots{.points = 101,
                       .count_matches = 95,
                       .max_deviation_rad = 27.3,
                       .mean_deviation_rad = 0.17,
                       .compared_roots = 285,
                       .missing_approximations = 2,
                       .per_label = {{"a", 0.15}, {"c", 0.0055}}};
  out.push_back(ApproximateRootsClaim(roots, 0.02));
  out.push_back(ApproximateRootsClaim(RootComparison{.points = 10}, 0.02));
  const PeriodMapResult rest = Map({0, 0, 1, 11, 0, 1, 2, 11, 0, 11, 3, 1, 1, 2, 11, 3});
  for (const Claim& c : MapClaimsAt(rest, 0.0, 0.5, 4.0)) out.push_back(c);
  for (const Claim& c : MapClaimsAt(rest, 3.141592653589793, 0.5, 4.0)) out.push_back(c);
  for (const Claim& c : MapClaimsAt(rest, 3.141592653589793, 0.05, 4.0)) out.push_back(c);
  Claim measured = NoOscillationClaim(rest, 0.5);
  measured.evidence["source"] = "experiment: the rising sweeps of a stepped-sine map";
  out.push_back(measured);
  Claim grows = NoOscillationGrowsClaim({.no_oscillation_share = 0.04,
                                         .small_amplitude_no_oscillation_share = 0.18,
                                         .alpha_rad = 0.3141592653589793},
                                        {.no_oscillation_share = 0.08,
                                         .small_amplitude_no_oscillation_share = 0.48,
                                         .alpha_rad = 0.5235987755982988});
  grows.evidence["maps"] = {"fig06a", "fig07a"};  // as the composite adds them
  out.push_back(grows);
  out.push_back(MultistabilityClaim(38, 48, 44, 48));
  out.push_back(MultistabilityClaim(0, 48, 20, 48));
  for (const int differ : {0, 3}) {
    Claim h = HysteresisClaim(differ, 7, "frequency");
    h.evidence["models_values_that_differ"] = {{"model 1", 0}, {"model 2", 2}};
    out.push_back(h);
  }
  out.push_back(HysteresisClaim(0, 3, "amplitude"));
  out.push_back(ChaoticAttractorsClaim({11, 11, 1}, {0.5, 0.4, -1.0}, {0, 1, 2}, 3, 4));
  const std::vector<SpectralPeak> peaks = {{.amplitude_rad = 0.5, .label = "f/2"},
                                           {.amplitude_rad = 0.2, .label = "f"},
                                           {.amplitude_rad = 0.1, .label = "3f/2"}};
  out.push_back(SpectralPeaksClaim(peaks, {"f/2", "3f/2"}, 2));
  out.push_back(SpectralPeaksClaim(peaks, {"f/2", "f"}, 2));
  out.push_back(HarmonicBalanceClaim(0.5, 8, 0, 1, 0.1));
  out.push_back(HarmonicBalanceClaim(0.5, 0, 0, 0, 0.1));
  ResponseSet exp{.id = "fig09a_exp", .model = "experiment", .responses = {}};
  ResponseSet model{.id = "fig09a", .model = "1", .responses = {}};
  for (int k = 0; k < 2; ++k) {
    ResponseSet::Response r{.period_code = 11, .attractor = k, .portrait = {{0.1 * k, 0.0}}};
    exp.responses.push_back(r);
    model.responses.push_back(r);
  }
  exp.distinct_attractors = 2;
  model.distinct_attractors = 1;
  const AgreementResult a = CompareWithExperiment(exp, {model});
  out.push_back(a.claim);
  for (const auto& [m, c] : a.model_claims) out.push_back(c);
  return out;
}

// A JSON key (snake_case) anywhere in the text; experiment ids (fig02a_m2) are names, not keys.
bool HasKey(const std::string& text) {
  static const std::regex key("(^|[^a-z0-9_])(?!fig[0-9])[a-z][a-z0-9]*_[a-z0-9_]+");
  return std::regex_search(text, key);
}

TEST(ClaimText, EveryShapeIsReadWithoutAKeyAndSaysWhereItFails) {
  const std::vector<Claim> claims = EveryShape();
  ASSERT_GT(claims.size(), 30u);
  for (const Claim& c : claims) {
    SCOPED_TRACE("claim " + std::to_string(c.number) + " " + c.verdict + ": " + c.evidence.dump());
    const ClaimReading r = ReadClaim(c.number, c.verdict, c.evidence);
    EXPECT_TRUE(r.unread.empty()) << "unread: " << ::testing::PrintToString(r.unread);
    EXPECT_GT(r.sentence.size(), 20u);
    EXPECT_NE(r.sentence, "The computation gives no reading of this claim.");
    EXPECT_FALSE(HasKey(r.sentence)) << r.sentence;
    EXPECT_FALSE(HasKey(r.where)) << r.where;
    for (const auto& [quantity, value] : r.numbers) EXPECT_FALSE(HasKey(quantity + value));
    if (c.verdict != "holds") {
      EXPECT_FALSE(r.where.empty()) << r.sentence;
    } else {
      EXPECT_TRUE(r.where.empty()) << r.where;
    }
  }
}

TEST(ClaimText, ASweepSaysWhereAndWhy) {
  std::vector<Claim> points;
  std::vector<double> values;
  for (int k = 0; k <= 10; ++k) {
    const double i2 = -1 + 0.1 * k;
    const bool one = i2 > -0.15;
    points.push_back(
        EquilibriumCountClaim(one ? Found(1, 1) : Found(3, 2), {-1, i2}, std::nullopt));
    values.push_back(i2);
  }
  const Claim c = AggregateSweepClaims(points, values, "i2_a").front();
  ASSERT_EQ(c.verdict, "partly");
  const ClaimReading r = ReadClaim(c.number, c.verdict, c.evidence);
  EXPECT_NE(r.where.find("−0.1 ≤ I₂ ≤ 0 A (1 equilibrium, 1 stable: not bistable)"),
            std::string::npos)
      << r.where;
  EXPECT_NE(r.sentence.find("Holds at 9 of the 11 values of I₂ from −1 to 0 A"), std::string::npos)
      << r.sentence;
}

TEST(ClaimText, AKeyNoSentenceReadsIsListed) {
  Claim c = MultistabilityClaim(1, 2, 2, 2);
  c.evidence["new_number"] = 3;
  const ClaimReading r = ReadClaim(8, c.verdict, c.evidence);
  EXPECT_EQ(r.unread, std::vector<std::string>{"new_number"});
  EXPECT_EQ(ReadClaim(13, "holds", {{"x_y", 1}}).unread, std::vector<std::string>{"x_y"});
}

TEST(ClaimText, PercentKeepsTwoDigits) {
  EXPECT_EQ(Percent(0.1759), "18 %");
  EXPECT_EQ(Percent(0.0378), "3.8 %");
  EXPECT_EQ(Percent(1.0), "100 %");
  EXPECT_EQ(Percent(0.0), "0 %");
}

}  // namespace
}  // namespace magpend::report
