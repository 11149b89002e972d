// The ensemble integrator against independent references: its own scalar build, SUNDIALS, the
// order of RK4, lane/tile/thread independence, and the soundness of both early exits.
#include <cmath>
#include <memory>
#include <numbers>
#include <vector>

#include <gtest/gtest.h>

#include "core/analysis/basins.hpp"
#include "core/analysis/period_map.hpp"
#include "core/ensemble/kernel.hpp"
#include "core/ensemble/strobe_cells.hpp"
#include "core/solve/integrator.hpp"
#include "fits/sigma_fit.hpp"
#include "tests/testing/lane_recorder.hpp"

namespace magpend {
namespace {

constexpr double kPi = std::numbers::pi;

using test::Params;

Pendulum Sine(ModelKind kind, double alpha, double im, double f, double phase) {
  return Pendulum(kind, Params(alpha), std::make_shared<SineDrive>(im, im, f, phase));
}

StrobeCellsOptions Short(int transient, int sample) {
  StrobeCellsOptions o;
  o.transient_periods = transient;
  o.sample_periods = sample;
  o.early_exit = false;
  return o;
}

// The vector kernel (every compiled target) and the scalar std:: build agree over a few periods,
// for every model: two implementations of the same method with different math libraries.
TEST(EnsembleKernel, VectorTargetsAgreeWithScalarBuild) {
  for (ModelKind kind : {ModelKind::kCharges, ModelKind::kFitted, ModelKind::kApproximate}) {
    const Pendulum p = Sine(kind, kPi / 10, 1.0, 1.8, 0.0);
    const KernelCoefficients k = KernelCoefficientsFor(p);
    std::vector<StrobeCell> cells;
    for (int i = 0; i < 5; ++i) cells.push_back({0.3 * i, 0.3 * i, {0.57 - 0.1 * i, 5.0 - i}});
    StrobeCellsOptions o = Short(0, 11);
    o.scalar = true;
    const auto ref = RunStrobeCells(k, 1.8, 0.0, cells, o);
    o.scalar = false;
    for (const std::string& target : EnsembleTargets()) {
      ASSERT_TRUE(ForceEnsembleTarget(target));
      const auto got = RunStrobeCells(k, 1.8, 0.0, cells, o);
      for (std::size_t c = 0; c < cells.size(); ++c) {
        // The approximate model's γ(θ − θ³/6) is unbounded below: strong drives escape (and must
        // be reported as diverged by both builds alike).
        ASSERT_EQ(got[c].ok, ref[c].ok) << target << " cell " << c;
        if (!ref[c].ok) continue;
        // One and two periods: the transient can be chaotic (exponents of a few 1/s), so
        // rounding differences grow quickly and later points are not comparable.
        EXPECT_NEAR(got[c].strobe[0][0], ref[c].strobe[0][0], 1e-10) << target;
        EXPECT_NEAR(got[c].strobe[1][0], ref[c].strobe[1][0], 1e-8) << target;
      }
    }
    ForceEnsembleTarget("");
  }
  EXPECT_FALSE(ForceEnsembleTarget("NO_SUCH_TARGET"));
}

// RK4's global error falls as h⁴: doubling the steps divides the error against a tight SUNDIALS
// run by about 16.
TEST(EnsembleKernel, FourthOrderAgainstSundials) {
  const Pendulum p = Sine(ModelKind::kFitted, kPi / 10, 1.0, 4.0, 0.0);
  TrajectoryRequest req;
  req.y0 = {0.3, 1.0};
  req.t_end = 1.0 / 4.0;
  IntegratorOptions tight;
  tight.rtol = 1e-13;
  tight.atol = 1e-15;
  const TrajectoryResult ref = Integrate(p, req, tight);
  ASSERT_TRUE(ref.ok());
  double errors[2];
  for (int i = 0; i < 2; ++i) {
    StrobeCellsOptions o = Short(0, 11);
    o.steps_per_period = 32 << i;
    o.max_step_s = 1.0;
    const auto r = RunStrobeCells(KernelCoefficientsFor(p), 4.0, 0.0, {{1.0, 1.0, {0.3, 1.0}}}, o);
    errors[i] = std::hypot(r[0].strobe[0][0] - ref.y_final[0], r[0].strobe[0][1] - ref.y_final[1]);
  }
  const double order = std::log2(errors[0] / errors[1]);
  EXPECT_GT(order, 3.5) << errors[0] << " " << errors[1];
  EXPECT_LT(order, 4.5) << errors[0] << " " << errors[1];
}

// A trajectory's result does not depend on the lane, the batch or the neighbours it ran with.
TEST(EnsembleKernel, LanePositionDoesNotMatter) {
  const Pendulum p = Sine(ModelKind::kCharges, kPi / 6, 1.0, 2.0, kPi);
  const KernelCoefficients k = KernelCoefficientsFor(p);
  const StrobeCell probe{1.2, 1.2, {0.57, 5.0}};
  const auto alone = RunStrobeCells(k, 2.0, kPi, {probe}, Short(20, 11));
  std::vector<StrobeCell> crowd(37, StrobeCell{3.0, 3.0, {-1.0, 2.0}});
  crowd[23] = probe;
  const auto among = RunStrobeCells(k, 2.0, kPi, crowd, Short(20, 11));
  for (int i = 0; i < 11; ++i) {
    EXPECT_EQ(alone[0].strobe[i][0], among[23].strobe[i][0]);
    EXPECT_EQ(alone[0].strobe[i][1], among[23].strobe[i][1]);
  }
}

// A robust period-1 response (out of phase, small current: docs/model.md §7): the exit fires early
// and the completed window equals the one integrated to the end.
TEST(EnsembleKernel, EarlyExitIsExactOnAPeriodicOrbit) {
  const Pendulum p = Sine(ModelKind::kCharges, kPi / 10, 0.1, 1.0, kPi);
  const KernelCoefficients k = KernelCoefficientsFor(p);
  StrobeCellsOptions full = Short(300, 64);
  StrobeCellsOptions exit = full;
  exit.early_exit = true;
  const auto a = RunStrobeCells(k, 1.0, kPi, {{0.1, 0.1, {0.57, 5.0}}}, full);
  const auto b = RunStrobeCells(k, 1.0, kPi, {{0.1, 0.1, {0.57, 5.0}}}, exit);
  ASSERT_TRUE(a[0].ok && b[0].ok);
  EXPECT_EQ(b[0].exit_period, 1);
  EXPECT_LT(b[0].periods_integrated, 150);
  ASSERT_EQ(b[0].strobe.size(), 64u);
  for (int i = 0; i < 64; ++i) EXPECT_NEAR(b[0].strobe[i][0], a[0].strobe[i][0], 1e-8);
  EXPECT_NEAR(b[0].amplitude_rad, a[0].amplitude_rad, 1e-8);
  StrobeOptions cls;
  EXPECT_EQ(ClassifyStrobe(b[0].strobe, b[0].amplitude_rad, cls), 1);
}

TEST(EnsembleKernel, DivergenceIsReportedNotHidden) {
  const Pendulum p = Sine(ModelKind::kCharges, kPi / 10, 1.0, 1.0, 0.0);
  StrobeCellsOptions o = Short(2, 11);
  o.divergence_rad = 1e-6;  // the state (0.57, 5) is beyond it after one period
  const auto r = RunStrobeCells(KernelCoefficientsFor(p), 1.0, 0.0, {{1.0, 1.0, {0.57, 5.0}}}, o);
  EXPECT_FALSE(r[0].ok);
  EXPECT_EQ(r[0].periods_integrated, 1);
}

PeriodMapOptions SmallMap() {
  PeriodMapOptions o;
  o.frequency_from_hz = 0.5;
  o.frequency_to_hz = 8.0;
  o.frequency_count = 6;
  o.amplitude_from_a = 0.1;
  o.amplitude_to_a = 3.0;
  o.amplitude_count = 6;
  o.engine.transient_periods = 100;
  o.engine.sample_periods = 32;
  o.classify.transient_periods = 100;
  o.classify.sample_periods = 32;
  o.sensitivity_sample = 0;
  o.reference_sample = 0;
  return o;
}

// The map is the same with one or two threads and with any tile size.
TEST(PeriodMap, IndependentOfThreadsAndTiles) {
  const Pendulum p = Sine(ModelKind::kCharges, kPi / 10, 1.0, 1.0, 0.0);
  PeriodMapOptions o = SmallMap();
  o.threads = 1;
  o.tile_cells = 32;
  const PeriodMapResult a = ComputePeriodMap(p, 0.0, o);
  o.threads = 2;
  o.tile_cells = 1;
  const PeriodMapResult b = ComputePeriodMap(p, 0.0, o);
  EXPECT_EQ(a.codes, b.codes);
  EXPECT_EQ(a.amplitude_rad, b.amplitude_rad);
}

// The accuracy sample at small size: SUNDIALS (rtol 1e-10) from the same initial state gives the
// same class at most cells (not all: from (0.57, 5.0) the transient is chaotic at many points and
// two correct integrators may settle on different coexisting attractors, docs/model.md §7), and
// every cycle the map calls periodic closes under SUNDIALS to within the classification tolerance.
TEST(PeriodMap, AccuracySampleAgainstSundials) {
  int closures = 0;
  for (double phase : {0.0, kPi}) {
    const Pendulum p = Sine(ModelKind::kCharges, kPi / 10, 1.0, 1.0, phase);
    PeriodMapOptions o = SmallMap();
    o.reference_sample = 36;
    const PeriodMapResult m = ComputePeriodMap(p, phase, o);
    EXPECT_EQ(m.reference_compared, 36);
    EXPECT_GE(m.reference_same_class, 27) << "phase " << phase;
    EXPECT_EQ(m.reference_closed, m.reference_closures) << "max " << m.reference_max_closure_rad;
    closures += m.reference_closures;
  }
  EXPECT_GE(closures, 3);
}

// Out of phase, θ = 0 is forced directly (docs/model.md §7): from rest, small currents give a small
// period-1 response at every frequency of the small map. (From (0.57, 5.0) the same currents can
// end on a chaotic attractor: even 0.1 A kicks hard when the magnet passes a coil.)
TEST(PeriodMap, OutOfPhaseSmallCurrentFromRestIsPeriodOne) {
  const Pendulum p = Sine(ModelKind::kCharges, kPi / 10, 1.0, 1.0, kPi);
  PeriodMapOptions o = SmallMap();
  o.initial_state = {0.0, 0.0};
  // Away from the resonance near 1.7 Hz: there, even 0.06 A from rest grows into the coils' kicks
  // and turns chaotic (which is why claim 6 is evaluated, not assumed).
  o.frequency_from_hz = 3.0;
  o.amplitude_from_a = 0.02;
  o.amplitude_to_a = 0.06;
  o.amplitude_count = 3;
  o.classify.still_threshold_rad = 1e-4;
  const PeriodMapResult m = ComputePeriodMap(p, kPi, o);
  for (int c : m.codes) EXPECT_EQ(c, 1);
  EXPECT_EQ(PeriodOneClaim(m, 0.06).verdict, "holds");
}

// The attractor map: a cell that the fixed 300-period transient leaves unclassified and that
// settles later gets the class of its attractor, and SUNDIALS with the same long transient from
// the same state agrees. Around Fig 6a's (3.5 Hz, 4.3 A) (in phase, α = π/10) all four cells are
// class 11 after 300 periods; (3.45 Hz, 4.10 A) settles on period 1 after about 2200.
TEST(PeriodMap, AttractorMapGivesLateSettlingCellsTheirClass) {
  const Pendulum p = Sine(ModelKind::kCharges, kPi / 10, 1.0, 1.0, 0.0);
  PeriodMapOptions o;
  o.frequency_from_hz = 3.45, o.frequency_to_hz = 3.55, o.frequency_count = 2;
  o.amplitude_from_a = 4.10, o.amplitude_to_a = 4.47, o.amplitude_count = 2;
  o.sensitivity_sample = 0, o.reference_sample = 0;
  o.engine.max_step_s = 1e-3;
  o.settle_cap_periods = 3000;
  const PeriodMapResult m = ComputePeriodMap(p, 0.0, o);
  ASSERT_EQ(m.settled_codes.size(), 4u);
  int late = 0;
  for (std::size_t c = 0; c < 4; ++c) {
    // A cell classified after the fixed transient keeps its class.
    if (m.codes[c] != kPeriodChaotic) {
      EXPECT_EQ(m.settled_codes[c], m.codes[c]) << c;
    }
    if (m.codes[c] != kPeriodChaotic || m.settled_codes[c] == kPeriodChaotic) continue;
    ++late;
    const double f = m.frequencies_hz[c / 2], a = m.amplitudes_a[c % 2];
    StrobeOptions so;
    so.transient_periods = 3000;
    so.solver.rtol = 1e-10, so.solver.atol = 1e-12;
    const Pendulum at = Sine(ModelKind::kCharges, kPi / 10, a, f, 0.0);
    const StrobeResult r = Stroboscope(at, 1.0 / f, 0.0, o.initial_state, so);
    EXPECT_EQ(r.period_code, m.settled_codes[c]) << "(" << f << " Hz, " << a << " A)";
    std::printf(
        "(%.2f Hz, %.2f A): class 11 after 300 periods, %d after up to 3000 (%d periods), "
        "SUNDIALS %d\n",
        f, a, m.settled_codes[c], m.settled_periods[c], r.period_code);
  }
  EXPECT_EQ(late, m.settled_late);
  EXPECT_EQ(m.settle_candidates, 4);
  EXPECT_GE(late, 1);
  // The claims can be read on the attractor map like on the map itself.
  const PeriodMapResult am = AttractorMap(m);
  EXPECT_EQ(am.codes, m.settled_codes);
  // A cap at or below the transient is refused.
  o.settle_cap_periods = o.engine.transient_periods;
  EXPECT_THROW(ComputePeriodMap(p, 0.0, o), std::invalid_argument);
}

BasinOptions SmallBasins() {
  BasinOptions o;
  o.theta_count = 40;
  o.velocity_count = 30;
  o.exit_check_sample = 100;
  o.reference_sample = 40;
  o.reference_time_s = 40;
  o.max_time_s = 40;
  return o;
}

// The energy exit changes no label against running every cell to the time limit, and SUNDIALS
// agrees on the labels of the sample but for cells on a basin boundary.
TEST(Basins, EnergyExitAndReferenceAgree) {
  const Pendulum p(ModelKind::kCharges, Params(kPi / 6),
                   std::make_shared<ConstantDrive>(Currents{-1.0, 1.0}));
  const BasinResult b = ComputeBasins(p, SmallBasins());
  EXPECT_EQ(b.exit_check_agree, b.exit_check_compared);
  EXPECT_GE(b.reference_agree, b.reference_compared - 2);
  EXPECT_EQ(b.none_fraction, 0.0);
  ASSERT_EQ(b.stable.size() >= 2, true);
  double total = b.none_fraction + b.diverged_fraction;
  for (double f : b.fractions) total += f;
  EXPECT_NEAR(total, 1.0, 1e-12);
}

// I1 = I2: the system is symmetric under (θ, θ̇) → (−θ, −θ̇). Integrated in full (symmetry off),
// the basins come out as mirror images but for cells on a boundary; with the symmetry on, half the
// grid is mirrored and agrees with the full computation to the same extent.
TEST(Basins, SymmetricCurrentsGiveMirroredBasins) {
  const Pendulum p(ModelKind::kCharges, Params(kPi / 6),
                   std::make_shared<ConstantDrive>(Currents{1.0, 1.0}));
  BasinOptions o = SmallBasins();
  o.exit_check_sample = o.reference_sample = 0;
  o.use_symmetry = false;
  const BasinResult b = ComputeBasins(p, o);
  EXPECT_FALSE(b.mirrored);
  o.use_symmetry = true;
  const BasinResult half = ComputeBasins(p, o);
  EXPECT_TRUE(half.mirrored);
  int same = 0;
  for (std::size_t i = 0; i < b.labels.size(); ++i) same += b.labels[i] == half.labels[i];
  EXPECT_GE(same, static_cast<int>(0.97 * b.labels.size()));
  const std::size_t nt = b.thetas_rad.size(), nv = b.velocities_rad_per_s.size();
  const int last = static_cast<int>(b.stable.size()) - 1;
  int mirrored = 0;
  for (std::size_t vi = 0; vi < nv; ++vi) {
    for (std::size_t ti = 0; ti < nt; ++ti) {
      const int l = b.labels[vi * nt + ti], m = b.labels[(nv - 1 - vi) * nt + (nt - 1 - ti)];
      mirrored += l >= 0 && m >= 0 && l == last - m;
    }
  }
  EXPECT_GE(mirrored, static_cast<int>(0.97 * nt * nv));
}

// The two methods label the same grid alike but for cells on a basin boundary, and the adaptive
// one takes fewer steps than RK4's 1 ms (its step counts are reported; RK4's are not).
TEST(Basins, AdaptiveAndRk4Agree) {
  const Pendulum p(ModelKind::kFitted, Params(kPi / 6),
                   std::make_shared<ConstantDrive>(Currents{-1.0, 1.0}));
  BasinOptions o = SmallBasins();
  o.exit_check_sample = o.reference_sample = 0;
  ASSERT_EQ(o.method, StepMethod::kDopri5);  // the default
  const BasinResult adaptive = ComputeBasins(p, o);
  o.method = StepMethod::kRk4;
  const BasinResult rk4 = ComputeBasins(p, o);
  int same = 0;
  for (std::size_t i = 0; i < rk4.labels.size(); ++i) same += rk4.labels[i] == adaptive.labels[i];
  EXPECT_GE(same, static_cast<int>(0.98 * rk4.labels.size()));
  EXPECT_EQ(rk4.accepted_steps, 0.0);
  double simulated = 0;  // s, over the integrated cells
  for (float t : adaptive.capture_time_s) simulated += t;
  EXPECT_GT(adaptive.accepted_steps, 0.0);
  EXPECT_LT(adaptive.accepted_steps + adaptive.rejected_steps, simulated / 1e-3);
  // Capture times are multiples of the check interval.
  for (float t : adaptive.capture_time_s)
    EXPECT_NEAR(t / o.check_interval_s, std::round(t / o.check_interval_s), 1e-4);
}

// Zero currents: one well, every state is captured at once by θ = 0.
TEST(Basins, SingleWellLabelsEverythingAtOnce) {
  const Pendulum p(ModelKind::kFitted, Params(kPi / 6),
                   std::make_shared<ConstantDrive>(Currents{0.0, 0.0}));
  BasinOptions o = SmallBasins();
  o.exit_check_sample = o.reference_sample = 0;
  const BasinResult b = ComputeBasins(p, o);
  ASSERT_EQ(b.stable.size(), 1u);
  EXPECT_EQ(b.fractions[0], 1.0);
  EXPECT_EQ(b.instant_fraction, 1.0);
}

TEST(Basins, RejectsAnAcDrive) {
  const Pendulum p = Sine(ModelKind::kFitted, kPi / 6, 1.0, 1.0, 0.0);
  EXPECT_THROW(ComputeBasins(p, SmallBasins()), std::invalid_argument);
}

}  // namespace
}  // namespace magpend
