// The quasi-static readings against the models (core/analysis/quasi_static), on constructed ramps,
// paths and equilibria whose answers are known by hand: the angle of a ramp at a current, the grid
// of coexistence, a ramp against a model's paths and folds, the counts of two states, a window of
// a log and free decays against a model's eigenvalues; and the claim the currents' signs select.
#include <cmath>
#include <limits>
#include <numbers>
#include <vector>

#include <gtest/gtest.h>

#include "core/analysis/claims.hpp"
#include "core/analysis/quasi_static.hpp"

namespace magpend {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

RampPoint Window(double current_a, double theta_rad, int direction, bool settled = true) {
  return RampPoint{
      .current_a = current_a, .theta_rad = theta_rad, .direction = direction, .settled = settled};
}

// An upper branch 0.5 + 0.1 I for I < 0.8 A and a lower one −0.5 + 0.1 I for I > −0.6 A, every
// 0.1 A from −2 to 2 A (quasi_static_test's model): the rising path jumps after 0.7 A, the
// falling one after −0.5 A.
BranchSet TwoBranches() {
  BranchSet b;
  for (int k = 0; k <= 40; ++k) {
    const double i = -2.0 + 0.1 * k;
    std::vector<double> st;
    if (i > -0.6 + 1e-9) st.push_back(-0.5 + 0.1 * i);
    if (i < 0.8 - 1e-9) st.push_back(0.5 + 0.1 * i);
    b.current_a.push_back(i);
    b.stable_theta_rad.push_back(st);
  }
  return b;
}

TEST(QuasiStaticModels, TheRampsAngleAtACurrentIsItsNearestSettledWindowOfThatDirection) {
  RampReading r;
  r.points = {Window(0.0, 1.0, 1), Window(0.25, 2.0, 1), Window(0.125, 3.0, -1),
              Window(0.2, 4.0, 1, false), Window(0.75, 5.0, 1)};
  EXPECT_EQ(RampAngleAt(r, 1, 0.2, 0.5), 2.0);  // 0.25 is nearer than 0.0; 0.2 unsettled
  EXPECT_EQ(RampAngleAt(r, -1, 0.0, 0.5), 3.0);
  EXPECT_EQ(RampAngleAt(r, 1, 0.5, 0.5), 5.0);            // 0.25 and 0.75 equally near: the last
  EXPECT_TRUE(std::isnan(RampAngleAt(r, -1, 1.0, 0.5)));  // none within the tolerance
}

TEST(QuasiStaticModels, TheCoexistenceGridSpansTheSettledCurrentsInSteps) {
  RampReading r;
  r.points = {Window(-0.12, 0, 1), Window(0.17, 0, -1), Window(0.9, 0, 1, false),
              Window(-0.5, 0, -1, false)};
  const std::vector<double> g = SettledCurrentGrid(r, 0.05);
  ASSERT_EQ(g.size(), 6u);
  for (std::size_t k = 0; k < g.size(); ++k) EXPECT_NEAR(g[k], -0.10 + 0.05 * k, 1e-12);
  EXPECT_TRUE(SettledCurrentGrid(RampReading{}, 0.05).empty());
  EXPECT_EQ(FirstSettled(r), &r.points[0]);
  EXPECT_EQ(FirstSettled(RampReading{}), nullptr);
}

TEST(QuasiStaticModels, ARampAgainstAModelPairsItsFoldsAndMeasuresTheAngleOnlyWhereSettled) {
  RampReading r;
  // On the model's paths except at 1 A rising (0.02 rad above); one unsettled window far off.
  r.points = {Window(-1.0, 0.4, 1),       Window(0.0, 0.5, 1),   Window(1.0, -0.38, 1),
              Window(1.5, 3.0, 1, false), Window(0.0, -0.5, -1), Window(-1.0, 0.4, -1)};
  r.folds = {RampFold{.direction = 1, .current_a = 0.75},
             RampFold{.direction = -1, .current_a = -0.55},
             RampFold{.direction = -1, .current_a = -1.5}};
  const RampModelComparison c =
      CompareRampToModel(r, TwoBranches(), {.from_a = -2, .to_a = 2, .jump_rad = 0.15});
  EXPECT_EQ(c.first_direction, 1);
  EXPECT_EQ(c.compared_windows, 5);
  EXPECT_NEAR(c.max_abs_theta_rad, 0.02, 1e-12);
  EXPECT_NEAR(c.rms_theta_rad, 0.02 / std::sqrt(5.0), 1e-12);
  ASSERT_EQ(c.folds.size(), 3u);
  EXPECT_TRUE(c.folds[0].matched);
  EXPECT_NEAR(c.folds[0].model_a, 0.7, 1e-9);
  EXPECT_NEAR(c.folds[0].difference_a, 0.05, 1e-9);
  EXPECT_NEAR(c.folds[1].model_a, -0.5, 1e-9);
  EXPECT_NEAR(c.folds[1].difference_a, -0.05, 1e-9);
  EXPECT_FALSE(c.folds[2].matched);  // the model's one falling fold is taken
  EXPECT_TRUE(c.unmatched_model_folds.empty());
  EXPECT_NEAR(PathAngleAt(c.PathOf(-1), 0.0), -0.5, 1e-12);
  // The ramp's rising fold only: the model's falling fold stays unmatched; a ramp from 2 to −2
  // starts falling, and a model range cut to [0, 2] has no falling fold at −0.5 A.
  r.folds.resize(1);
  const RampModelComparison one = CompareRampToModel(r, TwoBranches(), {.from_a = -2, .to_a = 2});
  ASSERT_EQ(one.unmatched_model_folds.size(), 1u);
  EXPECT_EQ(one.unmatched_model_folds[0].direction, -1);
  const RampModelComparison cut = CompareRampToModel(r, TwoBranches(), {.from_a = 2, .to_a = 0});
  EXPECT_EQ(cut.first_direction, -1);
  EXPECT_EQ(cut.ModelFolds().size(), 0u);
}

TEST(QuasiStaticModels, TwoStatesAreCountedPerClaimWhereBothDirectionsHaveAnAngle) {
  const std::vector<double> up = {0.5, 0.5, kNaN, 0.4, 0.1, 0.0};
  const std::vector<double> down = {-0.5, 0.45, 0.3, 0.35, -0.2, 0.01};
  const std::vector<int> claim = {1, 1, 1, 2, 2, 2};
  const auto c = CountCoexistence(up, down, claim, 0.15);
  ASSERT_EQ(c.size(), 2u);
  EXPECT_EQ(c.at(1).compared, 2);
  EXPECT_EQ(c.at(1).two_states, 1);
  EXPECT_EQ(c.at(1).Share(), 0.5);
  EXPECT_EQ(c.at(2).compared, 3);
  EXPECT_EQ(c.at(2).two_states, 1);
  EXPECT_DOUBLE_EQ(c.at(2).Share(), 1.0 / 3.0);
  EXPECT_EQ(CoexistenceCount{}.Share(), 0.0);
}

TEST(QuasiStaticModels, AWindowOfALogAveragesItsFiniteCurrents) {
  std::vector<double> t, th, i;
  for (int k = 0; k < 10; ++k) {
    t.push_back(k);
    th.push_back(0.1 * k);
    i.push_back(k == 3 ? kNaN : 1.0 + k);
  }
  const SampleWindow w = WindowOf(t, th, i, 2.0, 5.0);
  EXPECT_EQ(w.t_s, (std::vector<double>{2, 3, 4}));
  EXPECT_EQ(w.theta_rad.size(), 3u);
  EXPECT_DOUBLE_EQ(w.mean_current_a, 4.0);  // (3 + 5) / 2
  EXPECT_TRUE(std::isnan(WindowOf(t, th, i, 3.0, 4.0).mean_current_a));
}

TEST(QuasiStaticModels, DecaysMeetTheNearestStableEquilibriumAndItsLargerEigenvalueParts) {
  ModelEquilibria m;
  // Two stable equilibria at 0 A (θ ±0.1), an unstable one at 0.5 A, a node at 1 A (Im 0).
  m.current_a = {0.0, 0.0, 0.5, 1.0};
  m.theta_rad = {0.1, -0.1, 0.0, 0.2};
  m.stable = {1, 1, 0, 1};
  m.re1_per_s = {-1.0, -1.5, 3.0, -2.0};
  m.re2_per_s = {-1.0, -1.5, -3.0, -0.5};
  m.im1_per_s = {2.0, 3.0, 0.0, 0.0};
  m.im2_per_s = {-2.0, -3.0, 0.0, 0.0};
  const DecayComparison c = CompareDecays({{0.01, -0.09, -1.4, 3.3}, {0.6, 0.0, -0.4, 0.1}}, m);
  ASSERT_EQ(c.compared, 2);
  EXPECT_EQ(c.pairs[0].model_theta_rad, -0.1);  // 0 A, the nearer angle
  EXPECT_EQ(c.pairs[0].model_im_per_s, 3.0);
  EXPECT_EQ(c.pairs[1].model_theta_rad, 0.2);  // 1 A: 0.5 A is nearer but unstable
  EXPECT_EQ(c.pairs[1].model_re_per_s, -0.5);
  EXPECT_NEAR(c.rms_re_difference_per_s, 0.1, 1e-12);
  EXPECT_NEAR(c.mean_re_difference_per_s, 0.1, 1e-12);
  EXPECT_NEAR(c.rms_im_difference_per_s, std::sqrt(0.05), 1e-12);
  EXPECT_NEAR(c.rms_frequency_difference_hz, std::sqrt(0.05) / (2 * std::numbers::pi), 1e-12);
  // Relative to Im only where the model's Im > 0 (the first decay: 0.3 / 3).
  EXPECT_NEAR(c.max_relative_frequency_difference, 0.1, 1e-12);
  EXPECT_NEAR(c.rms_relative_frequency_difference, std::sqrt(0.01 / 2), 1e-12);
  const DecayComparison none = CompareDecays({{0.0, 0.0, -1, 1}}, ModelEquilibria{});
  EXPECT_EQ(none.compared, 0);
  EXPECT_TRUE(std::isnan(none.rms_re_difference_per_s));
}

TEST(Claims, TheSignsOfTheCurrentsSelectClaimsOneTwoOrThree) {
  EXPECT_EQ(ClaimOfCurrents(-1.0, -0.5), 1);
  EXPECT_EQ(ClaimOfCurrents(0.0, 0.0), 1);
  EXPECT_EQ(ClaimOfCurrents(1.0, -1.0), 2);
  EXPECT_EQ(ClaimOfCurrents(0.0, 0.3), 2);
  EXPECT_EQ(ClaimOfCurrents(0.2, 1.5), 3);
}

}  // namespace
}  // namespace magpend
