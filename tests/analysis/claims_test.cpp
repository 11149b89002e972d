// The claims as pure functions of results, checked by value: each verdict rule at its edges, the
// one statement of every claim, and which claims do not apply to model 2.
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "core/analysis/claims.hpp"

namespace magpend {
namespace {

SpectralPeak Peak(const char* label, double amplitude) {
  SpectralPeak p;
  p.label = label;
  p.amplitude_rad = amplitude;
  return p;
}

TEST(Claims, EveryClaimHasOneStatementAndNoOtherNumberHasOne) {
  for (int n = 1; n <= kClaimCount; ++n) EXPECT_GT(std::string(ClaimStatement(n)).size(), 20u);
  EXPECT_STREQ(ClaimStatement(0), "");
  EXPECT_STREQ(ClaimStatement(kClaimCount + 1), "");
  Claim c;
  c.number = 7;
  EXPECT_EQ(c.ToJson()["statement"], ClaimStatement(7));
}

TEST(Claims, OnlyTheApproximationClaimsDoNotApplyToModelTwo) {
  for (int n = 1; n <= kClaimCount; ++n)
    EXPECT_EQ(*ClaimNotApplicableToModel2(n) != '\0', n == 4 || n == 11) << n;
}

TEST(Claims, LyapunovAgreesWithThePeriodCodeOnEitherSideOfZero) {
  EXPECT_TRUE(LyapunovAgreesWithPeriod(1, -2.0));
  EXPECT_TRUE(LyapunovAgreesWithPeriod(1, 0.019));
  EXPECT_FALSE(LyapunovAgreesWithPeriod(1, 0.021));
  EXPECT_TRUE(LyapunovAgreesWithPeriod(11, -0.019));
  EXPECT_FALSE(LyapunovAgreesWithPeriod(11, -0.021));
  EXPECT_TRUE(LyapunovAgreesWithPeriod(11, NAN));  // nothing to compare
  EXPECT_TRUE(LyapunovAgreesWithPeriod(-1, 5.0));  // a failed run compares with nothing
}

TEST(Claims, MultistabilityNeedsDifferingBranchesAndNinetyPercentAgreement) {
  EXPECT_EQ(MultistabilityClaim(3, 10, 9, 10).verdict, "holds");
  EXPECT_EQ(MultistabilityClaim(3, 10, 8, 10).verdict, "partly");
  EXPECT_EQ(MultistabilityClaim(0, 10, 10, 10).verdict, "partly");
  EXPECT_EQ(MultistabilityClaim(0, 10, 5, 10).verdict, "does not hold");
  const Claim c = MultistabilityClaim(3, 10, 9, 10);
  EXPECT_EQ(c.number, 8);
  EXPECT_DOUBLE_EQ(c.evidence["lyapunov_agreement_share"].get<double>(), 0.9);
}

TEST(Claims, ChaoticAttractorsCountsEachChaoticAttractorOnce) {
  // Four responses on two attractors, both chaotic: two distinct, not the four expected.
  Claim c = ChaoticAttractorsClaim({11, 11, 11, 11}, {3.2, 3.4, 3.3, 3.5}, {0, 0, 1, 1}, 2, 4);
  EXPECT_EQ(c.number, 9);
  EXPECT_EQ(c.verdict, "partly");
  EXPECT_EQ(c.evidence["chaotic_distinct_attractors"], 2);
  // Four distinct chaotic attractors as expected.
  c = ChaoticAttractorsClaim({11, 11, 11, 11}, {3, 3, 3, 3}, {0, 1, 2, 3}, 4, 4);
  EXPECT_EQ(c.verdict, "holds");
  // One periodic attractor: nothing chaotic, nothing coexisting.
  c = ChaoticAttractorsClaim({1, 1}, {-2, -2}, {0, 0}, 1, 4);
  EXPECT_EQ(c.verdict, "does not hold");
  // A code-11 response whose exponent is below zero is not chaotic.
  c = ChaoticAttractorsClaim({11}, {0.01}, {0}, 1, 1);
  EXPECT_EQ(c.evidence["chaotic_distinct_attractors"], 0);
}

TEST(Claims, SpectralPeaksAreLookedForAmongTheLargest) {
  const std::vector<SpectralPeak> peaks = {Peak("f", 0.1), Peak("f/2", 0.9), Peak("3f/2", 0.4)};
  EXPECT_EQ(SpectralPeaksClaim(peaks, {"f/2", "3f/2"}, 2).verdict, "holds");
  // 'f' is a peak but not among the two largest.
  EXPECT_EQ(SpectralPeaksClaim(peaks, {"f/2", "f"}, 2).verdict, "partly");
  EXPECT_EQ(SpectralPeaksClaim(peaks, {"f/3"}, 2).verdict, "does not hold");
  const Claim c = SpectralPeaksClaim(peaks, {"f/2", "3f/2"}, 2);
  EXPECT_EQ(c.number, 10);
  EXPECT_EQ(c.evidence["largest_peaks"], (std::vector<std::string>{"f/2", "3f/2"}));
}

TEST(Claims, HarmonicBalanceHoldsOnlyWhereThePaperPolynomialAgreesEverywhereAbove) {
  EXPECT_EQ(HarmonicBalanceClaim(0.5, 0, 0, 0, 0.1).verdict, "not computed");
  EXPECT_EQ(HarmonicBalanceClaim(0.5, 4, 4, 0, 0.1).verdict, "holds");
  EXPECT_EQ(HarmonicBalanceClaim(0.5, 4, 1, 4, 0.1).verdict, "partly");
  EXPECT_EQ(HarmonicBalanceClaim(0.5, 4, 0, 4, 0.1).verdict, "does not hold");
  EXPECT_EQ(HarmonicBalanceClaim(0.5, 4, 0, 4, 0.1).number, 11);
}

}  // namespace
}  // namespace magpend
