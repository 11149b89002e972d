// The largest Lyapunov exponent: textbook systems with known exponents through the same code path
// as the pendulum, then the pendulum at a robustly periodic point.
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <memory>
#include <numbers>
#include <vector>

#include <gtest/gtest.h>

#include "core/analysis/lyapunov.hpp"
#include "core/model/pendulum.hpp"
#include "fits/sigma_fit.hpp"

namespace magpend {
namespace {

constexpr double kPi = std::numbers::pi;

struct Lorenz final : OdeSystem {
  double sigma = 10.0, rho = 28.0, beta = 8.0 / 3.0;
  [[nodiscard]] std::size_t Dimension() const override { return 3; }
  void Rhs(double, const double* y, double* d) const override {
    d[0] = sigma * (y[1] - y[0]);
    d[1] = y[0] * (rho - y[2]) - y[1];
    d[2] = y[0] * y[1] - beta * y[2];
  }
  [[nodiscard]] bool HasJacobian() const override { return true; }
  void Jacobian(double, const double* y, double* j) const override {
    const double m[9] = {-sigma, sigma, 0, rho - y[2], -1, -y[0], y[1], y[0], -beta};
    std::memcpy(j, m, sizeof m);
  }
};

// x'' + 2ζω x' + ω² x = 0.
struct LinearOscillator final : OdeSystem {
  double omega = 2.0, zeta = 0.1;
  [[nodiscard]] std::size_t Dimension() const override { return 2; }
  void Rhs(double, const double* y, double* d) const override {
    d[0] = y[1];
    d[1] = -omega * omega * y[0] - 2 * zeta * omega * y[1];
  }
  [[nodiscard]] bool HasJacobian() const override { return true; }
  void Jacobian(double, const double*, double* j) const override {
    j[0] = 0;
    j[1] = 1;
    j[2] = -omega * omega;
    j[3] = -2 * zeta * omega;
  }
};

struct NoJacobian final : OdeSystem {
  [[nodiscard]] std::size_t Dimension() const override { return 1; }
  void Rhs(double, const double* y, double* d) const override { d[0] = -y[0]; }
};

double Seconds(std::chrono::steady_clock::time_point since) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - since).count();
}

TEST(Lyapunov, TheLorenzSystemHasItsPublishedLargestExponent) {
  // λ1 = 0.9056 s⁻¹ (Sprott 2003; Viswanath 1998). A finite-time estimate over T time units
  // fluctuates by roughly 1/√T around it (the local expansion rate has an O(1) variance with a
  // correlation time of O(1)); T = 1000 gives ~0.03, hence the tolerance.
  LyapunovOptions o;
  o.transient_s = 20;
  o.duration_s = 1000;
  o.renormalization_interval_s = 0.5;
  o.solver.rtol = 1e-9;
  o.solver.atol = 1e-10;
  const auto start = std::chrono::steady_clock::now();
  const LyapunovResult r = LargestLyapunovExponent(Lorenz{}, 0.0, {1.0, 1.0, 1.0}, o);
  const double s = Seconds(start);
  ASSERT_TRUE(r.ok) << r.message;
  std::printf(
      "  Lorenz: lambda1 = %.5f /s, first half %.5f, convergence %.2e, %d intervals, %.3f s"
      "\n",
      r.exponent_per_s, r.half_time_estimate_per_s, r.convergence_per_s, r.intervals, s);
  EXPECT_NEAR(r.exponent_per_s, 0.9056, 0.03);
  EXPECT_EQ(r.intervals, 2000);
  EXPECT_LT(r.convergence_per_s, 0.05);
  ASSERT_FALSE(r.running.empty());
  EXPECT_DOUBLE_EQ(r.running.back()[0], 1000.0);
  EXPECT_DOUBLE_EQ(r.running.back()[1], r.exponent_per_s);
  EXPECT_EQ(r.final_state.size(), 3u);
}

TEST(Lyapunov, ADampedLinearOscillatorHasMinusZetaOmega) {
  const LinearOscillator osc;  // eigenvalues −0.2 ± 1.99 i
  LyapunovOptions o;
  o.duration_s = 2000;
  o.renormalization_interval_s = 1.0;
  const LyapunovResult r = LargestLyapunovExponent(osc, 0.0, {1.0, 0.0}, o);
  ASSERT_TRUE(r.ok) << r.message;
  EXPECT_NEAR(r.exponent_per_s, -osc.zeta * osc.omega, 1e-3);
  EXPECT_LT(r.convergence_per_s, 1e-3);
}

TEST(Lyapunov, AnUndampedOscillatorHasZeroExponent) {
  LinearOscillator osc;
  osc.zeta = 0.0;
  LyapunovOptions o;
  o.duration_s = 1000;
  o.renormalization_interval_s = 1.0;
  const LyapunovResult r = LargestLyapunovExponent(osc, 0.0, {1.0, 0.0}, o);
  ASSERT_TRUE(r.ok) << r.message;
  EXPECT_LT(std::abs(r.exponent_per_s), 0.01);
}

TEST(Lyapunov, TheResultDoesNotDependOnTheRenormalizationInterval) {
  // For a linear system the tangent flow is exact whatever the interval; only the bounded
  // transient of ln‖δ‖ differs, which is O(1/duration).
  const LinearOscillator osc;
  LyapunovOptions a, b;
  a.duration_s = b.duration_s = 500;
  a.renormalization_interval_s = 0.25;
  b.renormalization_interval_s = 5.0;
  const LyapunovResult ra = LargestLyapunovExponent(osc, 0.0, {1.0, 0.0}, a);
  const LyapunovResult rb = LargestLyapunovExponent(osc, 0.0, {1.0, 0.0}, b);
  ASSERT_TRUE(ra.ok && rb.ok);
  EXPECT_NEAR(ra.exponent_per_s, rb.exponent_per_s, 1e-8);
}

TEST(Lyapunov, InvalidOptionsOrAMissingJacobianAreRefusedWithAReason) {
  const LinearOscillator osc;
  const auto refused = [&](const LyapunovOptions& o, const char* field) {
    const LyapunovResult r = LargestLyapunovExponent(osc, 0.0, {1.0, 0.0}, o);
    EXPECT_FALSE(r.ok);
    EXPECT_NE(r.message.find(field), std::string::npos) << r.message;
  };
  LyapunovOptions o;
  o.transient_s = -1;
  refused(o, "transient_s");
  o = LyapunovOptions{};
  o.duration_s = 0;
  refused(o, "duration_s");
  o = LyapunovOptions{};
  o.renormalization_interval_s = std::nan("");
  refused(o, "renormalization_interval_s");
  o = LyapunovOptions{};
  o.renormalization_interval_s = 60;  // more than half of duration_s = 100
  refused(o, "renormalization_interval_s");
  o = LyapunovOptions{};
  o.max_running_points = 1;
  refused(o, "max_running_points");
  o = LyapunovOptions{};
  o.solver.atol = -1;
  refused(o, "solver.atol");
  EXPECT_TRUE(LyapunovOptions{}.IsValid(nullptr));

  const LyapunovResult no_jac =
      LargestLyapunovExponent(NoJacobian{}, 0.0, {1.0}, LyapunovOptions{});
  EXPECT_FALSE(no_jac.ok);
  EXPECT_NE(no_jac.message.find("Jacobian"), std::string::npos);
  const LyapunovResult wrong_size = LargestLyapunovExponent(osc, 0.0, {1.0}, LyapunovOptions{});
  EXPECT_FALSE(wrong_size.ok);
  EXPECT_NE(wrong_size.message.find("y0"), std::string::npos);
}

TEST(Lyapunov, RepeatedRunsAreBitIdentical) {
  LyapunovOptions o;
  o.duration_s = 50;
  o.renormalization_interval_s = 0.5;
  const LyapunovResult a = LargestLyapunovExponent(Lorenz{}, 0.0, {1.0, 1.0, 1.0}, o);
  const LyapunovResult b = LargestLyapunovExponent(Lorenz{}, 0.0, {1.0, 1.0, 1.0}, o);
  ASSERT_TRUE(a.ok && b.ok);
  EXPECT_EQ(a.exponent_per_s, b.exponent_per_s);
  EXPECT_EQ(a.half_time_estimate_per_s, b.half_time_estimate_per_s);
  EXPECT_EQ(a.running, b.running);
  EXPECT_EQ(a.final_state, b.final_state);
}

PendulumParameters PendulumAtAlpha(double alpha_rad) {
  PendulumParameters p = PaperParameters();
  p.alpha_rad = alpha_rad;
  p.sigma_nm_per_a = FitSigmaToModel2(p, SigmaFitOptions{}).sigma_nm_per_a;
  return p;
}

LyapunovResult TimedPendulumExponent(double im_a, double f_hz, double phi_rad,
                                     std::array<double, 2> y0, const LyapunovOptions& o,
                                     const char* label) {
  const Pendulum p(ModelKind::kCharges, PendulumAtAlpha(kPi / 10),
                   std::make_shared<SineDrive>(im_a, im_a, f_hz, phi_rad));
  const auto start = std::chrono::steady_clock::now();
  LyapunovResult r = LargestLyapunovExponent(p, 0.0, {y0[0], y0[1]}, o);
  std::printf(
      "  pendulum %s: lambda1 = %.5f /s, first half %.5f, convergence %.2e, %d intervals, "
      "%.3f s\n",
      label, r.exponent_per_s, r.half_time_estimate_per_s, r.convergence_per_s, r.intervals,
      Seconds(start));
  return r;
}

// The robust period-1 point of the Strobe tests (Im = 0.05 A, f = 1 Hz, out of phase).
TEST(Lyapunov, TheOutOfPhasePendulumOnItsPeriodOneOrbitHasANegativeExponent) {
  LyapunovOptions o;
  o.transient_s = 100;
  o.duration_s = 100;
  o.renormalization_interval_s = 0.25;  // T/4
  const LyapunovResult r =
      TimedPendulumExponent(0.05, 1.0, kPi, {0.01, 0.0}, o, "f=1 phi=pi Im=0.05");
  ASSERT_TRUE(r.ok) << r.message;
  EXPECT_LT(r.exponent_per_s, -0.1);
  EXPECT_LT(r.convergence_per_s, 0.1 * std::abs(r.exponent_per_s));
}

// In phase, Im = 1 A, f = 1.35 Hz, α = π/10 from (0.57, 8.14): after 300 periods, λ over the next
// 100 periods was 3.2–3.8 s⁻¹ with ARKODE ERK 8 (rtol 1e-12), ERK 5 (1e-10, 1e-8), CVODE Adams
// (1e-10) and Adams from initial states moved by 1e-6 in θ or θ̇: chaos, robustly.
TEST(Lyapunov, TheInPhasePendulumAtOnePointThreeFiveHertzAndOneAmpereIsChaotic) {
  const double period = 1 / 1.35;
  LyapunovOptions o;
  o.transient_s = 300 * period;
  o.duration_s = 100 * period;
  o.renormalization_interval_s = period / 4;
  o.solver.erk_order = 5;
  const LyapunovResult r =
      TimedPendulumExponent(1.0, 1.35, 0.0, {0.57, 8.14}, o, "f=1.35 phi=0 Im=1");
  ASSERT_TRUE(r.ok) << r.message;
  EXPECT_GT(r.exponent_per_s, 1.0);
}

}  // namespace
}  // namespace magpend
