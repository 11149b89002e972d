// Periodic orbits by shooting and their continuation: Floquet multipliers of a damped linear
// oscillator against the closed form, the first period-doubling tongue of the Mathieu equation
// against its expansion, the folds of a hardening Duffing oscillator against the jumps of
// brute-force sweeps up and down; branch switching at period doublings down a double-well Duffing
// cascade against a brute-force sweep, and the unstable orbits inside its chaos, each counted once.
#include "core/analysis/periodic_orbit.hpp"

#include <algorithm>
#include <cmath>
#include <complex>
#include <memory>
#include <numbers>

#include <gtest/gtest.h>

#include "core/analysis/bifurcation.hpp"
#include "core/analysis/claims.hpp"
#include "core/analysis/strobe.hpp"
#include "core/model/pendulum.hpp"
#include "fits/sigma_fit.hpp"
#include "tests/testing/oscillators.hpp"

namespace magpend {
namespace {

constexpr double kPi = std::numbers::pi;
using test::Forced;
using test::Mathieu;
// The double-well Duffing cascade's range of γ and a value with a stable period-2 orbit.
constexpr double kCascadeFrom = 0.20, kCascadeTo = 0.30;
constexpr double kPeriodTwoGamma = 0.27;

TEST(PeriodicOrbit, FloquetMultipliersOfADampedLinearOscillatorMatchTheClosedForm) {
  // x'' + 2ζω0 x' + ω0² x = A cos Ωt: M = exp(A_lin T), μ = exp(λ T), λ = −ζω0 ± iω0√(1 − ζ²);
  // the orbit is the steady response X cos(Ωt − φ).
  const double zeta = 0.1, w0 = 2.0, omega = 3.0, amp = 1.0, period = 2 * kPi / omega;
  const Forced sys(2 * zeta * w0, w0 * w0, 0.0, amp, omega);
  // Single shooting, and multiple shooting with 3 nodes per period.
  for (const int nodes : {0, 3}) {
    SCOPED_TRACE("nodes_per_period " + std::to_string(nodes));
    ShootingOptions so;
    so.nodes_per_period = nodes;
    const PeriodicOrbit o = ShootPeriodicOrbit(sys, period, 0.0, 1, {0.3, -0.2}, so);
    ASSERT_TRUE(o.ok) << o.message;
    const double x_amp = amp / std::hypot(w0 * w0 - omega * omega, 2 * zeta * w0 * omega);
    const double phi = std::atan2(2 * zeta * w0 * omega, w0 * w0 - omega * omega);
    EXPECT_NEAR(o.state[0], x_amp * std::cos(phi), 1e-8);
    EXPECT_NEAR(o.state[1], x_amp * omega * std::sin(phi), 1e-8);
    ASSERT_EQ(o.multipliers.size(), 2u);
    const double wd = w0 * std::sqrt(1 - zeta * zeta);
    std::vector<std::complex<double>> expect = {
        std::exp(std::complex<double>(-zeta * w0, wd) * period),
        std::exp(std::complex<double>(-zeta * w0, -wd) * period)};
    std::sort(expect.begin(), expect.end(), [](auto a, auto b) { return a.imag() > b.imag(); });
    double err = 0.0;
    for (int i = 0; i < 2; ++i) err = std::max(err, std::abs(o.multipliers[i] - expect[i]));
    EXPECT_LT(err, 1e-8) << "μ = " << o.multipliers[0] << ", " << o.multipliers[1];
    EXPECT_TRUE(o.stable);
    EXPECT_LT(o.residual, 1e-8);
    EXPECT_LE(o.iterations, 3) << "a linear map: one Newton step, one check";
    EXPECT_EQ(o.period, 1);
    ASSERT_EQ(o.times_s.size(), std::size_t(so.samples_per_period + 1));
    EXPECT_NEAR(o.times_s.back(), period, 1e-12);
    EXPECT_NEAR(o.max_component0, x_amp, 1e-6);
  }
}

TEST(PeriodicOrbit, APeriodTwoRequestOnAPeriodOneOrbitReportsPeriodOne) {
  const Forced sys(0.2, 1.0, 0.0, 1.0, 1.5);
  const PeriodicOrbit o =
      ShootPeriodicOrbit(sys, 2 * kPi / 1.5, 0.0, 2, {0.0, 0.0}, ShootingOptions{});
  ASSERT_TRUE(o.ok) << o.message;
  EXPECT_EQ(o.period, 1);
}

// The two period-doubling points of the trivial orbit along δ from 0.15 to 0.35 (cos t form) or
// from 0.8 to 1.2 (cos 2t form).
std::vector<double> MathieuPdPoints(double eps, double nu, double from, double to) {
  const SystemAt at = [=](double delta) {
    return SweptSystem{std::make_shared<Mathieu>(delta, eps, nu), 2 * kPi / nu};
  };
  ContinuationOptions o;
  o.from = from, o.to = to;
  o.initial_step = 0.005, o.max_step = 0.01;
  o.locate_tolerance = 1e-11;
  PeriodicOrbit start;
  start.state = {0.0, 0.0};
  const ContinuationResult r = ContinueOrbit(at, from, start, o);
  EXPECT_TRUE(r.ok) << r.message;
  EXPECT_EQ(r.end_reason, "parameter bound");
  std::vector<double> pd;
  for (const BranchEvent& e : r.events) {
    EXPECT_EQ(e.kind, "period_doubling") << "at δ = " << e.parameter;
    EXPECT_TRUE(e.located);
    if (e.kind == "period_doubling") pd.push_back(e.parameter);
  }
  // Inside the tongue the trivial orbit is unstable, outside it is neutrally stable.
  for (const BranchPoint& b : r.points) {
    if (pd.size() == 2 && b.parameter > pd[0] + 1e-3 && b.parameter < pd[1] - 1e-3) {
      EXPECT_GT(std::abs(b.orbit.multipliers[0]), 1.0 + 1e-6) << b.parameter;
    }
  }
  return pd;
}

TEST(Continuation, MathieuFirstPeriodDoublingTongueMatchesItsExpansion) {
  // x'' + (δ + ε cos t) x = 0: from Mathieu's a = 1 + q − q²/8 − q³/64, b1 = 1 − q − q²/8 + q³/64
  // (y'' + (a − 2q cos 2z) y = 0) with t = 2z, δ = a/4, q = 2ε: δ = 1/4 ± ε/2 − ε²/8 ∓ ε³/32.
  for (double eps : {0.05, 0.1, 0.2}) {
    const std::vector<double> pd = MathieuPdPoints(eps, 1.0, 0.19 - eps / 2, 0.3 + eps / 2);
    ASSERT_EQ(pd.size(), 2u) << "ε = " << eps;
    std::printf("Mathieu ε = %g: PD at δ = %.10f, %.10f; second-order errors %.3g, %.3g\n", eps,
                pd[0], pd[1], pd[0] - (0.25 - eps / 2 - eps * eps / 8),
                pd[1] - (0.25 + eps / 2 - eps * eps / 8));
    const double lo2 = 0.25 - eps / 2 - eps * eps / 8, hi2 = 0.25 + eps / 2 - eps * eps / 8;
    // Second order: the error is the ε³/32 term.
    EXPECT_NEAR(pd[0], lo2, 1.2 * eps * eps * eps / 32) << "ε = " << eps;
    EXPECT_NEAR(pd[1], hi2, 1.2 * eps * eps * eps / 32) << "ε = " << eps;
    // Third order: the error is the ε⁴/384 term and the shooting tolerance.
    EXPECT_NEAR(pd[0], lo2 + eps * eps * eps / 32, 2 * std::pow(eps, 4) / 384 + 1e-8);
    EXPECT_NEAR(pd[1], hi2 - eps * eps * eps / 32, 2 * std::pow(eps, 4) / 384 + 1e-8);
  }
}

TEST(Continuation, MathieuCosTwoTTongueMatchesTheTextbookOneMinusEpsSquaredOver32) {
  // x'' + (δ + ε cos 2t) x = 0 (Nayfeh & Mook, Nonlinear Oscillations, §5.2): the tongue at δ = 1
  // is δ = 1 ± ε/2 − ε²/32 ∓ ε³/512.
  const double eps = 0.2;
  const std::vector<double> pd = MathieuPdPoints(eps, 2.0, 0.8, 1.2);
  ASSERT_EQ(pd.size(), 2u);
  EXPECT_NEAR(pd[0], 1 - eps / 2 - eps * eps / 32, 1.2 * std::pow(eps, 3) / 512);
  EXPECT_NEAR(pd[1], 1 + eps / 2 - eps * eps / 32, 1.2 * std::pow(eps, 3) / 512);
}

TEST(Continuation, DuffingFoldsMatchTheJumpsOfUpAndDownSweeps) {
  // x'' + 0.1 x' + x + x³ = 0.5 cos ωt: the continued branch folds twice; the up sweep jumps down
  // past the upper fold, the down sweep jumps up past the lower one.
  const auto make = [](double w) {
    return SweptSystem{std::make_shared<Forced>(0.1, 1.0, 1.0, 0.5, w), 2 * kPi / w};
  };
  const SystemAt at = make;
  ContinuationOptions o;
  o.from = 1.0, o.to = 3.0;
  o.initial_step = 0.02, o.max_step = 0.1;
  PeriodicOrbit start;
  start.state = {0.0, 0.0};
  const ContinuationResult r = ContinueOrbit(at, 1.0, start, o);
  ASSERT_TRUE(r.ok) << r.message;
  EXPECT_EQ(r.end_reason, "parameter bound");
  std::vector<double> folds;
  for (const BranchEvent& e : r.events)
    if (e.kind == "fold") folds.push_back(e.parameter);
  ASSERT_EQ(folds.size(), 2u);
  std::sort(folds.begin(), folds.end());
  // Between the folds the middle branch is unstable: some point there has |μ| > 1.
  int unstable = 0;
  for (const BranchPoint& b : r.points) unstable += !b.orbit.stable;
  EXPECT_GT(unstable, 0);

  BifurcationOptions bo;
  bo.from = 1.0, bo.to = 3.0, bo.count = 101;  // step 0.02 rad/s
  bo.fixed = false, bo.lyapunov = false;
  bo.initial_state = {0.0, 0.0};
  bo.strobe.transient_periods = 300;
  bo.strobe.sample_periods = 16;
  bo.strobe.solver.rtol = 1e-10, bo.strobe.solver.atol = 1e-12;
  const BifurcationResult sweep = Bifurcation(at, bo);
  ASSERT_TRUE(sweep.ok) << sweep.message;
  const double step = (bo.to - bo.from) / (bo.count - 1);
  // In increasing order both jumps read large at k, small at k + 1.
  const auto jump = [&](const BifurcationBranch& br) {
    for (std::size_t k = 0; k + 1 < br.points.size(); ++k)
      if (br.points[k].amplitude_rad > 1.6 * br.points[k + 1].amplitude_rad)
        return 0.5 * (br.points[k].value + br.points[k + 1].value);
    return -1.0;
  };
  const double up = jump(sweep.branches[0]), down = jump(sweep.branches[1]);
  EXPECT_EQ(sweep.branches[0].mode, "up");
  EXPECT_NEAR(folds[1], up, step) << "upper fold vs the up sweep's jump";
  EXPECT_NEAR(folds[0], down, step) << "lower fold vs the down sweep's jump";
  RecordProperty("upper_fold", std::to_string(folds[1]));
  RecordProperty("lower_fold", std::to_string(folds[0]));
  std::printf("folds %.6f %.6f, jumps up %.4f down %.4f, step %.3f, shots %ld\n", folds[0],
              folds[1], up, down, step, r.shots);
}

// The double-well Duffing oscillator x'' + δ x' − x + x³ = γ cos ωt (Guckenheimer & Holmes,
// "Nonlinear Oscillations, Dynamical Systems, and Bifurcations of Vector Fields", §2.2), δ = 0.3,
// ω = 1.2: as γ grows the orbit in the right well doubles its period in a cascade.
class DoubleWell final : public OdeSystem {
 public:
  explicit DoubleWell(double gamma) : g_(gamma) {}
  std::size_t Dimension() const override { return 2; }
  void Rhs(double t, const double* y, double* d) const override {
    d[0] = y[1];
    d[1] = g_ * std::cos(kOmega * t) - 0.3 * y[1] + y[0] - y[0] * y[0] * y[0];
  }
  bool HasJacobian() const override { return true; }
  void Jacobian(double, const double* y, double* j) const override {
    j[0] = 0, j[1] = 1, j[2] = 1 - 3 * y[0] * y[0], j[3] = -0.3;
  }
  static constexpr double kOmega = 1.2;

 private:
  double g_;
};

SweptSystem DoubleWellAt(double gamma) {
  return SweptSystem{std::make_shared<DoubleWell>(gamma), 2 * kPi / DoubleWell::kOmega};
}

TEST(Continuation, SwitchingAtPeriodDoublingsFollowsTheDuffingCascadeOfTheBruteForceSweep) {
  const SystemAt at = DoubleWellAt;
  const double from = kCascadeFrom, to = kCascadeTo;
  ContinuationOptions o;
  o.from = from, o.to = to;
  o.initial_step = 0.002, o.max_step = 0.005;
  OrbitSearchOptions so;
  so.max_period = 1;
  const SweptSystem s0 = at(from);
  const OrbitSearchResult found = FindOrbits(*s0.system, s0.drive_period_s, 0.0, {1.0, 0.0}, so);
  ASSERT_TRUE(found.ok && !found.orbits.empty()) << found.message;
  const ContinuationResult one = ContinueOrbit(at, from, found.orbits.front(), o);
  ASSERT_TRUE(one.ok) << one.message;
  const std::vector<CascadeBranch> cascade =
      FollowCascade(at, one, o, CascadeOptions{.levels = 2, .max_switches_per_level = 2});
  // The first period doubling of each level: 1 → 2 on the root, 2 → 4 on the level-1 branch.
  std::vector<double> pd;
  for (const BranchEvent& e : one.events)
    if (e.kind == "period_doubling") {
      pd.push_back(e.parameter);
      break;
    }
  ASSERT_EQ(pd.size(), 1u) << "no period doubling of the period-1 orbit";
  int level_one = -1;
  for (std::size_t k = 0; k < cascade.size(); ++k)
    if (cascade[k].level == 1 && cascade[k].sw.ok) {
      level_one = int(k);
      break;
    }
  ASSERT_GE(level_one, 0) << "no switch onto the period-2 branch";
  const BranchSwitch& two = cascade[std::size_t(level_one)].sw;
  EXPECT_EQ(two.branch.period, 2);
  EXPECT_NEAR(two.parameter, pd[0], 1e-12);
  EXPECT_NEAR(two.multiplier.real(), -1.0, 0.05);
  for (const BranchPoint& b : two.branch.points) {
    EXPECT_EQ(b.orbit.period, 2) << "γ = " << b.parameter;
    if (b.orbit.period != 2) break;
  }
  for (const BranchEvent& e : two.branch.events)
    if (e.kind == "period_doubling") {
      pd.push_back(e.parameter);
      break;
    }
  ASSERT_EQ(pd.size(), 2u) << "no period doubling on the period-2 branch";
  bool four = false;
  for (const CascadeBranch& b : cascade)
    four |= b.level == 2 && b.sw.ok && b.sw.branch.period == 4 && b.sw.branch.points.size() > 3;
  EXPECT_TRUE(four) << "no period-4 branch switched onto";

  // The brute force: up from the same state in steps of 0.001; its period codes change 1 → 2
  // and 2 → 4 within a step of the doublings.
  BifurcationOptions bo;
  bo.from = from, bo.to = to, bo.count = int(std::lround((to - from) / 0.001)) + 1;
  bo.fixed = false, bo.continued_down = false, bo.lyapunov = false;
  bo.initial_state = {1.0, 0.0};
  bo.strobe.transient_periods = 400;
  bo.strobe.sample_periods = 32;
  bo.strobe.tolerance_rad = 1e-4;
  bo.strobe.solver.rtol = 1e-10, bo.strobe.solver.atol = 1e-12;
  const BifurcationResult sweep = Bifurcation(at, bo);
  ASSERT_TRUE(sweep.ok) << sweep.message;
  const double step = (to - from) / (bo.count - 1);
  // The doubling as the sweep reads it: between the last value of code n and the first of code
  // 2n after it (a value right past the doubling may not settle within the transient and read
  // 11: at most one such value between them).
  const auto change = [&](int n) {
    const auto& p = sweep.branches[0].points;
    for (std::size_t j = 1; j < p.size(); ++j) {
      if (p[j].period_code != 2 * n) continue;
      for (std::size_t i = j; i-- > 0 && j - i <= 2;)
        if (p[i].period_code == n) return 0.5 * (p[i].value + p[j].value);
      return -1.0;
    }
    return -1.0;
  };
  const double bf1 = change(1), bf2 = change(2);
  std::printf(
      "Duffing cascade: PD 1→2 at γ = %.6f (brute force %.4f), 2→4 at %.6f (%.4f), "
      "step %.4f, %zu switched branches\n",
      pd[0], bf1, pd[1], bf2, step, cascade.size());
  EXPECT_NEAR(pd[0], bf1, step) << "1 → 2";
  EXPECT_NEAR(pd[1], bf2, step) << "2 → 4";
  RecordProperty("pd_1_2", std::to_string(pd[0]));
  RecordProperty("pd_2_4", std::to_string(pd[1]));
}

TEST(PeriodicOrbit, CyclicShiftsOfOneOrbitAreCountedOnce) {
  // A period-2 orbit of the cascade, shot from each of its strobe points (and from near them):
  // one orbit.
  const SweptSystem s = DoubleWellAt(kPeriodTwoGamma);
  OrbitSearchOptions so;
  so.max_period = 2;
  so.only_period = 2;
  const OrbitSearchResult found = FindOrbits(*s.system, s.drive_period_s, 0.0, {1.0, 0.0}, so);
  ASSERT_TRUE(found.ok) << found.message;
  ASSERT_FALSE(found.orbits.empty());
  const PeriodicOrbit& o = found.orbits.front();
  ASSERT_EQ(o.period, 2);
  ASSERT_EQ(o.strobe.size(), 2u);
  std::vector<OrbitGuess> guesses;
  for (const auto& x : o.strobe) {
    guesses.push_back({2, x, 0.0, 0, {}});
    guesses.push_back({2, {x[0] + 1e-3, x[1] - 1e-3}, 0.0, 0, {}});
  }
  const std::vector<PeriodicOrbit> all =
      OrbitsFromGuesses(*s.system, s.drive_period_s, 0.0, guesses, ShootingOptions{});
  EXPECT_EQ(all.size(), 1u);
}

TEST(PeriodicOrbit, CloseReturnsInsideTheDuffingChaosGiveUnstableOrbitsOfSmallResidual) {
  // γ = 0.3: the chaotic attractor of Guckenheimer & Holmes' Fig 2.2.5.
  const SweptSystem s = DoubleWellAt(0.3);
  OrbitSearchOptions so;
  so.transient_periods = 100;
  so.search_periods = 600;
  so.max_period = 4;
  so.max_guesses = 200;
  so.max_guesses_per_period = 25;
  so.shooting.max_residual = 1e-6;
  const OrbitSearchResult r = FindOrbits(*s.system, s.drive_period_s, 0.0, {1.0, 0.0}, so);
  ASSERT_TRUE(r.ok) << r.message;
  int per[5] = {0, 0, 0, 0, 0};
  for (const PeriodicOrbit& o : r.orbits) {
    ++per[o.period];
    EXPECT_FALSE(o.stable) << "period " << o.period << " at " << o.state[0];
    // Converged: the residual below the absolute bound (not only below the tolerance scaled by
    // ‖M‖, which excuses any residual of a strongly unstable orbit).
    EXPECT_LT(o.residual, so.shooting.max_residual);
    // No two orbits are cyclic shifts of each other.
    for (const PeriodicOrbit& q : r.orbits) {
      if (&q == &o || q.period != o.period) continue;
      for (const auto& x : q.strobe)
        EXPECT_GT(std::hypot(x[0] - o.state[0], x[1] - o.state[1]), 1e-6);
    }
  }
  std::printf("Duffing γ = 0.3: %zu orbits from %zu close returns: periods 1–4: %d %d %d %d\n",
              r.orbits.size(), r.guesses.size(), per[1], per[2], per[3], per[4]);
  EXPECT_GE(per[1], 1);
  EXPECT_GE(r.orbits.size(), 4u);
}

// The continuation with multiple shooting (two nodes per drive period, the nodes and γ the
// unknowns) finds the same doublings and branch switch as with single shooting: 1 → 2 on the
// period-1 branch, then 2 → 4 on the branch switched onto.
TEST(Continuation, MultipleShootingFollowsTheSameDuffingCascade) {
  const SystemAt at = DoubleWellAt;
  std::vector<double> pd[2];
  for (const int nodes : {0, 2}) {
    ContinuationOptions o;
    o.from = kCascadeFrom, o.to = kCascadeTo;
    o.initial_step = 0.002, o.max_step = 0.005;
    o.shooting.nodes_per_period = nodes;
    const SweptSystem s0 = at(kCascadeFrom);
    PeriodicOrbit start =
        ShootPeriodicOrbit(*s0.system, s0.drive_period_s, 0.0, 1, {1.0, 0.0}, o.shooting);
    ASSERT_TRUE(start.ok) << start.message;
    const ContinuationResult one = ContinueOrbit(at, kCascadeFrom, start, o);
    ASSERT_TRUE(one.ok) << one.message;
    const auto first_pd = [](const ContinuationResult& r) {
      for (const BranchEvent& e : r.events)
        if (e.kind == "period_doubling") return &e;
      return static_cast<const BranchEvent*>(nullptr);
    };
    const BranchEvent* e1 = first_pd(one);
    ASSERT_NE(e1, nullptr) << "nodes_per_period " << nodes;
    pd[nodes > 0].push_back(e1->parameter);
    const BranchSwitch two = SwitchAtPeriodDoubling(at, *e1, o, 1e-2);
    ASSERT_TRUE(two.ok) << two.message;
    EXPECT_EQ(two.branch.period, 2);
    const BranchEvent* e2 = first_pd(two.branch);
    ASSERT_NE(e2, nullptr) << "nodes_per_period " << nodes;
    pd[nodes > 0].push_back(e2->parameter);
  }
  std::printf(
      "Duffing cascade, single / multiple shooting: PD 1→2 at %.9f / %.9f, 2→4 at %.9f / "
      "%.9f\n",
      pd[0][0], pd[1][0], pd[0][1], pd[1][1]);
  EXPECT_NEAR(pd[1][0], pd[0][0], 1e-7);
  EXPECT_NEAR(pd[1][1], pd[0][1], 1e-7);
}

// An orbit checked by an integrator other than the one that shot it: CVODE BDF at rtol 1e-12
// carries each strobe point one drive period on to the next within `tolerance`.
void ExpectClosesUnderBdf(const OdeSystem& system, double drive_period_s, const PeriodicOrbit& o,
                          double tolerance) {
  const IntegratorOptions bdf{.method = Method::kCvodeBdf, .rtol = 1e-12, .atol = 1e-13};
  for (int k = 0; k < o.period; ++k) {
    TrajectoryRequest req;
    req.t0 = 0.0;
    req.t_end = drive_period_s;
    req.y0 = o.strobe[std::size_t(k)];
    const TrajectoryResult r = Integrate(system, req, bdf);
    ASSERT_TRUE(r.ok());
    const auto& next = o.strobe[std::size_t((k + 1) % o.period)];
    EXPECT_LT(std::hypot(r.y_final[0] - next[0], r.y_final[1] - next[1]), tolerance)
        << "period " << o.period << ", strobe point " << k;
  }
}

// Multiple shooting inside the same chaos, with periods up to 6: every orbit single shooting
// passes is found again (same strobe point, same multipliers); each is checked by a different
// integrator (CVODE BDF), one period at a time from its strobe points, its small multiplier
// against Liouville's det M, and against its cyclic shifts.
TEST(PeriodicOrbit, MultipleShootingFindsTheDuffingChaosOrbitsOfSingleShootingAgain) {
  const SweptSystem s = DoubleWellAt(0.3);
  OrbitSearchOptions so;
  so.transient_periods = 100;
  so.search_periods = 600;
  so.max_period = 6;
  so.max_guesses = 300;
  so.max_guesses_per_period = 25;
  so.shooting.max_residual = 1e-6;
  so.shooting.max_iterations = 12;
  const OrbitSearchResult single = FindOrbits(*s.system, s.drive_period_s, 0.0, {1.0, 0.0}, so);
  so.shooting.nodes_per_period = 2;
  const OrbitSearchResult multiple = FindOrbits(*s.system, s.drive_period_s, 0.0, {1.0, 0.0}, so);
  ASSERT_TRUE(single.ok && multiple.ok);
  for (const PeriodicOrbit& o : single.orbits) {
    const auto same = std::find_if(multiple.orbits.begin(), multiple.orbits.end(), [&](auto& q) {
      if (q.period != o.period) return false;
      for (const auto& x : q.strobe)
        if (std::hypot(x[0] - o.state[0], x[1] - o.state[1]) < 1e-6) return true;
      return false;
    });
    ASSERT_NE(same, multiple.orbits.end()) << "period " << o.period << " at " << o.state[0];
    EXPECT_NEAR(std::abs(same->multipliers[0]), std::abs(o.multipliers[0]),
                1e-5 * std::abs(o.multipliers[0]));
  }
  double largest = 0.0;
  int per[7] = {};
  for (const PeriodicOrbit& o : multiple.orbits) {
    ++per[o.period];
    ASSERT_EQ(o.strobe.size(), std::size_t(o.period));
    largest = std::max(largest, std::abs(o.multipliers[0]));
    // det M = exp(−0.3 nT) (Liouville, x'' + 0.3 x' + …): the small multiplier from Π det Φ_j.
    const double det = std::exp(-0.3 * o.period * s.drive_period_s);
    EXPECT_NEAR(std::abs(o.multipliers[0] * o.multipliers[1]), det, 1e-6 * det);
    ExpectClosesUnderBdf(*s.system, s.drive_period_s, o, 1e-7);
    for (const PeriodicOrbit& q : multiple.orbits) {
      if (&q == &o || q.period != o.period) continue;
      for (const auto& x : q.strobe)
        EXPECT_GT(std::hypot(x[0] - o.state[0], x[1] - o.state[1]), 1e-6);
    }
  }
  std::printf(
      "Duffing γ = 0.3, periods 1–6: single shooting %zu orbits, multiple %zu (%d %d %d %d "
      "%d %d), largest |μ| %.3g\n",
      single.orbits.size(), multiple.orbits.size(), per[1], per[2], per[3], per[4], per[5], per[6],
      largest);
  EXPECT_GE(per[5] + per[6], 1);
}

// Fig 9a's chaos (model 1, α = π/10, Im = 1 A, f = 1.35 Hz, in phase) is far more unstable: its
// orbits of periods 3–6 have |μ| of 1e4–1e8, so single shooting's residual ‖Pⁿ(x) − x‖, the
// integration error times ‖M‖, never falls below 1e-6 (README: none of 60 guesses per period),
// while multiple shooting, two nodes per period, converges on them; each orbit is checked one
// period at a time from its strobe points by CVODE BDF.
TEST(PeriodicOrbit, MultipleShootingConvergesOnFig9sOrbitsOfPeriodsThreeToSix) {
  PendulumParameters params = PaperParameters();
  params.alpha_rad = kPi / 10;
  params.sigma_nm_per_a = FitSigmaToModel2(params, SigmaFitOptions{}).sigma_nm_per_a;
  const Pendulum p(ModelKind::kCharges, params, std::make_shared<SineDrive>(1.0, 1.0, 1.35, 0.0));
  const double T = 1.0 / 1.35;
  OrbitSearchOptions so;
  so.transient_periods = 100;
  so.search_periods = 200;
  so.max_period = 6;
  so.radius = 0.5;
  so.max_guesses = 200;
  so.max_guesses_per_period = 3;
  so.shooting.max_residual = 1e-6;
  so.shooting.max_iterations = 12;
  so.shooting.solver =
      IntegratorOptions{.method = Method::kArkodeErk, .rtol = 1e-10, .atol = 1e-12};
  const OrbitSearchResult single = FindOrbits(p, T, 0.0, {0.57, 8.14}, so);
  so.shooting.nodes_per_period = 2;
  const OrbitSearchResult multiple = FindOrbits(p, T, 0.0, {0.57, 8.14}, so);
  ASSERT_TRUE(single.ok && multiple.ok);
  for (const PeriodicOrbit& o : single.orbits) EXPECT_LE(o.period, 2);
  int long_periods = 0;
  double largest = 0.0;
  for (const PeriodicOrbit& o : multiple.orbits) {
    if (o.period < 3) continue;
    ++long_periods;
    largest = std::max(largest, std::abs(o.multipliers[0]));
    EXPECT_FALSE(o.stable);
    EXPECT_LT(o.residual, 1e-6);
    ExpectClosesUnderBdf(p, T, o, 1e-6);
  }
  std::printf(
      "Fig 9a: single shooting %zu orbits (periods <= 2), multiple %zu, %d of periods "
      "3-6, largest |mu| %.3g\n",
      single.orbits.size(), multiple.orbits.size(), long_periods, largest);
  EXPECT_GE(long_periods, 2);
  EXPECT_GT(largest, 1e4);
}

// Issue 18's example: at (Im, f, φ, α) = (1 A, 5.85 Hz, 0, π/10) from (0.3, 0) the window after
// 300 periods reads class 11 while λ₁ < 0: the strobe is still contracting (2.6 % per period)
// onto a period-4 orbit. Shooting from the window's last strobe point finds it, stable.
TEST(ClassCheck, ChaosWithANegativeExponentIsASlowlySettlingPeriodFour) {
  PendulumParameters params = PaperParameters();
  params.alpha_rad = kPi / 10;
  params.sigma_nm_per_a = FitSigmaToModel2(params, SigmaFitOptions{}).sigma_nm_per_a;
  const Pendulum p(ModelKind::kCharges, params, std::make_shared<SineDrive>(1.0, 1.0, 5.85, 0.0));
  const double T = 1.0 / 5.85;
  StrobeOptions so;
  so.solver.rtol = 1e-10, so.solver.atol = 1e-12;
  const StrobeResult r = Stroboscope(p, T, 0.0, {0.3, 0.0}, so);
  ASSERT_TRUE(r.ok) << r.message;
  EXPECT_EQ(r.period_code, 11);
  const LyapunovResult l = LyapunovAfterStrobe(p, r, T, 400, so.solver);
  EXPECT_LT(l.exponent_per_s, -0.05);
  const ClassCheck c = CheckClassByShooting(p, T, {r.final_state[0], r.final_state[1]},
                                            r.period_code, l.exponent_per_s, ClassCheckOptions{});
  EXPECT_TRUE(c.candidate);
  EXPECT_TRUE(c.converged) << c.outcome;
  EXPECT_TRUE(c.stable);
  EXPECT_EQ(c.refined_code, 4) << c.outcome;
  EXPECT_NEAR(c.max_multiplier, 0.899, 0.01) << "|μ| per 4 periods (README)";
  // A class that agrees with its exponent is no candidate and is left alone.
  const ClassCheck same = CheckClassByShooting(p, T, {r.final_state[0], r.final_state[1]}, 11, 0.5,
                                               ClassCheckOptions{});
  EXPECT_FALSE(same.candidate);
  EXPECT_EQ(same.refined_code, 11);
  std::printf("5.85 Hz from (0.3, 0): class %d, λ1 = %.4f /s; shooting: %s, |μ| = %.4f\n",
              r.period_code, l.exponent_per_s, c.outcome.c_str(), c.max_multiplier);
}

// Issue 18's check: every value that the brute force calls periodic and robust (λ₁ below
// −kLyapunovZero) has a converged shooting solution of its period with every multiplier inside
// the unit circle. Fig 8a's setup over the period-2 window 2.32–2.66 Hz, both branches.
TEST(ClassCheck, EveryRobustPeriodicValueOfASweepHasAStableOrbitOfItsPeriod) {
  PendulumParameters params = PaperParameters();
  params.alpha_rad = kPi / 10;
  params.sigma_nm_per_a = FitSigmaToModel2(params, SigmaFitOptions{}).sigma_nm_per_a;
  const SystemAt at = [&](double f) {
    return SweptSystem{std::make_shared<Pendulum>(ModelKind::kCharges, params,
                                                  std::make_shared<SineDrive>(1.0, 1.0, f, 0.0)),
                       1.0 / f};
  };
  BifurcationOptions bo;
  bo.from = 2.32, bo.to = 2.66, bo.count = 18;
  bo.continued_down = false;
  bo.lyapunov_periods = 64;
  bo.strobe.transient_periods = 200;
  bo.strobe.sample_periods = 32;
  bo.strobe.solver.rtol = 1e-10, bo.strobe.solver.atol = 1e-12;
  const BifurcationResult sweep = Bifurcation(at, bo);
  ASSERT_TRUE(sweep.ok) << sweep.message;
  ClassCheckOptions co;
  int robust = 0, confirmed = 0;
  for (const BifurcationBranch& b : sweep.branches)
    for (const BifurcationPoint& q : b.points) {
      if (!q.ok || q.period_code < 1 || q.period_code > kMaxOrbitPeriod ||
          !LyapunovAgreesWithPeriod(q.period_code, q.lyapunov_per_s))
        continue;
      ++robust;
      const SweptSystem s = at(q.value);
      const ClassCheck c = ConfirmPeriodicClass(
          *s.system, s.drive_period_s, {q.final_state[0], q.final_state[1]}, q.period_code, co);
      EXPECT_TRUE(c.converged && c.stable) << b.mode << " " << q.value << " Hz: " << c.outcome;
      EXPECT_EQ(c.orbit_period, q.period_code) << b.mode << " " << q.value << " Hz";
      EXPECT_LT(c.max_multiplier, 1.0);
      confirmed += c.converged && c.stable && c.orbit_period == q.period_code;
    }
  std::printf(
      "Fig 8a 2.32-2.66 Hz: %d robust periodic values, %d with a stable orbit of their "
      "period\n",
      robust, confirmed);
  EXPECT_GE(robust, 10);
}

}  // namespace
}  // namespace magpend
