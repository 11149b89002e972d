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

#include "core/analysis/claims.hpp"
#include "core/analysis/lyapunov.hpp"
#include "core/analysis/lyapunov_data.hpp"
#include "core/analysis/responses.hpp"
#include "core/model/pendulum.hpp"
#include "fits/sigma_fit.hpp"
#include "tests/testing/synthetic_log.hpp"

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

// --- from data alone (LyapunovFromSamples) ------------------------------------------------------

// The Hénon map (a = 1.4, b = 0.3): largest exponent 0.419 per iterate (Sprott, Chaos and
// Time-Series Analysis, 2003, table A.1: 0.41922).
TEST(LyapunovFromData, TheHenonMapHasItsPublishedExponent) {
  std::vector<std::vector<double>> x;
  double u = 0.1, v = 0.1;
  for (int n = 0; n < 6000; ++n) {
    const double un = 1 - 1.4 * u * u + v;
    v = 0.3 * u, u = un;
    if (n >= 100) x.push_back({u, v});
  }
  DataLyapunovOptions o;
  o.horizon_s = 12;
  const DataLyapunovResult r = LyapunovFromSamples(x, 1.0, 1, o);
  ASSERT_TRUE(r.ok) << r.message;
  std::printf("  Henon: %.4f per iterate over [%g, %g], %d pairs, rise %.2f\n", r.exponent_per_s,
              r.fit_from_s, r.fit_to_s, r.pairs, r.rise);
  EXPECT_NEAR(r.exponent_per_s, 0.419, 0.06);
}

// The Lorenz system sampled at 0.02 s for 400 s after a transient: 0.906 s⁻¹ (as the variational
// test above), from the data within 15 %.
TEST(LyapunovFromData, TheLorenzSystemHasItsPublishedExponent) {
  TrajectoryRequest req;
  req.y0 = {1, 1, 1}, req.t_end = 430;
  for (int k = 0; k <= 20000; ++k) req.output_times.push_back(30 + 0.02 * k);
  const TrajectoryResult tr = Integrate(Lorenz{}, req, IntegratorOptions{});
  ASSERT_TRUE(tr.ok()) << tr.message;
  DataLyapunovOptions o;
  o.horizon_s = 3;
  o.exclusion_s = 1;
  const DataLyapunovResult r = LyapunovFromSamples(tr.states, 0.02, 1, o);
  ASSERT_TRUE(r.ok) << r.message;
  std::printf("  Lorenz from data: %.4f /s over [%g, %g] s, %d pairs, rise %.2f\n",
              r.exponent_per_s, r.fit_from_s, r.fit_to_s, r.pairs, r.rise);
  EXPECT_NEAR(r.exponent_per_s, 0.906, 0.15 * 0.906);
}

// Model 1 at Fig 9a's drive, sampled 16 times a period for 300 periods after 300 of transient:
// the exponent from the samples against the variational one over the same stretch (3.2–3.8 s⁻¹),
// within 25 %, and with the samples rounded to the encoder's counts (2π/4000 rad) and θ̇ to
// 0.01 rad/s, still within 30 %.
TEST(LyapunovFromData, ThePendulumsChaosIsSeenInItsSamplesAsByItsVariationalEquation) {
  const double T = 1 / 1.35;
  const Pendulum p(ModelKind::kCharges, PendulumAtAlpha(kPi / 10),
                   std::make_shared<SineDrive>(1.0, 1.0, 1.35, 0.0));
  TrajectoryRequest req;
  req.y0 = {0.57, 8.14}, req.t_end = 600 * T;
  for (int k = 0; k <= 300 * 16; ++k) req.output_times.push_back(300 * T + k * T / 16);
  IntegratorOptions io;
  io.rtol = 1e-9, io.atol = 1e-11;
  const TrajectoryResult tr = Integrate(p, req, io);
  ASSERT_TRUE(tr.ok()) << tr.message;
  LyapunovOptions lo;
  lo.transient_s = 300 * T;
  lo.duration_s = 300 * T;
  lo.renormalization_interval_s = T / 4;
  lo.solver = io;
  const LyapunovResult truth = LargestLyapunovExponent(p, 0.0, {0.57, 8.14}, lo);
  ASSERT_TRUE(truth.ok) << truth.message;
  DataLyapunovOptions o;
  o.horizon_s = 4 * T;
  auto scaled = [](const std::vector<std::vector<double>>& s, double q_theta, double q_v) {
    std::vector<std::vector<double>> x;
    for (const auto& y : s) {
      const double th = q_theta > 0 ? q_theta * std::round(y[0] / q_theta) : y[0];
      const double v = q_v > 0 ? q_v * std::round(y[1] / q_v) : y[1];
      x.push_back({th, v / 10.0});
    }
    return x;
  };
  const DataLyapunovResult clean = LyapunovFromSamples(scaled(tr.states, 0, 0), T / 16, 16, o);
  const DataLyapunovResult coarse =
      LyapunovFromSamples(scaled(tr.states, 2 * kPi / 4000, 0.01), T / 16, 16, o);
  ASSERT_TRUE(clean.ok && coarse.ok) << clean.message << coarse.message;
  std::printf(
      "  pendulum: variational %.3f /s, from samples %.3f, quantised %.3f (fit [%g, %g] s)\n",
      truth.exponent_per_s, clean.exponent_per_s, coarse.exponent_per_s, clean.fit_from_s,
      clean.fit_to_s);
  EXPECT_NEAR(clean.exponent_per_s, truth.exponent_per_s, 0.25 * truth.exponent_per_s);
  EXPECT_NEAR(coarse.exponent_per_s, truth.exponent_per_s, 0.30 * truth.exponent_per_s);
}

// A period-1 response (the out-of-phase point above): the separation does not grow, and the
// estimate stays near zero (below the 0.3 s⁻¹ that a chaotic verdict would need by far).
TEST(LyapunovFromData, APeriodicResponseShowsNoGrowth) {
  const Pendulum p(ModelKind::kCharges, PendulumAtAlpha(kPi / 10),
                   std::make_shared<SineDrive>(0.05, 0.05, 1.0, kPi));
  TrajectoryRequest req;
  req.y0 = {0.01, 0.0}, req.t_end = 300;
  for (int k = 0; k <= 200 * 16; ++k) req.output_times.push_back(100 + k / 16.0);
  const TrajectoryResult tr = Integrate(p, req, IntegratorOptions{});
  ASSERT_TRUE(tr.ok()) << tr.message;
  std::vector<std::vector<double>> x;
  for (const auto& y : tr.states)
    x.push_back({2 * kPi / 4000 * std::round(y[0] / (2 * kPi / 4000)), y[1] / 10.0});
  DataLyapunovOptions o;
  o.horizon_s = 4;
  o.min_distance = 0.005;  // about 3 counts: below it, two states are not told apart
  const DataLyapunovResult r = LyapunovFromSamples(x, 1.0 / 16, 16, o);
  ASSERT_TRUE(r.ok) << r.message;
  std::printf("  period 1: %.4f /s, rise %.2f\n", r.exponent_per_s, r.rise);
  EXPECT_LT(r.rise, 1.0);
  EXPECT_LT(std::abs(r.exponent_per_s), 0.3);
}

TEST(LyapunovFromData, BadInputIsRefusedWithAReason) {
  std::vector<std::vector<double>> x(12, std::vector<double>{1.0});
  DataLyapunovOptions o;
  o.horizon_s = 3;
  EXPECT_NE(LyapunovFromSamples(x, 1.0, 1, o).message.find("too few samples"), std::string::npos);
  o.fit_from = 0.7;
  EXPECT_NE(LyapunovFromSamples(x, 1.0, 1, o).message.find("fit_from"), std::string::npos);
  o.fit_from = 0.1;
  EXPECT_NE(LyapunovFromSamples(x, 0.0, 1, o).message.find("dt_s"), std::string::npos);
  std::vector<std::vector<double>> same(500, std::vector<double>{1.0});
  o.min_distance = -1;
  EXPECT_NE(LyapunovFromSamples(same, 1.0, 1, o).message.find("min_distance"), std::string::npos);
  o.min_distance = 0;
}

// An encoder log of model 1 at Fig 9a's drive (4000 counts, jittered sample times, Savitzky–Golay
// θ̇), analysed as a measurement: its exponent from the logged states within 30 % of the
// variational exponent over the same window, and claim 9 asked for one chaotic attractor holds.
TEST(LyapunovFromData, ALogAnalysedAsAMeasurementCarriesItsExponentAndClaim9) {
  const double T = 1 / 1.35;
  test::SyntheticRun run;
  run.model = ModelKind::kCharges;
  run.truth = PendulumAtAlpha(kPi / 10);
  run.sine = true;
  run.amplitude_1_a = run.amplitude_2_a = 1.0;
  run.frequency_hz = 1.35;
  run.initial_state = {0.57, 8.14};
  run.duration_s = 260 * T;
  const EncoderLog log = test::MakeSyntheticLog(run);
  LogResponseOptions o;
  o.transient_s = 60 * T;
  const LogResponses r = AnalyseLogResponses({log}, {}, o, 1.35, "synthetic");
  ASSERT_TRUE(r.ok) << r.message;
  ASSERT_EQ(r.lambdas.size(), 1u);
  const Pendulum p(ModelKind::kCharges, run.truth,
                   std::make_shared<SineDrive>(1.0, 1.0, 1.35, 0.0));
  LyapunovOptions lo;
  lo.transient_s = 60 * T;
  lo.duration_s = 200 * T;
  lo.renormalization_interval_s = T / 4;
  const LyapunovResult truth = LargestLyapunovExponent(p, 0.0, {0.57, 8.14}, lo);
  ASSERT_TRUE(truth.ok) << truth.message;
  std::printf("  log: %.3f /s from the logged states, variational %.3f /s\n", r.lambdas[0],
              truth.exponent_per_s);
  EXPECT_EQ(r.codes[0], 11);
  EXPECT_NEAR(r.lambdas[0], truth.exponent_per_s, 0.3 * truth.exponent_per_s);
  EXPECT_TRUE(r.summary["responses"][0]["lyapunov_estimate"]["estimated"].get<bool>());
  const auto claims = ResponseClaims({.expected_peaks = {}, .expected_chaotic_attractors = 1},
                                     r.peaks, r.codes, r.lambdas, r.attractors, r.distinct);
  ASSERT_EQ(claims.size(), 1u);
  EXPECT_EQ(claims[0].number, 9);
  EXPECT_EQ(claims[0].verdict, "holds");
  LogResponseOptions off = o;
  off.lyapunov = false;
  const LogResponses q = AnalyseLogResponses({log}, {}, off, 1.35, "synthetic");
  EXPECT_TRUE(std::isnan(q.lambdas[0]));
  EXPECT_EQ(ResponseClaims({.expected_peaks = {}, .expected_chaotic_attractors = 1}, q.peaks,
                           q.codes, q.lambdas, q.attractors, q.distinct)[0]
                .verdict,
            "does not hold");
}

}  // namespace
}  // namespace magpend
