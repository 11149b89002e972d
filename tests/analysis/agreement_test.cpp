// Agreement between experiment and models: the portrait distance and claim 12's rule.
#include <cmath>
#include <numbers>

#include <gtest/gtest.h>

#include "core/analysis/agreement.hpp"

namespace magpend {
namespace {

ResponseSet::Response Circle(double radius, int code, int attractor) {
  ResponseSet::Response r{.period_code = code,
                          .attractor = attractor,
                          .amplitude_rad = radius,
                          .dominant_hz = 3.0,
                          .resolution_hz = 0.05,
                          .portrait = {}};
  for (int k = 0; k < 400; ++k) {
    const double u = 2 * std::numbers::pi * k / 400;
    r.portrait.push_back({radius * std::cos(u), 10 * radius * std::sin(u)});
  }
  return r;
}

TEST(Agreement, PortraitDistanceIsZeroForTheSameCloudAndTheGapOfConcentricCircles) {
  const auto a = Circle(0.5, 1, 0).portrait, b = Circle(0.7, 1, 0).portrait;
  EXPECT_NEAR(PortraitDistance(a, a), 0.0, 1e-12);
  // In (θ, θ̇/10) both are circles: the nearest points are 0.2 rad apart.
  EXPECT_NEAR(PortraitDistance(a, b), 0.2, 0.01);
}

TEST(Agreement, ClaimTwelveFollowsTheAttractorCounts) {
  ResponseSet e{.id = "e",
                .model = "experiment",
                .responses = {Circle(0.5, 1, 0), Circle(0.9, 2, 1)},
                .distinct_attractors = 2};
  ResponseSet m1 = e, m2 = e;
  m1.id = "m1", m1.model = "1", m2.id = "m2", m2.model = "2";
  AgreementResult a = CompareWithExperiment(e, {m1, m2});
  EXPECT_EQ(a.claim.verdict, "holds");
  EXPECT_EQ(a.per_model[0]["period_codes_agree"], 2);
  EXPECT_EQ(a.per_model[0]["pairs_grouped_alike"], 1);
  m2.distinct_attractors = 1;
  m2.responses[1].attractor = 0;
  a = CompareWithExperiment(e, {m1, m2});
  EXPECT_EQ(a.claim.verdict, "partly");
  EXPECT_EQ(a.per_model[1]["pairs_grouped_alike"], 0);
  // Per model: model 1 shares the experiment's two attractors, model 2 reaches one.
  ASSERT_EQ(a.model_claims.size(), 2u);
  EXPECT_EQ(a.model_claims[0].first, "1");
  EXPECT_EQ(a.model_claims[0].second.verdict, "holds");
  EXPECT_EQ(a.model_claims[1].first, "2");
  EXPECT_EQ(a.model_claims[1].second.verdict, "does not hold");
  e.distinct_attractors = 1;
  EXPECT_EQ(CompareWithExperiment(e, {m1, m2}).claim.verdict, "does not hold");
  // Fitted-parameter models are compared but do not decide the claim.
  e.distinct_attractors = 2;
  m2.paper_parameters = false;
  EXPECT_EQ(CompareWithExperiment(e, {m1, m2}).claim.verdict, "holds");
  EXPECT_EQ(CompareWithExperiment(e, {m1, m2}).model_claims.size(), 1u);
  ResponseSet one{.id = "one",
                  .model = "experiment",
                  .responses = {Circle(0.5, 1, 0)},
                  .distinct_attractors = 1};
  EXPECT_EQ(CompareWithExperiment(one, {one}).claim.verdict, "not computed");
  EXPECT_THROW(CompareWithExperiment(e, {one}), std::invalid_argument);
}

}  // namespace
}  // namespace magpend
