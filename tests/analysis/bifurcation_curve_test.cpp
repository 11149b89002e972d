// Two-parameter continuation of folds and period doublings: the Mathieu equation's first
// period-doubling tongue traced in (δ, ε) against its fourth-order expansion, and the fold curve
// of a hardening Duffing oscillator in (ω, γ) through its cusp, against one-parameter
// continuations at fixed γ.
#include "core/analysis/bifurcation_curve.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <memory>
#include <numbers>

#include <gtest/gtest.h>

#include "core/analysis/periodic_orbit.hpp"
#include "core/analysis/strobe.hpp"
#include "core/model/pendulum.hpp"
#include "fits/sigma_fit.hpp"
#include "tests/testing/oscillators.hpp"

namespace magpend {
namespace {

constexpr double kPi = std::numbers::pi;

// The hardening Duffing oscillator x'' + 0.1 x' + x + x³ = γ cos ωt.
std::shared_ptr<OdeSystem> Duffing(double gamma, double omega) {
  return std::make_shared<test::Forced>(0.1, 1.0, 1.0, gamma, omega);
}

TEST(BifurcationCurve, MathieuTongueBoundariesFollowTheirExpansionInEpsilon) {
  // With t = 2z and q = 2ε, Mathieu's b1 and a1 (Abramowitz & Stegun 20.2.25) give the tongue's
  // edges δ = 1/4 ∓ ε/2 − ε²/8 ± ε³/32 − ε⁴/384 ∓ 11ε⁵/4608 + …: the curve is checked against
  // the fourth order, within twice the fifth-order term.
  const SystemAt2 at = [](double delta, double eps) {
    return SweptSystem{std::make_shared<test::Mathieu>(delta, eps, 1.0), 2 * kPi};
  };
  CurveOptions o;
  o.from = {0.0, 0.04};
  o.to = {0.5, 0.3};
  o.initial_step = 0.005;
  o.max_step = 0.02;
  o.max_points = 100;
  o.tolerance = 1e-10;  // |g| converged well below the bound's 1e-8
  for (int side : {-1, +1}) {
    const double e0 = 0.05;
    const auto edge4 = [side](double e) {
      return 0.25 + side * e / 2 - e * e / 8 - side * e * e * e / 32 - std::pow(e, 4) / 384;
    };
    // A start off the curve: corrected in δ at ε = 0.05.
    const BifurcationCurve c = ContinueBifurcationCurve(at, CurveKind::kPeriodDoubling, 1,
                                                        {edge4(e0) + 1e-3, e0}, {0.0, 0.0}, +1, o);
    ASSERT_TRUE(c.ok) << c.message;
    EXPECT_EQ(c.end_reason, "parameter bound");
    ASSERT_GT(c.points.size(), 10u);
    double worst = 0.0;
    for (const CurvePoint& q : c.points) {
      const double e = q.p[1];
      if (e > o.to[1]) continue;  // the last point lies past the box
      const double err = q.p[0] - edge4(e);
      worst = std::max(worst, std::abs(err) / (2 * 11 * std::pow(e, 5) / 4608 + 1e-8));
      EXPECT_NEAR(q.p[0], edge4(e), 2 * 11 * std::pow(e, 5) / 4608 + 1e-8) << "ε = " << e;
      EXPECT_LT(std::abs(q.test), 1e-6);
    }
    EXPECT_LE(c.points.front().p[1], e0 + 1e-12);
    EXPECT_GT(c.points.back().p[1], 0.3 - 1e-9);
    std::printf(
        "Mathieu %s edge: %zu points over ε = %.3f..%.3f, worst error %.2f of the bound, "
        "%ld shots\n",
        side < 0 ? "lower" : "upper", c.points.size(), c.points.front().p[1], c.points.back().p[1],
        worst, c.shots);
  }
}

// The folds of a one-parameter continuation in ω at fixed γ.
std::vector<double> FoldsAt(double gamma) {
  const SystemAt at = [gamma](double w) { return SweptSystem{Duffing(gamma, w), 2 * kPi / w}; };
  ContinuationOptions o;
  o.from = 0.8, o.to = 3.0;
  o.initial_step = 0.02, o.max_step = 0.05;
  PeriodicOrbit start;
  start.state = {0.0, 0.0};
  const ContinuationResult r = ContinueOrbit(at, 0.8, start, o);
  EXPECT_TRUE(r.ok) << r.message;
  std::vector<double> folds;
  for (const BranchEvent& e : r.events)
    if (e.kind == "fold") folds.push_back(e.parameter);
  std::sort(folds.begin(), folds.end());
  return folds;
}

TEST(BifurcationCurve, DuffingFoldCurvePassesItsCuspAndMeetsTheOneParameterFolds) {
  // x'' + 0.1x' + x + x³ = γ cos ωt: the two folds of the resonance curve at γ = 0.5 are the two
  // ends of one curve in (ω, γ) that turns at a cusp (where the hysteresis loop is born).
  const SystemAt2 at = [](double w, double g) { return SweptSystem{Duffing(g, w), 2 * kPi / w}; };
  const std::vector<double> at05 = FoldsAt(0.5);
  ASSERT_EQ(at05.size(), 2u);
  // The upper fold's orbit, from the one-parameter branch's event.
  const SystemAt one = [](double w) { return SweptSystem{Duffing(0.5, w), 2 * kPi / w}; };
  ContinuationOptions co;
  co.from = at05[1] - 0.05, co.to = at05[1] + 0.05;
  co.initial_step = 0.01, co.max_step = 0.02;
  PeriodicOrbit start;
  start.state = {0.0, 0.0};
  // The small-amplitude orbit at the start of the sweep, continued up to the upper fold.
  ContinuationOptions up = co;
  up.from = 0.8, up.to = 3.0, up.max_step = 0.05, up.initial_step = 0.02;
  const ContinuationResult r = ContinueOrbit(one, 0.8, start, up);
  ASSERT_TRUE(r.ok);
  const BranchEvent* upper = nullptr;
  for (const BranchEvent& e : r.events)
    if (e.kind == "fold" && std::abs(e.parameter - at05[1]) < 1e-6) upper = &e;
  ASSERT_NE(upper, nullptr);

  CurveOptions o;
  o.from = {0.5, 0.01};
  o.to = {3.0, 0.5 + 1e-9};
  o.initial_step = 0.01;
  o.max_step = 0.05;
  o.max_points = 400;
  const BifurcationCurve c = ContinueBifurcationCurve(
      at, CurveKind::kFold, 1, {upper->parameter, 0.5}, upper->orbit.state, -1, o);
  ASSERT_TRUE(c.ok) << c.message;
  EXPECT_EQ(c.end_reason, "parameter bound");
  ASSERT_GT(c.points.size(), 10u);
  // It starts at the upper fold and comes back to γ = 0.5 at the lower one.
  EXPECT_NEAR(c.points.front().p[0], at05[1], 1e-6);
  // The cusp: the lowest γ on the curve.
  const auto cusp = std::min_element(c.points.begin(), c.points.end(),
                                     [](const auto& a, const auto& b) { return a.p[1] < b.p[1]; });
  EXPECT_GT(cusp->p[1], 0.02);
  EXPECT_LT(cusp->p[1], 0.45);
  // The last point has left the box through γ = 0.5: interpolate ω there.
  const CurvePoint& b = c.points.back();
  const CurvePoint& a = c.points[c.points.size() - 2];
  ASSERT_GE(b.p[1], 0.5);
  const double w_end = a.p[0] + (b.p[0] - a.p[0]) * (0.5 - a.p[1]) / (b.p[1] - a.p[1]);
  EXPECT_NEAR(w_end, at05[0], 2e-3) << "the curve's return to γ = 0.5 (linear interpolation)";
  // Against one-parameter continuations at the γ of curve points on both sides of the cusp.
  int compared = 0;
  double worst = 0.0;
  for (std::size_t k : {c.points.size() / 5, 2 * c.points.size() / 5,
                        std::size_t(cusp - c.points.begin()) + 3, 4 * c.points.size() / 5}) {
    if (k >= c.points.size() - 1) continue;
    const CurvePoint& q = c.points[k];
    const std::vector<double> folds = FoldsAt(q.p[1]);
    ASSERT_EQ(folds.size(), 2u) << "γ = " << q.p[1];
    const double near =
        std::abs(folds[0] - q.p[0]) < std::abs(folds[1] - q.p[0]) ? folds[0] : folds[1];
    EXPECT_NEAR(q.p[0], near, 1e-5) << "γ = " << q.p[1];
    worst = std::max(worst, std::abs(q.p[0] - near));
    ++compared;
  }
  EXPECT_GE(compared, 3);
  std::printf(
      "Duffing fold curve: %zu points, cusp near (ω, γ) = (%.4f, %.4f), back at γ = 0.5 "
      "at ω = %.5f (one-parameter %.5f), %d curve points within %.2g of one-parameter "
      "folds, %ld shots\n",
      c.points.size(), cusp->p[0], cusp->p[1], w_end, at05[0], compared, worst, c.shots);
}

TEST(BifurcationCurve, InvalidOptionsAndAStartOffAnyCurveAreReported) {
  const SystemAt2 at = [](double w, double g) { return SweptSystem{Duffing(g, w), 2 * kPi / w}; };
  CurveOptions bad;
  bad.to = {0.0, 1.0};
  EXPECT_FALSE(ContinueBifurcationCurve(at, CurveKind::kFold, 1, {1, 0.5}, {0, 0}, 1, bad).ok);
  CurveOptions o;
  o.from = {0.1, 0.0};
  o.to = {3.0, 1.0};
  const BifurcationCurve c =
      ContinueBifurcationCurve(at, CurveKind::kFold, 11, {1.0, 0.5}, {0.0, 0.0}, 1, o);
  EXPECT_FALSE(c.ok);
  EXPECT_FALSE(c.message.empty());
}

TEST(BifurcationCurve, PendulumPeriodDoublingCurveSeparatesPeriodTwoFromFourInTheBruteForce) {
  // Fig 8a's setup (model 1, α = π/10, in phase): the period-2 orbit doubles at f ≈ 2.3124 Hz at
  // Im = 1 A (README: fig08a_orbits). Its curve is followed up in Im; at the curve's points the
  // brute-force stroboscope (SUNDIALS, a long transient from the orbit) must read period 2 just
  // above the curve's f and period 4 just below it, at Im away from 1 A.
  PendulumParameters params = PaperParameters();
  params.alpha_rad = kPi / 10;
  params.sigma_nm_per_a = FitSigmaToModel2(params, SigmaFitOptions{}).sigma_nm_per_a;
  const SystemAt2 at = [params](double f, double a) {
    return SweptSystem{std::make_shared<Pendulum>(ModelKind::kCharges, params,
                                                  std::make_shared<SineDrive>(a, a, f, 0.0)),
                       1.0 / f};
  };
  CurveOptions o;
  o.from = {2.0, 0.9};
  o.to = {2.6, 1.25};
  o.initial_step = 0.05;
  o.max_step = 0.2;
  o.max_points = 40;
  // A starting guess near the period doubling's strobe point; corrected onto the curve at 1 A.
  const BifurcationCurve c = ContinueBifurcationCurve(at, CurveKind::kPeriodDoubling, 2,
                                                      {2.312, 1.0}, {-0.886, -9.477}, +1, o);
  ASSERT_TRUE(c.ok) << c.message;
  EXPECT_NEAR(c.points.front().p[0], 2.31240, 2e-5) << "the one-parameter doubling at 1 A";
  ASSERT_GT(c.points.size(), 3u);
  StrobeOptions so;
  so.transient_periods = 3000;
  so.sample_periods = 32;
  so.solver.rtol = 1e-9, so.solver.atol = 1e-11;
  int checked = 0;
  for (const CurvePoint& q : c.points) {
    if (q.p[1] < 1.08 || q.p[1] > o.to[1] || checked >= 2) continue;
    const double delta = 2e-3;
    const SweptSystem above = at(q.p[0] + delta, q.p[1]), below = at(q.p[0] - delta, q.p[1]);
    const StrobeResult ra =
        Stroboscope(*above.system, above.drive_period_s, 0.0, {q.state[0], q.state[1]}, so);
    const StrobeResult rb =
        Stroboscope(*below.system, below.drive_period_s, 0.0, {q.state[0], q.state[1]}, so);
    EXPECT_EQ(ra.period_code, 2) << "above the curve at Im = " << q.p[1] << ", f = " << q.p[0];
    EXPECT_EQ(rb.period_code, 4) << "below the curve at Im = " << q.p[1] << ", f = " << q.p[0];
    std::printf(
        "pendulum PD curve at Im = %.4f A: f = %.5f Hz; brute force %+g Hz: period %d, "
        "%+g Hz: period %d\n",
        q.p[1], q.p[0], delta, ra.period_code, -delta, rb.period_code);
    ++checked;
  }
  EXPECT_EQ(checked, 2);
}

}  // namespace
}  // namespace magpend
