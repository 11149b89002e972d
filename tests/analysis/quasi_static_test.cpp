// Quasi-static readings (core/analysis/quasi_static): fold currents from a ramp whose jumps are
// known in closed form, a model's quasi-static path through branches that end at known currents,
// and the eigenvalue of a sampled, quantised free decay; then the readings against the models, on
// constructed ramps, paths and equilibria whose answers are known by hand: the angle of a ramp at
// a current, the grid of coexistence, a ramp against a model's paths and folds, the counts of two
// states, a window of a log and free decays against a model's eigenvalues; and the claim the
// currents' signs select.
#include <cmath>
#include <limits>
#include <numbers>
#include <vector>

#include <gtest/gtest.h>

#include "core/analysis/claims.hpp"
#include "core/analysis/quasi_static.hpp"

namespace magpend {
namespace {

constexpr double kQuantum = 2 * std::numbers::pi / 4000;  // one encoder count, rad

// A ramp of I from −2 to 2 A in 40 s and back in 40 s (1 kHz): θ sits on the upper branch 0.5 +
// 0.1 I until I reaches 0.8 A on the way up, then on the lower branch −0.5 + 0.1 I until I falls
// to −0.6 A, then on the upper one again; after each jump it rings (1.7 Hz, decaying at 2 s⁻¹),
// and the angle is quantised to encoder counts.
struct SyntheticRamp {
  std::vector<double> t, theta, current;
};
SyntheticRamp MakeRamp() {
  SyntheticRamp r;
  bool upper = true;
  double jump_t = -1e9, jump_from = 0.0;
  for (int k = 0; k <= 80000; ++k) {
    const double t = k * 1e-3;
    const double i = t <= 40 ? -2.0 + 0.1 * t : 2.0 - 0.1 * (t - 40);
    const bool rising = t <= 40;
    double before = upper ? 0.5 + 0.1 * i : -0.5 + 0.1 * i;
    if (upper && rising && i > 0.8) upper = false, jump_t = t, jump_from = before;
    if (!upper && !rising && i < -0.6) upper = true, jump_t = t, jump_from = before;
    const double branch = upper ? 0.5 + 0.1 * i : -0.5 + 0.1 * i;
    const double tau = t - jump_t;
    const double ring = tau >= 0 && tau < 10 ? (jump_from - branch) * std::exp(-2 * tau) *
                                                   std::cos(2 * std::numbers::pi * 1.7 * tau)
                                             : 0.0;
    r.t.push_back(t);
    r.theta.push_back(std::floor((branch + ring) / kQuantum) * kQuantum);
    r.current.push_back(i);
  }
  return r;
}

TEST(QuasiStatic, FoldCurrentsOfAClosedFormRampAreFoundWithinAWindow) {
  const SyntheticRamp s = MakeRamp();
  const RampReading r = ReadRamp(s.t, s.theta, s.current, RampOptions{});
  ASSERT_EQ(r.folds.size(), 2u);
  // A 0.25 s window spans 0.025 A of the ramp: the fold current is read within one window.
  EXPECT_EQ(r.folds[0].direction, 1);
  EXPECT_NEAR(r.folds[0].current_a, 0.8, 0.03);
  EXPECT_NEAR(r.folds[0].theta_before_rad, 0.58, 0.01);
  EXPECT_NEAR(r.folds[0].theta_after_rad, -0.4, 0.03);
  EXPECT_EQ(r.folds[1].direction, -1);
  EXPECT_NEAR(r.folds[1].current_a, -0.6, 0.03);
  // Settled windows lie on the branch of their direction within a fraction of a count.
  int settled = 0;
  for (const RampPoint& p : r.points) {
    if (!p.settled) continue;
    ++settled;
    const bool upper = p.direction > 0 ? p.current_a < 0.8 : p.current_a < -0.6;
    EXPECT_NEAR(p.theta_rad, (upper ? 0.5 : -0.5) + 0.1 * p.current_a, 0.02)
        << "at " << p.current_a << " A, direction " << p.direction;
  }
  EXPECT_GT(settled, 280);
}

// An upper branch 0.5 + 0.1 I for I < 0.8 A and a lower one −0.5 + 0.1 I for I > −0.6 A, every
// 0.1 A from −2 to 2 A (the model of ModelPathJumpsWhereItsBranchEnds): the rising path jumps after
// 0.7 A, the falling one after −0.5 A.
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

TEST(QuasiStatic, ModelPathJumpsWhereItsBranchEnds) {
  // An upper branch for I < 0.8 A and a lower one for I > −0.6 A (both exist in between).
  const BranchSet b = TwoBranches();
  const QuasiStaticPath up = FollowStableBranch(b, 0.3, 1, 0.15);
  ASSERT_EQ(up.folds.size(), 1u);
  EXPECT_NEAR(up.folds[0].current_a, 0.7, 1e-9);  // the last value before the branch ends
  const QuasiStaticPath down = FollowStableBranch(b, up.theta_rad.back(), -1, 0.15);
  ASSERT_EQ(down.folds.size(), 1u);
  EXPECT_NEAR(down.folds[0].current_a, -0.5, 1e-9);
  EXPECT_NEAR(PathAngleAt(up, 0.0), 0.5, 1e-12);
  EXPECT_NEAR(PathAngleAt(down, 0.0), -0.5, 1e-12);
  EXPECT_TRUE(std::isnan(PathAngleAt(up, 3.0)));
}

TEST(QuasiStatic, FreeDecayGivesItsEigenvalueWithinHalfAPercent) {
  // σ = −2.03 s⁻¹, ω = 10.4 rad/s (the pendulum's linear values at zero current), 0.03 rad, about
  // 20 counts, sampled at 1 kHz with 20 µs jitter-free timing and quantised to counts.
  const double sigma = -2.03, omega = 10.4, eq = 0.3;
  std::vector<double> t, th;
  for (int k = 0; k < 3000; ++k) {
    const double tt = k * 1e-3;
    t.push_back(tt);
    th.push_back(
        std::floor((eq + 0.03 * std::exp(sigma * tt) * std::cos(omega * tt + 0.4)) / kQuantum) *
        kQuantum);
  }
  const DecayFit f = FitFreeDecay(t, th);
  ASSERT_TRUE(f.ok) << f.message;
  EXPECT_NEAR(f.im_per_s, omega, 0.005 * omega);
  EXPECT_NEAR(f.re_per_s, sigma, 0.02 * std::abs(sigma));
  EXPECT_NEAR(f.theta_eq_rad, eq - kQuantum / 2, kQuantum);
  EXPECT_NEAR(f.amplitude_rad, 0.03, 0.002);
  EXPECT_LT(f.rms_residual_rad, kQuantum);
  // Too short to hold 1.5 periods: refused, with the reason.
  const DecayFit short_fit = FitFreeDecay(std::vector<double>(t.begin(), t.begin() + 200),
                                          std::vector<double>(th.begin(), th.begin() + 200));
  EXPECT_FALSE(short_fit.ok);
  EXPECT_NE(short_fit.message.find("crossings"), std::string::npos);
}

// --- the readings against the models

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

RampPoint Window(double current_a, double theta_rad, int direction, bool settled = true) {
  return RampPoint{
      .current_a = current_a, .theta_rad = theta_rad, .direction = direction, .settled = settled};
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
