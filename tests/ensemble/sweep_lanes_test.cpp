// Sweeps on the ensemble: the Hermite extremum against closed forms, the per-lane-drive kernel
// against its scalar build and the table-driven kernel, lane independence, and the ensemble
// bifurcation sweep against the SUNDIALS sweep.
#include <cmath>
#include <cstdio>
#include <memory>
#include <numbers>
#include <vector>

#include <gtest/gtest.h>

#include "core/analysis/bifurcation.hpp"
#include "core/ensemble/hermite.hpp"
#include "core/ensemble/kernel.hpp"
#include "core/ensemble/strobe_cells.hpp"
#include "core/ensemble/tangent.hpp"
#include "fits/sigma_fit.hpp"
#include "tests/testing/lane_recorder.hpp"

namespace magpend {
namespace {

constexpr double kPi = std::numbers::pi;

// A cubic is its own Hermite interpolant: the extremum is exact.
TEST(HermiteExtremum, ExactForACubic) {
  // θ = 1 + 3t − t³: a maximum θ = 3 at t = 1, found from a step on [0.4, 1.7].
  const auto th = [](double t) { return 1 + 3 * t - t * t * t; };
  const auto dth = [](double t) { return 3 - 3 * t * t; };
  const double t0 = 0.4, t1 = 1.7, h = t1 - t0;
  double theta = 0, s = 0;
  ASSERT_TRUE(HermiteExtremum(th(t0), dth(t0), th(t1), dth(t1), h, &theta, &s));
  EXPECT_NEAR(theta, 3.0, 1e-14);
  EXPECT_NEAR(t0 + s * h, 1.0, 1e-13);
  // The minimum at t = −1 (θ = −1), from a step on [−1.5, −0.2].
  ASSERT_TRUE(HermiteExtremum(th(-1.5), dth(-1.5), th(-0.2), dth(-0.2), 1.3, &theta, &s));
  EXPECT_NEAR(theta, -1.0, 1e-14);
  EXPECT_NEAR(-1.5 + s * 1.3, -1.0, 1e-13);
  // No sign change of θ̇: no extremum.
  EXPECT_FALSE(HermiteExtremum(th(0.1), dth(0.1), th(0.5), dth(0.5), 0.4, &theta, &s));
}

// On sin t the error of the maximum falls as h⁴ (the interpolant's order), and is below 1e-10 for
// steps of 0.01 wherever the maximum lies in the step.
TEST(HermiteExtremum, FourthOrderOnASine) {
  double previous = 0;
  for (double h : {0.2, 0.1, 0.05}) {
    double worst = 0;
    for (double offset : {0.1, 0.37, 0.5, 0.81}) {
      const double t0 = kPi / 2 - offset * h, t1 = t0 + h;
      double theta = 0;
      ASSERT_TRUE(HermiteExtremum(std::sin(t0), std::cos(t0), std::sin(t1), std::cos(t1), h, &theta,
                                  nullptr));
      worst = std::max(worst, std::abs(theta - 1.0));
    }
    if (previous > 0) {
      EXPECT_GT(previous / worst, 12.0) << h;  // 16 asymptotically
    }
    previous = worst;
  }
  const double h = 0.01, t0 = kPi / 2 - 0.004;
  double theta = 0;
  ASSERT_TRUE(HermiteExtremum(std::sin(t0), std::cos(t0), std::sin(t0 + h), std::cos(t0 + h), h,
                              &theta, nullptr));
  EXPECT_NEAR(theta, 1.0, 1e-10);
}

using test::Params;
using test::Recorder;

std::vector<SweptLaneStart> Starts() {
  std::vector<SweptLaneStart> s;
  for (int i = 0; i < 11; ++i)
    s.push_back({0.2 + 0.15 * i, 0.2 + 0.15 * i, 1.0 + 0.3 * i, i % 2 ? kPi : 0.0, 64 + 40 * i,
                 0.57 - 0.05 * i, 5.0 - 0.3 * i});
  return s;
}

// Lanes with different frequencies, amplitudes, phases and step counts: the vector kernel on
// every target against the scalar build (std::sin, eom::Acceleration) over the first periods.
TEST(SweptLanes, VectorTargetsAgreeWithScalarBuild) {
  for (ModelKind kind : {ModelKind::kCharges, ModelKind::kFitted, ModelKind::kApproximate}) {
    const Pendulum p(kind, Params(kPi / 10), std::make_shared<SineDrive>(1, 1, 1, 0));
    const KernelCoefficients k = KernelCoefficientsFor(p);
    Recorder ref(Starts(), 2);
    RunSweptLanesScalar(k, &ref);
    for (const std::string& target : EnsembleTargets()) {
      ASSERT_TRUE(ForceEnsembleTarget(target));
      Recorder got(Starts(), 2);
      RunSweptLanes(k, &got);
      for (std::size_t c = 0; c < ref.starts_.size(); ++c) {
        ASSERT_EQ(got.strobe_[c].size(), 2u);
        if (!std::isfinite(ref.strobe_[c][1][0])) continue;
        EXPECT_NEAR(got.strobe_[c][0][0], ref.strobe_[c][0][0], 1e-9) << target << " " << c;
        EXPECT_NEAR(got.strobe_[c][0][1], ref.strobe_[c][0][1], 1e-7) << target << " " << c;
      }
    }
    ForceEnsembleTarget("");
  }
}

// The per-lane drive is the same method as the table-driven kernel: one lane's strobe points
// agree with RunStrobeCells at the same frequency and steps (to the vector sine's rounding).
TEST(SweptLanes, AgreeWithTheTableDrivenKernel) {
  const Pendulum p(ModelKind::kFitted, Params(kPi / 10), std::make_shared<SineDrive>(1, 1, 2, 0));
  const KernelCoefficients k = KernelCoefficientsFor(p);
  StrobeCellsOptions o;
  o.transient_periods = 0;
  o.sample_periods = 12;
  o.early_exit = false;
  o.steps_per_period = 256;
  o.max_step_s = 1.0;
  const auto cells = RunStrobeCells(k, 2.0, 0.3, {{0.8, 0.8, {0.57, 5.0}}}, o);
  Recorder got({{0.8, 0.8, 2.0, 0.3, 256, 0.57, 5.0}}, 3);
  RunSweptLanes(k, &got);
  for (int i = 0; i < 3; ++i) {
    EXPECT_NEAR(got.strobe_[0][i][0], cells[0].strobe[i][0], 1e-10 * std::pow(10, 2 * i));
    EXPECT_NEAR(got.strobe_[0][i][1], cells[0].strobe[i][1], 1e-9 * std::pow(10, 2 * i));
  }
}

// A trajectory's numbers do not depend on the lane or the company it runs in.
TEST(SweptLanes, ResultsIndependentOfLane) {
  const Pendulum p(ModelKind::kCharges, Params(kPi / 10), std::make_shared<SineDrive>(1, 1, 1, 0));
  const KernelCoefficients k = KernelCoefficientsFor(p);
  const std::vector<SweptLaneStart> all = Starts();
  Recorder together(all, 5);
  RunSweptLanes(k, &together);
  for (std::size_t c = 0; c < all.size(); c += 3) {
    Recorder alone({all[c]}, 5);
    RunSweptLanes(k, &alone);
    EXPECT_EQ(alone.strobe_[0], together.strobe_[c]) << c;
    EXPECT_EQ(alone.maxima_[0], together.maxima_[c]) << c;
  }
}

// A small sweep on the ensemble and through SUNDIALS value by value (the SUNDIALS sweep, maxima as
// its root finder's events): same classes, and where periodic the same maxima within 1e-6 rad
// (measured: 5e-10 rad with 1 ms RK4 steps against rtol 1e-10).
TEST(EnsembleBifurcation, AgreesWithSundialsSweep) {
  for (bool by_frequency : {true, false}) {
    PendulumSweep sweep;
    sweep.kind = ModelKind::kCharges;
    sweep.parameters = Params(kPi / 10);
    sweep.by_frequency = by_frequency;
    sweep.frequency_hz = 1.8;
    sweep.amplitude_1_a = sweep.amplitude_2_a = 0.03;
    sweep.phase_rad = kPi;
    // Out of phase at small currents, where the response settles on one periodic orbit (claim 6);
    // in phase and at larger currents most values are chaotic or have chaotic transients, where a
    // pointwise comparison measures the chaos, not the integrators.
    BifurcationOptions o;
    o.from = by_frequency ? 1.0 : 0.01;
    o.to = by_frequency ? 6.0 : 0.05;
    o.count = 7;
    o.strobe.transient_periods = 100;
    o.strobe.sample_periods = 24;
    o.lyapunov_periods = 16;
    o.reference_sample = 3;
    o.strobe.solver.rtol = 1e-10;
    o.strobe.solver.atol = 1e-12;
    o.engine.method = StepMethod::kRk4;  // the adaptive engine: adaptive_test.cpp
    const BifurcationResult e = EnsembleBifurcation(sweep, o);
    const SystemAt at = [&](double v) {
      const auto [a1, a2, f] = sweep.At(v);
      return SweptSystem{std::make_shared<Pendulum>(sweep.kind, sweep.parameters,
                                                    std::make_shared<SineDrive>(a1, a2, f, kPi)),
                         1.0 / f};
    };
    const BifurcationResult s = Bifurcation(at, o);
    ASSERT_TRUE(e.ok) << e.message;
    ASSERT_TRUE(s.ok) << s.message;
    ASSERT_EQ(e.branches.size(), 3u);
    int same = 0, compared = 0;
    for (std::size_t b = 0; b < 3; ++b) ASSERT_EQ(e.branches[b].mode, s.branches[b].mode);
    // The fixed branch value by value (the same start state). The chains are compared by the
    // sweep's own reference check below: along a chain a rounding-level difference may pick the
    // other of two coexisting attractors, after which the chains start their values elsewhere.
    {
      const std::size_t b = 0;
      for (std::size_t i = 0; i < e.branches[b].points.size(); ++i) {
        const BifurcationPoint& x = e.branches[b].points[i];
        const BifurcationPoint& y = s.branches[b].points[i];
        ASSERT_TRUE(x.ok && y.ok) << x.message << y.message;
        ++compared;
        if (x.period_code != y.period_code) continue;
        ++same;
        if (x.period_code < 1 || x.period_code > 10) continue;
        ASSERT_EQ(x.maxima_rad.size(), y.maxima_rad.size()) << b << " " << x.value;
        std::vector<double> a = x.maxima_rad, c = y.maxima_rad;
        std::sort(a.begin(), a.end());
        std::sort(c.begin(), c.end());
        for (std::size_t m = 0; m < a.size(); ++m) EXPECT_NEAR(a[m], c[m], 1e-6) << x.value;
        EXPECT_NEAR(x.amplitude_rad, y.amplitude_rad, 1e-6) << x.value;
        if (x.period_code == 1) {
          EXPECT_NEAR(x.lyapunov_per_s, y.lyapunov_per_s, 0.05);
        }
      }
    }
    EXPECT_GE(same, compared - 1) << by_frequency;
    // The reference: 3 values of each branch from the chain's own start state.
    EXPECT_EQ(e.reference.compared, 9);
    EXPECT_GE(e.reference.same_class, 8);
    EXPECT_GT(e.reference.periodic_compared, 0);
    EXPECT_LT(e.reference.max_maxima_difference_rad, 1e-6);
    EXPECT_EQ(e.reference.cycles_closed, e.reference.cycles_checked);
    EXPECT_EQ(e.reference.maxima_agree, e.reference.periodic_compared);
  }
}

// In phase with equal currents θ = 0 is an equilibrium at every Im, exactly. A chain that starts
// on it (or comes to rest on it) stays there without the kick, with λ₁ > 0 where it is unstable
// (Fig 14's increasing branches); with the default kick of 1e-6 rad it leaves wherever it is
// unstable, on both engines.
TEST(EnsembleBifurcation, AChainAtRestOnTheSymmetricEquilibriumIsKickedOffIt) {
  PendulumSweep sweep;
  sweep.parameters = Params(kPi / 10);
  sweep.by_frequency = false;
  sweep.frequency_hz = 1.8;
  BifurcationOptions o;
  o.from = 0.3, o.to = 2.0, o.count = 6;
  o.fixed = false, o.continued_down = false;
  o.initial_state = {0.0, 0.0};
  o.strobe.transient_periods = 100;
  o.strobe.sample_periods = 24;
  o.lyapunov_periods = 16;
  o.reference_sample = 0;
  const auto at_rest_unstable = [](const BifurcationResult& r) {
    int n = 0;
    for (const BifurcationPoint& q : r.branches.front().points)
      n += q.period_code == 0 && q.lyapunov_per_s > 0.02;
    return n;
  };
  o.rest_kick_rad = 0.0;
  const BifurcationResult stays = EnsembleBifurcation(sweep, o);
  ASSERT_TRUE(stays.ok) << stays.message;
  for (const BifurcationPoint& q : stays.branches.front().points)
    EXPECT_EQ(q.period_code, 0) << q.value << " A";
  EXPECT_GE(at_rest_unstable(stays), 3);
  o.rest_kick_rad = 1e-6;
  const BifurcationResult kicked = EnsembleBifurcation(sweep, o);
  ASSERT_TRUE(kicked.ok) << kicked.message;
  EXPECT_EQ(at_rest_unstable(kicked), 0);
  // The SUNDIALS path kicks the same way.
  const SystemAt at = [&](double v) {
    const auto [a1, a2, f] = sweep.At(v);
    return SweptSystem{std::make_shared<Pendulum>(sweep.kind, sweep.parameters,
                                                  std::make_shared<SineDrive>(a1, a2, f, 0.0)),
                       1.0 / f};
  };
  EXPECT_EQ(at_rest_unstable(Bifurcation(at, o)), 0);
  std::printf(
      "chain from rest at 1.8 Hz, Im 0.3-2 A: %d of 6 values at rest with lambda1 > 0 "
      "without the kick, %d with it\n",
      at_rest_unstable(stays), at_rest_unstable(kicked));
}

// The diagram does not depend on the thread count (chains on different workers, lanes shared).
TEST(EnsembleBifurcation, IndependentOfThreads) {
  PendulumSweep sweep;
  sweep.parameters = Params(kPi / 10);
  BifurcationOptions o;
  o.from = 1.0, o.to = 5.0, o.count = 20;
  o.strobe.transient_periods = 40;
  o.strobe.sample_periods = 24;
  o.lyapunov = false;
  o.reference_sample = 0;
  o.threads = 1;
  const BifurcationResult a = EnsembleBifurcation(sweep, o);
  o.threads = 3;
  const BifurcationResult b = EnsembleBifurcation(sweep, o);
  ASSERT_EQ(a.branches.size(), b.branches.size());
  for (std::size_t k = 0; k < a.branches.size(); ++k)
    for (std::size_t i = 0; i < a.branches[k].points.size(); ++i) {
      EXPECT_EQ(a.branches[k].points[i].maxima_rad, b.branches[k].points[i].maxima_rad);
      EXPECT_EQ(a.branches[k].points[i].final_state, b.branches[k].points[i].final_state);
    }
}

}  // namespace
}  // namespace magpend

namespace magpend {
namespace {

// λ on the kernel's steps against SUNDIALS' augmented system from the same state on a periodic
// attractor (two integrations of the same variational equation: they agree to the integrators'
// error), and against the closed form of the damped linear limit.
TEST(LaneLyapunov, AgreesWithSundials) {
  for (ModelKind kind : {ModelKind::kCharges, ModelKind::kFitted}) {
    const double f = 1.8, im = 0.03;
    const Pendulum p(kind, Params(kPi / 10), std::make_shared<SineDrive>(im, im, f, kPi));
    StrobeOptions so;
    so.transient_periods = 200;
    so.sample_periods = 16;
    const StrobeResult st = Stroboscope(p, 1.0 / f, 0.0, {0.57, 5.0}, so);
    ASSERT_TRUE(st.ok);
    const LyapunovResult ref = LyapunovAfterStrobe(p, st, 1.0 / f, 64, IntegratorOptions{});
    ASSERT_TRUE(ref.ok) << ref.message;
    StrobeCellsOptions e = BifurcationOptions::DefaultSweepEngine();
    TangentOptions o;
    o.periods = 64;
    const TangentResult got = LaneLyapunov(
        KernelCoefficientsFor(p),
        {im, im, f, kPi, StepsPerPeriod(f, e), st.final_state[0], st.final_state[1]}, o);
    ASSERT_TRUE(got.ok);
    EXPECT_NEAR(got.exponent_per_s, ref.exponent_per_s, 1e-6) << int(kind);
    EXPECT_NEAR(got.convergence_per_s, ref.convergence_per_s, 1e-6);
    EXPECT_EQ(got.periods, 64);
    EXPECT_LT(got.exponent_per_s, 0.0);
  }
}

// No current, small swings of the approximate model: the linear system θ̈ = −ω0² θ − c θ̇ with
// c = (β + χ Ms)/J, both exponents −c/2 (underdamped). A finite-time estimate over T seconds is
// off by at most ln(κ)/T; and the convergence tolerance extends the accumulation until it is met.
TEST(LaneLyapunov, DampedLinearLimitAndConvergence) {
  const PendulumParameters params = Params(kPi / 10);
  const Pendulum p(ModelKind::kApproximate, params, std::make_shared<SineDrive>(0, 0, 1.0, 0));
  const double c =
      (params.beta_nm_s_per_rad + params.chi_s_per_rad * params.ms_nm) / params.j_kg_m2;
  TangentOptions o;
  o.periods = 400;
  const TangentResult r = LaneLyapunov(KernelCoefficientsFor(p), {0, 0, 1.0, 0, 200, 1e-4, 0}, o);
  ASSERT_TRUE(r.ok);
  EXPECT_NEAR(r.exponent_per_s, -c / 2, 0.01 * c + 2e-3);
  o.periods = 8;
  o.tolerance_per_s = 1e-3;
  o.max_periods = 4000;
  const TangentResult t = LaneLyapunov(KernelCoefficientsFor(p), {0, 0, 1.0, 0, 200, 1e-4, 0}, o);
  ASSERT_TRUE(t.ok);
  EXPECT_TRUE(t.converged);
  EXPECT_LT(t.convergence_per_s, 1e-3);
  EXPECT_GT(t.periods, 8);
  EXPECT_EQ(t.periods % 8, 0);
  EXPECT_NEAR(t.exponent_per_s, -c / 2, 0.01 * c + 2e-3);
}

}  // namespace
}  // namespace magpend
