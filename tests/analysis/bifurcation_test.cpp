// Bifurcation sweeps: maxima by events against closed forms, hysteresis of continued branches,
// and results independent of the thread count.
#include <cmath>
#include <memory>
#include <numbers>

#include <gtest/gtest.h>

#include "core/analysis/bifurcation.hpp"
#include "tests/testing/oscillators.hpp"

namespace magpend {
namespace {

constexpr double kPi = std::numbers::pi;

using test::Forced;

BifurcationOptions Quick() {
  BifurcationOptions o;
  o.count = 12;
  o.strobe.transient_periods = 150;
  o.strobe.sample_periods = 16;
  o.lyapunov_periods = 16;
  o.strobe.solver.rtol = 1e-10;
  o.strobe.solver.atol = 1e-12;
  o.initial_state = {0.0, 0.0};
  return o;
}

TEST(Bifurcation, MaximaOfALinearOscillatorEqualItsSteadyStateAmplitude) {
  const double c = 0.3, k = 4.0, F = 1.0;
  BifurcationOptions o = Quick();
  o.from = 0.1, o.to = 0.6;  // drive frequency in Hz
  o.continued_up = o.continued_down = false;
  o.lyapunov_periods = 64;
  const SystemAt at = [&](double f) {
    return SweptSystem{std::make_shared<Forced>(c, k, 0.0, F, 2 * kPi * f), 1.0 / f};
  };
  const BifurcationResult r = Bifurcation(at, o);
  ASSERT_TRUE(r.ok) << r.message;
  ASSERT_EQ(r.branches.size(), 1u);
  for (const BifurcationPoint& p : r.branches[0].points) {
    const double w = 2 * kPi * p.value;
    const double amplitude = F / std::hypot(k - w * w, c * w);
    ASSERT_TRUE(p.ok) << p.message;
    EXPECT_EQ(p.period_code, 1) << p.value;
    ASSERT_EQ(p.maxima_rad.size(), 16u) << "one maximum per period in the window";
    for (double m : p.maxima_rad) EXPECT_NEAR(m, amplitude, 1e-7 * amplitude) << p.value;
    // Both exponents of this underdamped linear system are −c/2; a finite-time estimate over T
    // seconds is off by at most ln(κ)/T (κ: condition number of the eigenvectors), < 0.005 here.
    EXPECT_NEAR(p.lyapunov_per_s, -c / 2, 0.005);
  }
}

TEST(Bifurcation, ContinuedBranchesOfAHardeningDuffingOscillatorShowHysteresis) {
  // x'' + 0.1 x' + x + x³ = 0.5 cos ωt: between the fold frequencies two stable responses coexist;
  // sweeping up stays on the large one, sweeping down on the small one.
  BifurcationOptions o = Quick();
  o.from = 0.16, o.to = 0.34;  // ω from 1.0 to 2.1 rad/s
  o.count = 10;
  o.fixed = false;
  o.lyapunov = false;
  o.initial_state = {0.0, 0.0};
  const SystemAt at = [](double f) {
    return SweptSystem{std::make_shared<Forced>(0.1, 1.0, 1.0, 0.5, 2 * kPi * f), 1.0 / f};
  };
  const BifurcationResult r = Bifurcation(at, o);
  ASSERT_TRUE(r.ok) << r.message;
  ASSERT_EQ(r.branches.size(), 2u);
  const auto& up = r.branches[0].points;
  const auto& down = r.branches[1].points;
  EXPECT_EQ(r.branches[0].mode, "up");
  int apart = 0;
  for (std::size_t k = 0; k < up.size(); ++k) {
    ASSERT_TRUE(up[k].ok && down[k].ok);
    if (up[k].amplitude_rad > 1.5 * down[k].amplitude_rad) ++apart;
    EXPECT_GE(up[k].amplitude_rad, down[k].amplitude_rad - 1e-6)
        << "the up sweep rides the upper branch";
  }
  EXPECT_GE(apart, 2) << "hysteresis: the branches differ somewhere in the bistable band";
}

TEST(Bifurcation, ResultsDoNotDependOnTheThreadCount) {
  BifurcationOptions o = Quick();
  o.from = 0.16, o.to = 0.34;
  o.count = 6;
  const SystemAt at = [](double f) {
    return SweptSystem{std::make_shared<Forced>(0.1, 1.0, 1.0, 0.5, 2 * kPi * f), 1.0 / f};
  };
  o.threads = 1;
  const BifurcationResult one = Bifurcation(at, o);
  o.threads = 3;
  const BifurcationResult three = Bifurcation(at, o);
  ASSERT_EQ(one.branches.size(), 3u);
  for (std::size_t b = 0; b < 3; ++b)
    for (std::size_t k = 0; k < one.branches[b].points.size(); ++k) {
      EXPECT_EQ(one.branches[b].points[k].maxima_rad, three.branches[b].points[k].maxima_rad);
      EXPECT_EQ(one.branches[b].points[k].lyapunov_per_s,
                three.branches[b].points[k].lyapunov_per_s);
    }
}

TEST(Bifurcation, InvalidOptionsAreReported) {
  BifurcationOptions o;
  o.to = o.from;
  const BifurcationResult r = Bifurcation([](double) { return SweptSystem{}; }, o);
  EXPECT_FALSE(r.ok);
  EXPECT_NE(r.message.find("to must exceed from"), std::string::npos);
}

}  // namespace
}  // namespace magpend
