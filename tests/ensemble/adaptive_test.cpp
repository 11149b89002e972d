// The adaptive sweep kernel (Dormand–Prince 5(4), a step per lane) and its constant-current form
// (RunLanesAdaptive, the basins' engine): against its scalar build, the
// damped linear oscillator's closed form (strobe times hit exactly, extrema on the Hermite
// interpolant), SUNDIALS on driven trajectories, lane independence, the sweeps on it against
// SUNDIALS and against the RK4 engine, and λ on its steps against SUNDIALS' augmented system,
// also for the classic chaotic driven pendulum.
#include <algorithm>
#include <cmath>
#include <memory>
#include <numbers>
#include <vector>

#include <gtest/gtest.h>

#include "core/analysis/bifurcation.hpp"
#include "core/analysis/lyapunov.hpp"
#include "core/analysis/strobe.hpp"
#include "core/ensemble/kernel.hpp"
#include "core/ensemble/strobe_cells.hpp"
#include "core/ensemble/tangent.hpp"
#include "core/solve/integrator.hpp"
#include "fits/sigma_fit.hpp"
#include "tests/testing/lane_recorder.hpp"

namespace magpend {
namespace {

constexpr double kPi = std::numbers::pi;

using test::ChunkRecorder;
using test::Params;
using test::Recorder;

std::vector<SweptLaneStart> Starts() {
  std::vector<SweptLaneStart> s;
  for (int i = 0; i < 11; ++i)
    s.push_back({0.2 + 0.15 * i, 0.2 + 0.15 * i, 1.0 + 0.3 * i, i % 2 ? kPi : 0.0, 0,
                 0.57 - 0.05 * i, 5.0 - 0.3 * i});
  return s;
}

// Every vector target against the scalar build (std:: math, eom::Acceleration, the same controller)
// over two periods of lanes with different frequencies, amplitudes and phases: the vector math
// differs in the last bits, which moves the chosen steps by as much, so the two agree to the
// method's error at rtol 1e-10 (measured: below 1e-9 rad), not bit for bit.
TEST(AdaptiveLanes, VectorTargetsAgreeWithScalarBuild) {
  StepControl c;
  c.rtol = 1e-10;
  c.atol = 1e-10;
  for (ModelKind kind : {ModelKind::kCharges, ModelKind::kFitted, ModelKind::kApproximate}) {
    const Pendulum p(kind, Params(kPi / 10), std::make_shared<SineDrive>(1, 1, 1, 0));
    const KernelCoefficients k = KernelCoefficientsFor(p);
    Recorder ref(Starts(), 2);
    StepCounts scalar_counts;
    RunSweptLanesAdaptiveScalar(k, c, &ref, &scalar_counts);
    for (const std::string& target : EnsembleTargets()) {
      ASSERT_TRUE(ForceEnsembleTarget(target));
      Recorder got(Starts(), 2);
      StepCounts counts;
      RunSweptLanesAdaptive(k, c, &got, &counts);
      EXPECT_NEAR(counts.accepted, scalar_counts.accepted, 0.01 * scalar_counts.accepted);
      for (std::size_t i = 0; i < ref.starts_.size(); ++i) {
        ASSERT_EQ(got.strobe_[i].size(), 2u);
        // Model hb's cubic restoring torque lets large swings run away (both builds: NaN).
        if (!std::isfinite(ref.strobe_[i][1][0])) continue;
        for (int q = 0; q < 2; ++q) {
          EXPECT_NEAR(got.strobe_[i][q][0], ref.strobe_[i][q][0], 1e-7) << target << " " << i;
          EXPECT_NEAR(got.strobe_[i][q][1], ref.strobe_[i][q][1], 1e-6) << target << " " << i;
        }
        ASSERT_EQ(got.maxima_[i].size(), ref.maxima_[i].size()) << target << " " << i;
        for (std::size_t m = 0; m < ref.maxima_[i].size(); ++m)
          EXPECT_NEAR(got.maxima_[i][m], ref.maxima_[i][m], 1e-7) << target << " " << i;
      }
    }
    ForceEnsembleTarget("");
  }
}

// No current and swings of 1e-6 rad (the cubic term of model hb is then 2e-13 of the linear
// one): θ̈ = −ω0² θ − c θ̇, whose closed form the strobe points follow at every t = kT to 1e-9 of
// the amplitude (a strobe time off by δt would be off by ω0 δt of the amplitude: the steps end on
// kT), and whose extrema, found on accepted steps' Hermite interpolants, match the closed form's
// (the zeros of θ̇) to 1e-7 of the amplitude. The period T = 1/0.37 s is no multiple of any step.
TEST(AdaptiveLanes, DampedLinearOscillatorClosedForm) {
  const PendulumParameters params = Params(kPi / 10);
  const Pendulum p(ModelKind::kApproximate, params, std::make_shared<SineDrive>(0, 0, 1, 0));
  const double c =
      (params.beta_nm_s_per_rad + params.chi_s_per_rad * params.ms_nm) / params.j_kg_m2;
  const double w0_2 = (params.c_nm_per_rad + params.gamma_nm) / params.j_kg_m2;
  const double wd = std::sqrt(w0_2 - 0.25 * c * c);
  ASSERT_GT(w0_2, 0.25 * c * c);  // underdamped
  const double th0 = 1e-6, v0 = 3e-6, f = 0.37;
  const double bq = (v0 + 0.5 * c * th0) / wd;
  const auto theta = [&](double t) {
    return std::exp(-0.5 * c * t) * (th0 * std::cos(wd * t) + bq * std::sin(wd * t));
  };
  const auto velocity = [&](double t) {
    return std::exp(-0.5 * c * t) * ((bq * wd - 0.5 * c * th0) * std::cos(wd * t) -
                                     (th0 * wd + 0.5 * c * bq) * std::sin(wd * t));
  };
  StepControl sc;
  sc.rtol = 1e-11;
  sc.atol = 1e-19;
  const int periods = 12;
  Recorder got({{0, 0, f, 0, 0, th0, v0}}, periods);
  RunSweptLanesAdaptive(KernelCoefficientsFor(p), sc, &got);
  ASSERT_EQ(got.strobe_[0].size(), std::size_t(periods));
  for (int q = 1; q <= periods; ++q) {
    const double t = q / f;
    EXPECT_NEAR(got.strobe_[0][q - 1][0], theta(t), 1e-9 * th0) << q;
    EXPECT_NEAR(got.strobe_[0][q - 1][1], velocity(t), 1e-9 * wd * th0) << q;
  }
  // The closed form's extrema in order: θ̇ = 0 by bisection between sign changes on a fine grid.
  std::vector<double> extrema;
  const double t_end = periods / f, dt = 1e-3;
  for (double t = 0; t + dt <= t_end; t += dt) {
    if ((velocity(t) > 0) == (velocity(t + dt) > 0)) continue;
    double a = t, b = t + dt;
    for (int i = 0; i < 60; ++i) {
      const double m = 0.5 * (a + b);
      ((velocity(m) > 0) == (velocity(a) > 0) ? a : b) = m;
    }
    extrema.push_back(theta(0.5 * (a + b)));
  }
  std::vector<double> maxima, minima;
  for (double e : extrema) (e > 0 ? maxima : minima).push_back(e);
  ASSERT_EQ(got.maxima_[0].size(), maxima.size());
  ASSERT_EQ(got.minima_[0].size(), minima.size());
  for (std::size_t i = 0; i < maxima.size(); ++i)
    EXPECT_NEAR(got.maxima_[0][i], maxima[i], 1e-7 * th0) << i;
  for (std::size_t i = 0; i < minima.size(); ++i)
    EXPECT_NEAR(got.minima_[0][i], minima[i], 1e-7 * th0) << i;
}

// Driven trajectories of models 1 and 2 (small currents out of phase, and 2 A in phase at 2.5 and
// 0.5 Hz, where the coils' torque peaks make the controller shrink its steps) against SUNDIALS at
// rtol 1e-12 over two periods (a third can pass close to a separatrix, where 1e-9 rad grows to
// 1e-4): within 1e-4 rad at rtol 1e-8 (measured: 2.2e-5 rad at worst, model 2 at 0.5 Hz; RK4 at
// 1 ms: 4.4e-4 rad there) and within 1e-7 rad at rtol 1e-11 (measured 2e-8 rad), the sum of the
// errors falling by more than 100 between the two.
TEST(AdaptiveLanes, AgreesWithSundials) {
  for (ModelKind kind : {ModelKind::kCharges, ModelKind::kFitted}) {
    const PendulumParameters params = Params(kPi / 10);
    const std::vector<SweptLaneStart> starts = {{0.03, 0.03, 1.8, kPi, 0, 0.57, 5.0},
                                                {2.0, 2.0, 2.5, 0.0, 0, 0.3, -2.0},
                                                {2.0, 2.0, 0.5, 0.0, 0, 0.57, 5.0}};
    double error_sum[2] = {0, 0};
    for (int t = 0; t < 2; ++t) {
      StepControl sc;
      sc.rtol = sc.atol = t == 0 ? 1e-8 : 1e-11;
      const double tolerance = t == 0 ? 1e-4 : 1e-7;
      const Pendulum proto(kind, params, std::make_shared<SineDrive>(1, 1, 1, 0));
      Recorder got(starts, 2);
      RunSweptLanesAdaptive(KernelCoefficientsFor(proto), sc, &got);
      for (std::size_t i = 0; i < starts.size(); ++i) {
        const SweptLaneStart& s = starts[i];
        const Pendulum p(
            kind, params,
            std::make_shared<SineDrive>(s.amplitude_1, s.amplitude_2, s.frequency_hz, s.phase_rad));
        IntegratorOptions io;
        io.rtol = 1e-12;
        io.atol = 1e-14;
        TrajectoryRequest req;
        req.y0 = {s.theta, s.velocity};
        req.t_end = 2 / s.frequency_hz;
        for (int q = 1; q <= 2; ++q) req.output_times.push_back(q / s.frequency_hz);
        const TrajectoryResult tr = Integrate(p, req, io);
        ASSERT_TRUE(tr.ok());
        for (int q = 0; q < 2; ++q) {
          EXPECT_NEAR(got.strobe_[i][q][0], tr.states[q][0], tolerance) << int(kind) << " " << i;
          EXPECT_NEAR(got.strobe_[i][q][1], tr.states[q][1], 20 * tolerance)
              << int(kind) << " " << i;
          error_sum[t] += std::abs(got.strobe_[i][q][0] - tr.states[q][0]);
        }
      }
    }
    EXPECT_LT(error_sum[1], 0.01 * error_sum[0]) << int(kind);
  }
}

// A trajectory's numbers do not depend on the lane or the company it runs in.
// --- constant currents (RunLanesAdaptive)
// ---------------------------------------------------------

std::vector<LaneStart> ConstantStarts() {
  std::vector<LaneStart> s;
  for (int i = 0; i < 11; ++i)
    s.push_back({i % 3 == 0 ? -1.0 : 1.0, i % 2 ? -1.0 : 1.0, -2.5 + 0.5 * i, 8.0 - 1.5 * i});
  return s;
}

// Every vector target against the scalar build over 20 report intervals of 0.1 s: the same
// controller on the same states, so they agree to the method's error at rtol 1e-10 (not bit for
// bit, as for the sine drives above).
TEST(AdaptiveConstantLanes, VectorTargetsAgreeWithScalarBuild) {
  StepControl c;
  c.rtol = 1e-10;
  c.atol = 1e-10;
  for (ModelKind kind : {ModelKind::kCharges, ModelKind::kFitted, ModelKind::kApproximate}) {
    const Pendulum p(kind, Params(kPi / 6), std::make_shared<ConstantDrive>(Currents{1, 1}));
    const KernelCoefficients k = KernelCoefficientsFor(p);
    ChunkRecorder ref(ConstantStarts(), 20);
    StepCounts scalar_counts;
    RunLanesAdaptiveScalar(k, c, 0.1, &ref, &scalar_counts);
    EXPECT_GT(scalar_counts.accepted, 0);
    for (const std::string& target : EnsembleTargets()) {
      ASSERT_TRUE(ForceEnsembleTarget(target));
      ChunkRecorder got(ConstantStarts(), 20);
      StepCounts counts;
      RunLanesAdaptive(k, c, 0.1, &got, &counts);
      EXPECT_NEAR(counts.accepted, scalar_counts.accepted, 0.01 * scalar_counts.accepted);
      for (std::size_t i = 0; i < ref.starts_.size(); ++i) {
        ASSERT_EQ(got.states_[i].size(), 20u);
        if (!std::isfinite(ref.states_[i][19][0])) continue;  // model hb's runaway swings
        for (int q = 0; q < 20; ++q) {
          EXPECT_NEAR(got.states_[i][q][0], ref.states_[i][q][0], 1e-7) << target << " " << i;
          EXPECT_NEAR(got.states_[i][q][1], ref.states_[i][q][1], 1e-6) << target << " " << i;
        }
      }
    }
    ForceEnsembleTarget("");
  }
}

// No current and swings of 1e-6 rad: the damped linear oscillator's closed form at every report
// time k·Δ (Δ = 0.137 s, no multiple of any step), to 1e-9 of the amplitude: the reports fall on
// step ends exactly.
TEST(AdaptiveConstantLanes, DampedLinearOscillatorClosedForm) {
  const PendulumParameters params = Params(kPi / 10);
  const Pendulum p(ModelKind::kApproximate, params, std::make_shared<ConstantDrive>(Currents{}));
  const double c =
      (params.beta_nm_s_per_rad + params.chi_s_per_rad * params.ms_nm) / params.j_kg_m2;
  const double w0_2 = (params.c_nm_per_rad + params.gamma_nm) / params.j_kg_m2;
  const double wd = std::sqrt(w0_2 - 0.25 * c * c);
  const double th0 = 1e-6, v0 = 3e-6, interval = 0.137;
  const double bq = (v0 + 0.5 * c * th0) / wd;
  const auto theta = [&](double t) {
    return std::exp(-0.5 * c * t) * (th0 * std::cos(wd * t) + bq * std::sin(wd * t));
  };
  StepControl sc;
  sc.rtol = 1e-11;
  sc.atol = 1e-19;
  const int chunks = 30;
  ChunkRecorder got({{0, 0, th0, v0}}, chunks);
  RunLanesAdaptive(KernelCoefficientsFor(p), sc, interval, &got);
  ASSERT_EQ(got.states_[0].size(), std::size_t(chunks));
  for (int q = 1; q <= chunks; ++q)
    EXPECT_NEAR(got.states_[0][q - 1][0], theta(q * interval), 1e-9 * th0) << q;
}

// Trajectories through the coils under constant currents (I1 = −I2 and I1 = I2, both models)
// against SUNDIALS at rtol 1e-12 at each report time over 3 s: within 1e-4 rad at rtol 1e-8 and
// within 1e-7 rad at rtol 1e-11 (measured: 1.3e-5 and 2.4e-8 rad at worst, model 1 at I1 = I2),
// the sum of the errors falling by more than 100 between the two.
TEST(AdaptiveConstantLanes, AgreesWithSundials) {
  for (ModelKind kind : {ModelKind::kCharges, ModelKind::kFitted}) {
    for (const Currents currents : {Currents{-1, 1}, Currents{1, 1}}) {
      const Pendulum p(kind, Params(kPi / 6), std::make_shared<ConstantDrive>(currents));
      std::vector<LaneStart> starts;
      for (int i = 0; i < 6; ++i)
        starts.push_back({currents.i1_a, currents.i2_a, -2.0 + 0.8 * i, 9.0 - 3.0 * i});
      std::vector<TrajectoryResult> reference;
      for (const LaneStart& s : starts) {
        IntegratorOptions io;
        io.rtol = 1e-12;
        io.atol = 1e-14;
        TrajectoryRequest req;
        req.y0 = {s.theta, s.velocity};
        req.t_end = 3.0;
        for (int q = 1; q <= 30; ++q) req.output_times.push_back(0.1 * q);
        req.output_times.back() = req.t_end;
        reference.push_back(Integrate(p, req, io));
        ASSERT_TRUE(reference.back().ok()) << reference.back().message;
        ASSERT_EQ(reference.back().states.size(), 30u);
      }
      double error_sum[2] = {0, 0};
      for (int t = 0; t < 2; ++t) {
        StepControl c;
        c.rtol = c.atol = t == 0 ? 1e-8 : 1e-11;
        const double tolerance = t == 0 ? 1e-4 : 1e-7;
        ChunkRecorder got(starts, 30);
        RunLanesAdaptive(KernelCoefficientsFor(p), c, 0.1, &got);
        for (std::size_t i = 0; i < starts.size(); ++i) {
          for (int q = 0; q < 30; ++q) {
            const auto& r = reference[i].states[q];
            EXPECT_NEAR(got.states_[i][q][0], r[0], tolerance) << i << " " << q;
            EXPECT_NEAR(got.states_[i][q][1], r[1], 20 * tolerance) << i << " " << q;
            error_sum[t] += std::abs(got.states_[i][q][0] - r[0]);
          }
        }
      }
      EXPECT_LT(error_sum[1], 0.01 * error_sum[0]) << int(kind) << " " << currents.i1_a;
    }
  }
}

TEST(AdaptiveLanes, ResultsIndependentOfLane) {
  const Pendulum p(ModelKind::kCharges, Params(kPi / 10), std::make_shared<SineDrive>(1, 1, 1, 0));
  const KernelCoefficients k = KernelCoefficientsFor(p);
  const std::vector<SweptLaneStart> all = Starts();
  Recorder together(all, 4);
  RunSweptLanesAdaptive(k, StepControl{}, &together);
  for (std::size_t c = 0; c < all.size(); c += 3) {
    Recorder alone({all[c]}, 4);
    RunSweptLanesAdaptive(k, StepControl{}, &alone);
    EXPECT_EQ(alone.strobe_[0], together.strobe_[c]) << c;
    EXPECT_EQ(alone.maxima_[0], together.maxima_[c]) << c;
  }
}

// The period maps' cells on the adaptive method (RunStrobeCells with dopri5, every lane the same
// drive) are the swept lanes' trajectories: the same strobe points bit for bit.
TEST(AdaptiveLanes, StrobeCellsAreSweptLanes) {
  const Pendulum p(ModelKind::kFitted, Params(kPi / 10), std::make_shared<SineDrive>(1, 1, 2, 0));
  const KernelCoefficients k = KernelCoefficientsFor(p);
  StrobeCellsOptions o;
  o.method = StepMethod::kDopri5;
  o.transient_periods = 0;
  o.sample_periods = 12;
  o.early_exit = false;
  StepCounts counts;
  const auto cells =
      RunStrobeCells(k, 2.0, 0.3, {{0.8, 0.8, {0.57, 5.0}}, {2.0, 2.0, {0.1, -1.0}}}, o, &counts);
  Recorder got({{0.8, 0.8, 2.0, 0.3, 0, 0.57, 5.0}, {2.0, 2.0, 2.0, 0.3, 0, 0.1, -1.0}}, 12);
  RunSweptLanesAdaptive(k, o.control, &got);
  EXPECT_GT(counts.accepted, 0);
  for (int c = 0; c < 2; ++c) {
    ASSERT_EQ(cells[c].strobe.size(), 12u);
    for (int i = 0; i < 12; ++i) EXPECT_EQ(cells[c].strobe[i], got.strobe_[c][i]) << c << " " << i;
  }
}

BifurcationOptions SmallSweep(bool by_frequency) {
  BifurcationOptions o;
  o.from = by_frequency ? 1.0 : 0.01;
  o.to = by_frequency ? 6.0 : 0.05;
  o.count = 7;
  o.strobe.transient_periods = 100;
  o.strobe.sample_periods = 24;
  o.lyapunov_periods = 16;
  o.reference_sample = 3;
  o.engine.method = StepMethod::kDopri5;
  return o;
}

PendulumSweep SmallCurrents(bool by_frequency) {
  PendulumSweep sweep;
  sweep.kind = ModelKind::kCharges;
  sweep.parameters = Params(kPi / 10);
  sweep.by_frequency = by_frequency;
  sweep.frequency_hz = 1.8;
  sweep.amplitude_1_a = sweep.amplitude_2_a = 0.03;
  sweep.phase_rad = kPi;
  return sweep;
}

// The sweep on the adaptive engine (the settings of EnsembleBifurcation.AgreesWithSundialsSweep,
// out of phase at small currents): its SUNDIALS sample check passes (same classes, maxima within
// 1e-6 rad, every cycle closes), and value by value the fixed branch matches the RK4 engine's
// classes, maxima within 1e-4 rad (measured at the default rtol 1e-7: 1.8e-5 rad) and λ of
// period-1 values within 0.01 s⁻¹.
TEST(EnsembleBifurcation, AdaptiveAgreesWithSundialsAndRk4) {
  for (bool by_frequency : {true, false}) {
    const PendulumSweep sweep = SmallCurrents(by_frequency);
    BifurcationOptions o = SmallSweep(by_frequency);
    const BifurcationResult a = EnsembleBifurcation(sweep, o);
    o.engine.method = StepMethod::kRk4;
    const BifurcationResult r = EnsembleBifurcation(sweep, o);
    ASSERT_TRUE(a.ok && r.ok) << a.message << r.message;
    EXPECT_EQ(a.method, "dopri5");
    EXPECT_EQ(r.method, "rk4");
    EXPECT_GT(a.accepted_steps, 0);
    EXPECT_LT(a.accepted_steps, r.accepted_steps);
    EXPECT_EQ(a.reference.compared, 9);
    EXPECT_GE(a.reference.same_class, 8);
    EXPECT_GT(a.reference.periodic_compared, 0);
    EXPECT_LT(a.reference.max_maxima_difference_rad, 1e-6);
    EXPECT_EQ(a.reference.cycles_closed, a.reference.cycles_checked);
    EXPECT_EQ(a.reference.maxima_agree, a.reference.periodic_compared);
    const BifurcationBranch& x = a.branches[0];
    const BifurcationBranch& y = r.branches[0];
    ASSERT_EQ(x.mode, "fixed");
    int same = 0;
    for (std::size_t i = 0; i < x.points.size(); ++i) {
      const BifurcationPoint& p = x.points[i];
      const BifurcationPoint& q = y.points[i];
      ASSERT_TRUE(p.ok && q.ok);
      if (p.period_code != q.period_code) continue;
      ++same;
      if (p.period_code < 1 || p.period_code > 10) continue;
      std::vector<double> u = p.maxima_rad, v = q.maxima_rad;
      ASSERT_EQ(u.size(), v.size()) << p.value;
      std::sort(u.begin(), u.end());
      std::sort(v.begin(), v.end());
      for (std::size_t m = 0; m < u.size(); ++m) EXPECT_NEAR(u[m], v[m], 1e-4) << p.value;
      if (p.period_code == 1) {
        EXPECT_NEAR(p.lyapunov_per_s, q.lyapunov_per_s, 0.01) << p.value;
      }
    }
    EXPECT_GE(same, static_cast<int>(x.points.size()) - 1);
  }
}

// The scalar baseline of the adaptive sweep kernel as an independent check of the vector code:
// the same sweep through both gives the same classes and maxima within 1e-7 rad.
TEST(EnsembleBifurcation, AdaptiveScalarBaselineAgrees) {
  const PendulumSweep sweep = SmallCurrents(true);
  BifurcationOptions o = SmallSweep(true);
  o.lyapunov = false;
  o.reference_sample = 0;
  const BifurcationResult v = EnsembleBifurcation(sweep, o);
  o.engine.scalar = true;
  const BifurcationResult s = EnsembleBifurcation(sweep, o);
  ASSERT_EQ(v.branches.size(), s.branches.size());
  for (std::size_t b = 0; b < v.branches.size(); ++b) {
    for (std::size_t i = 0; i < v.branches[b].points.size(); ++i) {
      const BifurcationPoint& p = v.branches[b].points[i];
      const BifurcationPoint& q = s.branches[b].points[i];
      EXPECT_EQ(p.period_code, q.period_code) << b << " " << p.value;
      if (p.period_code != q.period_code || p.maxima_rad.size() != q.maxima_rad.size()) continue;
      std::vector<double> x = p.maxima_rad, y = q.maxima_rad;
      std::sort(x.begin(), x.end());
      std::sort(y.begin(), y.end());
      for (std::size_t m = 0; m < x.size(); ++m) EXPECT_NEAR(x[m], y[m], 1e-7) << p.value;
    }
  }
}

// λ on the adaptive steps against SUNDIALS' augmented system from the same state on a periodic
// attractor of models 1 and 2 (two integrations of one variational equation): within 1e-4 s⁻¹
// at the default rtol 1e-7 (measured: 1.05e-5 s⁻¹).
TEST(LaneLyapunov, AdaptiveAgreesWithSundials) {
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
    TangentOptions o;
    o.periods = 64;
    o.adaptive = true;
    const TangentResult got = LaneLyapunov(
        KernelCoefficientsFor(p), {im, im, f, kPi, 0, st.final_state[0], st.final_state[1]}, o);
    ASSERT_TRUE(got.ok);
    EXPECT_NEAR(got.exponent_per_s, ref.exponent_per_s, 1e-4) << int(kind);
    EXPECT_NEAR(got.convergence_per_s, ref.convergence_per_s, 1e-4);
    EXPECT_LT(got.exponent_per_s, 0.0);
  }
}

// The classic chaotic driven damped pendulum θ'' + θ'/q + sin θ = g sin(ω_D t), q = 2, g = 1.5,
// ω_D = 2/3 (Baker and Gollub's example; sin for cos is a shift of time, which leaves the
// exponent unchanged), written as model 2: J = 1, γ = 1, β = 1/q, no stiffness or Coulomb
// friction, and a width b = 1e30 rad² so that the coils' torque (2a/b)·x·exp(−x²/b) is (2a/b)·x
// to 1e-30; coil currents i1 = −i2 = −sin(ω_D t) at α = 0.75 rad then give the torque
// (2a/b)·2α·sin(ω_D t) = 1.5 sin(ω_D t) with 2a/b = 1, independent of θ. No published value of
// its largest exponent is quoted here; instead two methods: λ on the adaptive kernel's steps and
// on RK4 steps (512 a period, dual-number tangent) against SUNDIALS' augmented system
// (LyapunovAfterStrobe) from the same state on the attractor, 300 drive periods each. The
// trajectories separate (it is chaotic), so the finite-time averages agree only statistically:
// within 0.01 of a positive exponent (measured: SUNDIALS 0.1125, adaptive 0.1131, RK4 0.1116 per
// unit time), with the convergence estimates below 0.03 (measured 0.008 and 0.002).
TEST(LaneLyapunov, ChaoticDrivenPendulumAgreesWithSundials) {
  PendulumParameters p = PaperParameters();
  p.j_kg_m2 = 1.0;
  p.gamma_nm = 1.0;
  p.beta_nm_s_per_rad = 0.5;
  p.c_nm_per_rad = 0.0;
  p.mc_nm = p.ms_nm = 0.0;
  p.b_rad2 = 1e30;
  p.a_nm_rad_per_a = 0.5e30;
  p.alpha_rad = 0.75;
  const double f = (2.0 / 3.0) / (2 * kPi), period = 1.0 / f;
  const Pendulum pend(ModelKind::kFitted, p, std::make_shared<SineDrive>(-1.0, 1.0, f, 0.0));
  // θ̈ at rest at t = T/4: the drive alone, 1.5.
  double dydt[2];
  pend.Rhs(0.25 * period, std::array<double, 2>{0.0, 0.0}.data(), dydt);
  ASSERT_NEAR(dydt[1], 1.5, 1e-12);
  StrobeOptions so;
  so.transient_periods = 100;
  so.sample_periods = 16;
  const StrobeResult st = Stroboscope(pend, period, 0.0, {0.2, 0.0}, so);
  ASSERT_TRUE(st.ok);
  EXPECT_EQ(st.period_code, kPeriodChaotic);
  const int periods = 300;
  const LyapunovResult ref = LyapunovAfterStrobe(pend, st, period, periods, IntegratorOptions{});
  ASSERT_TRUE(ref.ok) << ref.message;
  const KernelCoefficients k = KernelCoefficientsFor(pend);
  TangentOptions o;
  o.periods = periods;
  o.adaptive = true;
  const TangentResult dp =
      LaneLyapunov(k, {-1.0, 1.0, f, 0.0, 0, st.final_state[0], st.final_state[1]}, o);
  o.adaptive = false;
  const TangentResult rk =
      LaneLyapunov(k, {-1.0, 1.0, f, 0.0, 512, st.final_state[0], st.final_state[1]}, o);
  ASSERT_TRUE(dp.ok && rk.ok);
  EXPECT_GT(ref.exponent_per_s, 0.05);
  EXPECT_NEAR(dp.exponent_per_s, ref.exponent_per_s, 0.01);
  EXPECT_NEAR(rk.exponent_per_s, ref.exponent_per_s, 0.01);
  EXPECT_LT(ref.convergence_per_s, 0.03);
  EXPECT_LT(dp.convergence_per_s, 0.03);
  RecordProperty("lyapunov_sundials_per_s", std::to_string(ref.exponent_per_s));
  RecordProperty("lyapunov_adaptive_per_s", std::to_string(dp.exponent_per_s));
  RecordProperty("lyapunov_rk4_per_s", std::to_string(rk.exponent_per_s));
}

}  // namespace
}  // namespace magpend
