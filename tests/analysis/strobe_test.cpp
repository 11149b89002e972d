// The stroboscopic map and its period classes: closed-form linear oscillators first, then the
// pendulum where its class is robust (docs/model.md §7).
#include <chrono>
#include <cmath>
#include <complex>
#include <cstdio>
#include <memory>
#include <numbers>
#include <vector>

#include <gtest/gtest.h>

#include "core/analysis/strobe.hpp"
#include "core/model/pendulum.hpp"
#include "fits/sigma_fit.hpp"

namespace magpend {
namespace {

constexpr double kPi = std::numbers::pi;

// x'' + c x' + k x = Σ a_i cos(w_i t): a damped linear oscillator under a sum of cosines.
struct ForcedOscillator final : OdeSystem {
  double c = 0.5, k = 4.0;
  std::vector<double> amplitudes, omegas;
  [[nodiscard]] std::size_t Dimension() const override { return 2; }
  void Rhs(double t, const double* y, double* dydt) const override {
    double force = 0.0;
    for (std::size_t i = 0; i < amplitudes.size(); ++i)
      force += amplitudes[i] * std::cos(omegas[i] * t);
    dydt[0] = y[1];
    dydt[1] = force - c * y[1] - k * y[0];
  }
  // The steady response (x, x') at t: Re Σ a_i e^{i w_i t} / (k − w_i² + i c w_i).
  [[nodiscard]] std::array<double, 2> Steady(double t) const {
    std::complex<double> x = 0.0, v = 0.0;
    for (std::size_t i = 0; i < amplitudes.size(); ++i) {
      const double w = omegas[i];
      const std::complex<double> z = amplitudes[i] * std::exp(std::complex<double>(0, w * t)) /
                                     std::complex<double>(k - w * w, c * w);
      x += z;
      v += std::complex<double>(0, w) * z;
    }
    return {x.real(), v.real()};
  }
};

ForcedOscillator Forced(std::vector<double> amplitudes, std::vector<double> omegas) {
  ForcedOscillator o;
  o.amplitudes = std::move(amplitudes);
  o.omegas = std::move(omegas);
  return o;
}

// Damping rate c/2 = 0.25 s⁻¹: 200 periods of 1 s leave e^−50 of the initial transient.
StrobeOptions LinearOptions() {
  StrobeOptions o;
  o.transient_periods = 200;
  o.sample_periods = 32;
  return o;
}

TEST(Strobe, ADampedLinearOscillatorDrivenAtFIsPeriodOne) {
  const double f = 1.0;
  const ForcedOscillator osc = Forced({1.0}, {2 * kPi * f});
  const StrobeResult r = Stroboscope(osc, 1 / f, 0.0, {0.3, -0.2}, LinearOptions());
  ASSERT_TRUE(r.ok) << r.message;
  EXPECT_EQ(r.period_code, 1);
  ASSERT_EQ(r.strobe.size(), 32u);
  for (std::size_t k = 0; k < r.strobe.size(); ++k) {
    const auto exact = osc.Steady(r.strobe_times_s[k]);
    EXPECT_NEAR(r.strobe[k][0], exact[0], 1e-8);
    EXPECT_NEAR(r.strobe[k][1], exact[1], 1e-8);
  }
  const double w = 2 * kPi * f;
  const double amplitude = 1.0 / std::abs(std::complex<double>(osc.k - w * w, osc.c * w));
  EXPECT_NEAR(r.amplitude_rad, amplitude, 1e-6);
  EXPECT_TRUE(r.amplitude_from_events);
  EXPECT_EQ(r.maxima_rad.size(), 32u);  // one maximum per period
  for (double m : r.maxima_rad) EXPECT_NEAR(m, amplitude, 1e-6);
  EXPECT_NEAR(r.t_final_s, 232.0, 1e-12);
}

TEST(Strobe, DenseOutputCoversTheSampledWindowAndContainsTheStrobePoints) {
  const ForcedOscillator osc = Forced({1.0}, {2 * kPi});
  StrobeOptions o = LinearOptions();
  o.samples_per_period = 8;
  const StrobeResult r = Stroboscope(osc, 1.0, 0.0, {0.0, 0.0}, o);
  ASSERT_TRUE(r.ok) << r.message;
  ASSERT_EQ(r.times_s.size(), 32u * 8u);
  EXPECT_NEAR(r.times_s.front(), 200.125, 1e-12);
  EXPECT_DOUBLE_EQ(r.times_s.back(), 232.0);
  for (std::size_t k = 0; k < r.strobe.size(); ++k) {
    EXPECT_EQ(r.times_s[8 * k + 7], r.strobe_times_s[k]);
    EXPECT_EQ(r.states[8 * k + 7], r.strobe[k]);
  }
  // Sampling must not change the strobe points beyond the integrator's tolerance.
  const StrobeResult plain = Stroboscope(osc, 1.0, 0.0, {0.0, 0.0}, LinearOptions());
  ASSERT_TRUE(plain.ok);
  EXPECT_NEAR(r.strobe[5][0], plain.strobe[5][0], 1e-9);
}

TEST(Strobe, AnUndrivenDampedOscillatorIsStill) {
  const ForcedOscillator osc = Forced({}, {});
  const StrobeResult r = Stroboscope(osc, 1.0, 0.0, {0.5, 0.0}, LinearOptions());
  ASSERT_TRUE(r.ok) << r.message;
  EXPECT_EQ(r.period_code, kPeriodStill);
  EXPECT_LT(r.amplitude_rad, 1e-9);  // atol-level noise around rest
}

TEST(Strobe, ForcingAtHalfTheDriveFrequencyIsPeriodTwo) {
  const double f = 1.0;
  const ForcedOscillator osc = Forced({1.0, 1.0}, {2 * kPi * f, kPi * f});
  const StrobeResult r = Stroboscope(osc, 1 / f, 0.0, {0.0, 0.0}, LinearOptions());
  ASSERT_TRUE(r.ok) << r.message;
  EXPECT_EQ(r.period_code, 2);
  EXPECT_LT(r.closure_rad, 1e-7);
}

TEST(Strobe, ForcingAtAThirdOfTheDriveFrequencyIsPeriodThree) {
  const double f = 1.0;
  const ForcedOscillator osc = Forced({1.0, 0.5}, {2 * kPi * f, 2 * kPi * f / 3});
  const StrobeResult r = Stroboscope(osc, 1 / f, 0.0, {0.0, 0.0}, LinearOptions());
  ASSERT_TRUE(r.ok) << r.message;
  EXPECT_EQ(r.period_code, 3);
}

TEST(Strobe, QuasiPeriodicForcingIsClassEleven) {
  const double f = 1.0;
  const ForcedOscillator osc = Forced({1.0, 1.0}, {2 * kPi * f, 2 * kPi * f * std::numbers::sqrt2});
  const StrobeResult r = Stroboscope(osc, 1 / f, 0.0, {0.0, 0.0}, LinearOptions());
  ASSERT_TRUE(r.ok) << r.message;
  EXPECT_EQ(r.period_code, kPeriodChaotic);
  EXPECT_GT(r.closure_rad, 1e-3);  // n = 5 comes closest: 5√2 is 0.07 from an integer
}

TEST(Strobe, InvalidOptionsAreRefusedWithTheFieldNamed) {
  const ForcedOscillator osc = Forced({1.0}, {2 * kPi});
  const auto refused = [&](StrobeOptions o, const char* field) {
    const StrobeResult r = Stroboscope(osc, 1.0, 0.0, {0, 0}, o);
    EXPECT_FALSE(r.ok);
    EXPECT_EQ(r.period_code, kPeriodFailed);
    EXPECT_NE(r.message.find(field), std::string::npos) << r.message;
    std::string why;
    EXPECT_FALSE(o.IsValid(&why));
  };
  StrobeOptions o;
  o.transient_periods = -1;
  refused(o, "transient_periods");
  o = StrobeOptions{};
  o.sample_periods = 10;  // not more than max_period
  refused(o, "sample_periods");
  o = StrobeOptions{};
  o.tolerance_rad = 0;
  refused(o, "tolerance_rad");
  o = StrobeOptions{};
  o.velocity_scale_s = std::nan("");
  refused(o, "velocity_scale_s");
  o = StrobeOptions{};
  o.still_threshold_rad = -1;
  refused(o, "still_threshold_rad");
  o = StrobeOptions{};
  o.max_period = 11;
  refused(o, "max_period");
  o = StrobeOptions{};
  o.samples_per_period = -2;
  refused(o, "samples_per_period");
  o = StrobeOptions{};
  o.solver.rtol = 0;
  refused(o, "solver.rtol");
  EXPECT_TRUE(StrobeOptions{}.IsValid(nullptr));

  const StrobeResult bad_period = Stroboscope(osc, 0.0, 0.0, {0, 0}, StrobeOptions{});
  EXPECT_FALSE(bad_period.ok);
  EXPECT_NE(bad_period.message.find("drive_period_s"), std::string::npos);
}

TEST(Strobe, AFailedIntegrationIsCodeMinusOneWithTheSolversMessage) {
  const ForcedOscillator osc = Forced({1.0}, {2 * kPi});
  StrobeOptions o = LinearOptions();
  o.solver.max_steps = 1;
  const StrobeResult r = Stroboscope(osc, 1.0, 0.0, {0, 0}, o);
  EXPECT_FALSE(r.ok);
  EXPECT_EQ(r.period_code, kPeriodFailed);
  EXPECT_NE(r.message.find("integration failed"), std::string::npos) << r.message;
}

// Synthetic sequences: the rule itself.
std::vector<std::array<double, 2>> Cycle(std::vector<std::array<double, 2>> points, int length) {
  std::vector<std::array<double, 2>> s;
  for (int k = 0; k < length; ++k) s.push_back(points[static_cast<std::size_t>(k) % points.size()]);
  return s;
}

TEST(Period, TheSmallestRepeatingShiftIsReported) {
  const StrobeOptions o;
  for (int n = 1; n <= 10; ++n) {
    std::vector<std::array<double, 2>> pts;
    for (int i = 0; i < n; ++i) pts.push_back({0.1 * (i + 1), -0.5 * i});
    EXPECT_EQ(ClassifyStrobe(Cycle(pts, 64), 1.0, o), n);
  }
  // Twelve distinct points repeat, but above max_period.
  std::vector<std::array<double, 2>> pts;
  for (int i = 0; i < 12; ++i) pts.push_back({0.1 * i, 0.0});
  EXPECT_EQ(ClassifyStrobe(Cycle(pts, 64), 1.0, o), kPeriodChaotic);
}

TEST(Period, PointsCloserThanTheToleranceAreOne) {
  StrobeOptions o;
  o.tolerance_rad = 1e-3;
  // A period-2 orbit whose two points are 5e-4 apart (θ and velocity_scale·θ̇ together) is period 1.
  EXPECT_EQ(ClassifyStrobe(Cycle({{0.2, 1.0}, {0.2003, 1.004}}, 64), 1.0, o), 1);
  EXPECT_EQ(ClassifyStrobe(Cycle({{0.2, 1.0}, {0.2003, 1.04}}, 64), 1.0, o), 2);
}

TEST(Period, ASlowDriftIsNotPeriodOneEvenWhenNeighboursAreClose) {
  std::vector<std::array<double, 2>> s;
  for (int k = 0; k < 64; ++k) s.push_back({0.3 + 5e-4 * k, 0.0});  // neighbours 5e-4 apart
  EXPECT_EQ(ClassifyStrobe(s, 1.0, StrobeOptions{}), kPeriodChaotic);
}

TEST(Period, StillNeedsBothSmallStrobePointsAndSmallAmplitude) {
  const StrobeOptions o;  // threshold 1e-3
  const auto at_rest = Cycle({{1e-4, 0.0}}, 64);
  EXPECT_EQ(ClassifyStrobe(at_rest, 1e-4, o), kPeriodStill);
  EXPECT_EQ(ClassifyStrobe(at_rest, 0.3, o), 1);  // passes θ ≈ 0 at the strobe times but swings
  EXPECT_EQ(ClassifyStrobe(Cycle({{0.2, 0.0}}, 64), 0.0, o), 1);  // at rest away from 0
}

TEST(Period, ANonFiniteStrobePointMatchesNothing) {
  auto s = Cycle({{0.2, 0.0}}, 64);
  s[30][0] = std::nan("");
  EXPECT_EQ(ClassifyStrobe(s, 1.0, StrobeOptions{}), kPeriodChaotic);
}

// The pendulum, model 1, α = π/10, σ fitted to model 2.
PendulumParameters PendulumAtAlpha(double alpha_rad) {
  PendulumParameters p = PaperParameters();
  p.alpha_rad = alpha_rad;
  p.sigma_nm_per_a = FitSigmaToModel2(p, SigmaFitOptions{}).sigma_nm_per_a;
  return p;
}

struct Timed {
  StrobeResult r;
  double seconds;
};

Timed TimedStrobe(const Pendulum& p, double f, std::array<double, 2> y0, const StrobeOptions& o) {
  const auto start = std::chrono::steady_clock::now();
  StrobeResult r = Stroboscope(p, 1 / f, 0.0, y0, o);
  const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return {std::move(r), s};
}

// Out of phase, θ = 0 is forced directly (docs/model.md §7); at 0.05 A and 1 Hz the response is a
// small period-1 swing, the same across tolerance, transient and a perturbed initial state.
// (The brief's point Im = 0.4 A, f = 2 Hz from (0.57, 5.0) is not robust: see the report.)
TEST(Strobe, TheOutOfPhasePendulumAtSmallCurrentIsRobustlyPeriodOne) {
  const double f = 1.0;
  const Pendulum p(ModelKind::kCharges, PendulumAtAlpha(kPi / 10),
                   std::make_shared<SineDrive>(0.05, 0.05, f, kPi));
  StrobeOptions base;  // transient 300, 64 samples, ARKODE ERK 8, rtol 1e-10, atol 1e-12
  StrobeOptions loose = base;
  loose.solver.rtol = 1e-8;
  loose.solver.atol = 1e-10;
  StrobeOptions longer = base;
  longer.transient_periods = 600;
  const std::array<double, 2> y0 = {0.01, 0.0};
  const Timed runs[] = {TimedStrobe(p, f, y0, base), TimedStrobe(p, f, y0, loose),
                        TimedStrobe(p, f, y0, longer), TimedStrobe(p, f, {0.01 + 1e-6, 0.0}, base),
                        TimedStrobe(p, f, {0.01, 1e-6}, base)};
  for (const Timed& t : runs) {
    ASSERT_TRUE(t.r.ok) << t.r.message;
    std::printf(
        "  pendulum f=1 phi=pi Im=0.05: code %d, amplitude %.6f rad, strobe (%.6f, %.6f), "
        "closure %.2e, %.3f s, %ld steps\n",
        t.r.period_code, t.r.amplitude_rad, t.r.strobe.back()[0], t.r.strobe.back()[1],
        t.r.closure_rad, t.seconds, t.r.stats.steps);
  }
  for (const Timed& t : runs) {
    EXPECT_EQ(t.r.period_code, 1);
    // The same orbit, not only the same class.
    EXPECT_NEAR(t.r.amplitude_rad, runs[0].r.amplitude_rad, 1e-7);
    EXPECT_NEAR(t.r.strobe.back()[0], runs[0].r.strobe.back()[0], 1e-7);
  }
}

TEST(Strobe, TheInPhasePendulumAtSmallCurrentIsStill) {
  const Pendulum p(ModelKind::kCharges, PendulumAtAlpha(kPi / 10),
                   std::make_shared<SineDrive>(0.05, 0.05, 1.0, 0.0));
  StrobeOptions o;
  o.transient_periods = 100;
  const StrobeResult r = Stroboscope(p, 1.0, 0.0, {0.01, 0.0}, o);
  ASSERT_TRUE(r.ok) << r.message;
  EXPECT_EQ(r.period_code, kPeriodStill);
  EXPECT_LT(r.amplitude_rad, 1e-6);
}

TEST(Strobe, RepeatedRunsAreBitIdentical) {
  const Pendulum p(ModelKind::kCharges, PendulumAtAlpha(kPi / 10),
                   std::make_shared<SineDrive>(0.4, 0.4, 2.0, kPi));
  StrobeOptions o;
  o.transient_periods = 20;
  o.sample_periods = 16;
  const StrobeResult a = Stroboscope(p, 0.5, 0.0, {0.57, 5.0}, o);
  const StrobeResult b = Stroboscope(p, 0.5, 0.0, {0.57, 5.0}, o);
  ASSERT_TRUE(a.ok && b.ok);
  EXPECT_EQ(a.strobe, b.strobe);
  EXPECT_EQ(a.maxima_rad, b.maxima_rad);
  EXPECT_EQ(a.amplitude_rad, b.amplitude_rad);
}

}  // namespace
}  // namespace magpend
