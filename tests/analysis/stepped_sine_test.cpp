// Stepped-sine readings (core/analysis/stepped_sine): the protocol's timing, readings of signals
// known in closed form (quantised like an encoder, with a lagging current channel), and a model
// simulated through the protocol against the stroboscope's SUNDIALS events and the harmonic
// balance module's f/2 amplitude of the same attractor.
#include <algorithm>
#include <cmath>
#include <memory>
#include <numbers>

#include <gtest/gtest.h>

#include "core/analysis/harmonic_balance.hpp"
#include "core/analysis/stepped_sine.hpp"
#include "core/analysis/strobe.hpp"
#include "core/model/parameters.hpp"
#include "core/model/pendulum.hpp"
#include "fits/sigma_fit.hpp"

namespace magpend {
namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kQuantum = 2 * kPi / 4000;  // one encoder count, rad

SteppedSineSetup FrequencyLadder() {
  SteppedSineSetup s;
  s.from = 1.0;
  s.to = 3.0;
  s.count = 3;
  s.settle_s = 2.0;
  s.sample_periods = 8;
  return s;
}

TEST(SteppedSine, ProtocolVisitsUpThenDownAndReadsFromPhaseZeros) {
  const SteppedSineProtocol p = MakeSteppedSineProtocol(FrequencyLadder());
  ASSERT_EQ(p.visits.size(), 5u);  // 1, 2, 3, 2, 1 Hz
  const double expect[] = {1.0, 2.0, 3.0, 2.0, 1.0};
  const SteppedSineDrive d = p.Drive();
  for (std::size_t k = 0; k < 5; ++k) {
    const SineVisit& v = p.visits[k];
    EXPECT_DOUBLE_EQ(v.value, expect[k]);
    EXPECT_EQ(v.direction, k < 3 ? 1 : -1);
    EXPECT_GE(v.read_s, v.start_s + 2.0 - 1e-12);
    EXPECT_LT(v.read_s, v.start_s + 2.0 + 1.0 / v.frequency_hz);
    EXPECT_NEAR(v.end_s - v.read_s, 8.0 / v.frequency_hz, 1e-12);
    EXPECT_NEAR(std::remainder(d.Phase(v.read_s), 2 * kPi), 0.0, 1e-9);
    if (k > 0) {
      EXPECT_DOUBLE_EQ(v.start_s, p.visits[k - 1].end_s);
      // The phase runs on across the step (no jump of the current).
      const double left = d.Phase(v.start_s - 1e-9), right = d.Phase(v.start_s);
      EXPECT_NEAR(right - left, 0.0, 1e-6);
    }
  }
  SteppedSineSetup bad = FrequencyLadder();
  bad.sample_periods = 7;
  EXPECT_THROW(MakeSteppedSineProtocol(bad), std::invalid_argument);
}

// θ = A_k sin(Φ/2) + B cos(Φ) + c at visit k (a period-2 response with f/2 amplitude A_k), sampled
// at 1 kHz with 20 µs jitter and floored to counts; coil 1's logged current lags by `lag` rad.
struct Synthetic {
  std::vector<double> t, theta, i1;
};
Synthetic MakeSignal(const SteppedSineProtocol& p, const std::vector<double>& a, double lag) {
  Synthetic s;
  const SteppedSineDrive d = p.Drive();
  unsigned seed = 7;
  for (int k = 0; k <= static_cast<int>(p.Duration() * 1000); ++k) {
    seed = seed * 1103515245u + 12345u;
    const double t = k * 1e-3 + (k ? 2e-5 * ((seed >> 8) % 1000 / 500.0 - 1.0) : 0.0);
    const std::size_t v = d.StepAt(t);
    const double ph = d.Phase(t);
    const double th = a[v] * std::sin(ph / 2) + 0.2 * std::cos(ph) + 0.05;
    s.t.push_back(t);
    s.theta.push_back(std::floor(th / kQuantum) * kQuantum);
    s.i1.push_back(p.visits[v].amplitude_1_a * std::sin(ph - lag));
  }
  return s;
}

TEST(SteppedSine, ReadsTheHalfFrequencyAmplitudePeriodAndMaximaOfAClosedFormSignal) {
  const SteppedSineProtocol p = MakeSteppedSineProtocol(FrequencyLadder());
  const std::vector<double> a = {0.8, 0.5, 0.3, 0.0, 0.6};
  const Synthetic s = MakeSignal(p, a, 0.0);
  const std::vector<SineReading> r = ReadSteppedSine(s.t, s.theta, s.i1, p, SineReadOptions{});
  ASSERT_EQ(r.size(), 5u);
  for (std::size_t k = 0; k < 5; ++k) {
    SCOPED_TRACE(k);
    ASSERT_TRUE(r[k].ok) << r[k].message;
    // The f/2 component: quantisation (q/2 bias, removed by the mean) and smoothing cost < 2e-3.
    EXPECT_NEAR(r[k].theta_m_rad, a[k], 2e-3);
    EXPECT_NEAR(r[k].mean_rad, 0.05 - kQuantum / 2, 2e-3);
    EXPECT_NEAR(r[k].lag_rad, 0.0, 2e-3);
    // Strobe points at Φ = 2πn: θ = 0.25 at each, θ̇ = ±A ω/2 alternating: period 2, or 1 when
    // A = 0.
    EXPECT_EQ(r[k].period_code, a[k] > 0 ? 2 : 1);
    EXPECT_EQ(r[k].strobe.size(), 8u);
    EXPECT_NEAR(r[k].strobe[0][0], 0.25 - kQuantum / 2, 3e-3);
  }
  // A = 0: θ = 0.2 cos Φ + 0.05 peaks at 0.25 once a period (8 in the window, the first and
  // last at the window's edges possibly unconfirmed).
  EXPECT_GE(r[3].maxima_rad.size(), 6u);
  for (double m : r[3].maxima_rad) EXPECT_NEAR(m, 0.25 - kQuantum / 2, 3e-3);
  EXPECT_NEAR(r[3].half_range_rad, 0.2, 3e-3);
}

TEST(SteppedSine, StrobesAtTheLoggedCurrentsZerosWhenTheCurrentLags) {
  // θ = A sin(Φ/2 − lag/2) + 0.2 cos(Φ − lag): the response is locked to the current, which lags
  // the protocol by 0.4 rad (as a log whose clock is offset would). Strobing at the current's
  // zeros sees θ = 0.2 at every strobe point, θ̇ = ±A ω/2: period 2 with a closure near zero.
  const SteppedSineProtocol p = MakeSteppedSineProtocol(FrequencyLadder());
  const double lag = 0.4;
  Synthetic s;
  const SteppedSineDrive d = p.Drive();
  for (int k = 0; k <= static_cast<int>(p.Duration() * 1000); ++k) {
    const double t = k * 1e-3, ph = d.Phase(t) - lag;
    s.t.push_back(t);
    s.theta.push_back(std::floor((0.6 * std::sin(ph / 2) + 0.2 * std::cos(ph)) / kQuantum) *
                      kQuantum);
    s.i1.push_back(p.visits[d.StepAt(t)].amplitude_1_a * std::sin(ph));
  }
  const std::vector<SineReading> r = ReadSteppedSine(s.t, s.theta, s.i1, p, SineReadOptions{});
  for (const SineReading& x : r) {
    ASSERT_TRUE(x.ok);
    EXPECT_NEAR(x.lag_rad, lag, 2e-3);
    EXPECT_EQ(x.period_code, 2);
    for (const auto& pt : x.strobe) EXPECT_NEAR(pt[0], 0.2 - kQuantum / 2, 3e-3);
    // θ̇ = ±0.3 ω there; the derivative of floored counts is noisy at about q / (dt m^1.5) ≈
    // 0.05 rad/s (m = 10 samples each side).
    EXPECT_NEAR(std::abs(x.strobe[0][1]), 0.6 * kPi * x.visit.frequency_hz, 0.15);
  }
  // Without the current channel the strobe sits 0.4 rad early: θ there is not 0.2.
  const std::vector<SineReading> blind = ReadSteppedSine(s.t, s.theta, {}, p, SineReadOptions{});
  EXPECT_EQ(blind[0].lag_rad, 0.0);
  EXPECT_GT(std::abs(blind[0].strobe[0][0] - 0.2), 0.05);
}

TEST(SteppedSine, ModelThroughTheProtocolMatchesTheStroboscopeOnASettledPeriodTwoOrbit) {
  // Model 1 at f = 1.8 Hz, Im = 2 A, α = π/10: a period-2 orbit (the f/2 branch of Fig 13) whose
  // slowest transient decays at about 0.12 s⁻¹. The protocol holds 1.9 A, then 2 A for 150 s
  // before reading; the stroboscope runs 300 periods at 2 A from the paper's start.
  PendulumParameters par = PaperParameters();
  par.alpha_rad = kPi / 10;
  par.sigma_nm_per_a = FitSigmaToModel2(par, SigmaFitOptions{}).sigma_nm_per_a;
  SteppedSineSetup st;
  st.sweep_frequency = false;
  st.frequency_hz = 1.8;
  st.from = 1.9;
  st.to = 2.0;
  st.count = 2;
  st.down = false;
  st.settle_s = 150.0;
  st.sample_periods = 16;
  const SteppedSineProtocol p = MakeSteppedSineProtocol(st);
  const Pendulum m(ModelKind::kCharges, par, std::make_shared<SteppedSineDrive>(p.Drive()));
  IntegratorOptions solver;
  solver.rtol = 1e-9;
  solver.atol = 1e-11;
  std::vector<double> t, th;
  std::string why;
  ASSERT_TRUE(SimulateProtocol(m, p, {0.57, 5.0}, 1000.0, solver, &t, &th, &why)) << why;
  SineReadOptions o;
  o.tolerance_rad = 1e-3;
  const std::vector<SineReading> r = ReadSteppedSine(t, th, {}, p, o);
  const SineReading& at2 = r.back();
  ASSERT_TRUE(at2.ok);

  const Pendulum sine(ModelKind::kCharges, par, std::make_shared<SineDrive>(2.0, 2.0, 1.8, 0.0));
  StrobeOptions so;
  so.transient_periods = 300;
  so.sample_periods = 32;
  so.solver = solver;
  const StrobeResult ref = Stroboscope(sine, 1 / 1.8, 0.0, {0.57, 5.0}, so);
  ASSERT_TRUE(ref.ok) << ref.message;
  ASSERT_EQ(ref.period_code, 2);
  EXPECT_EQ(at2.period_code, 2);
  // Extremes from SUNDIALS' θ̇ = 0 events against Savitzky–Golay and a parabola at 1 kHz.
  EXPECT_NEAR(at2.half_range_rad, ref.amplitude_rad, 2e-3);
  ASSERT_FALSE(at2.maxima_rad.empty());
  const double top = *std::max_element(ref.maxima_rad.begin(), ref.maxima_rad.end());
  EXPECT_NEAR(*std::max_element(at2.maxima_rad.begin(), at2.maxima_rad.end()), top, 2e-3);
  // The strobe points (up to the period-2 orbit's two phases).
  const auto& a = at2.strobe[0];
  const double d0 = std::hypot(a[0] - ref.strobe[0][0], 0.1 * (a[1] - ref.strobe[0][1]));
  const double d1 = std::hypot(a[0] - ref.strobe[1][0], 0.1 * (a[1] - ref.strobe[1][1]));
  EXPECT_LT(std::min(d0, d1), 5e-3);
  // The f/2 amplitude of harmonic_balance.hpp's own integration.
  SubharmonicAmplitudeOptions ho;
  ho.transient_drive_periods = 300;
  ho.solver = solver;
  const SubharmonicAmplitude h = SimulatedHalfFrequencyAmplitude(sine, 1.8, {0.57, 5.0}, ho);
  ASSERT_TRUE(h.ok) << h.message;
  EXPECT_NEAR(at2.theta_m_rad, h.amplitude_rad, 2e-3);
}

TEST(SteppedSine, DirectionsDifferOnlyWhereClassOrAmplitudeDo) {
  const SteppedSineProtocol p = MakeSteppedSineProtocol(FrequencyLadder());
  std::vector<SineReading> r;
  const int codes[] = {1, 2, 11, 2, 1};
  const double amp[] = {0.5, 0.8, 1.0, 0.8 + 0.5 * 0.05 * 0.8, 0.9};
  for (std::size_t k = 0; k < 5; ++k) {
    SineReading x;
    x.visit = p.visits[k];
    x.ok = true;
    x.period_code = codes[k];
    x.half_range_rad = amp[k];
    r.push_back(x);
  }
  // 2 Hz: same class, amplitudes within 5 % + tolerance: no hysteresis; 1 Hz: amplitudes differ.
  const DirectionComparison c = CompareDirections(r, 0.03);
  EXPECT_EQ(c.compared, 2);
  ASSERT_EQ(c.differ.size(), 1u);
  EXPECT_DOUBLE_EQ(c.differ[0], 1.0);
  // Two chaotic windows are not told apart by their half ranges; chaos against a period is.
  SineReading x = r[2], y = r[2];
  y.half_range_rad = 2.0;
  EXPECT_FALSE(ReadingsDiffer(x, y, 0.03));
  y.period_code = 4;
  EXPECT_TRUE(ReadingsDiffer(x, y, 0.03));
  const auto ranges = ValueRanges({3.0, 1.0, 1.5, 4.0}, {1.0, 1.5, 2.0, 3.0, 4.0});
  ASSERT_EQ(ranges.size(), 2u);
  EXPECT_DOUBLE_EQ(ranges[0][0], 1.0);
  EXPECT_DOUBLE_EQ(ranges[0][1], 1.5);
  EXPECT_DOUBLE_EQ(ranges[1][0], 3.0);
  EXPECT_DOUBLE_EQ(ranges[1][1], 4.0);
}

// A map's protocol (rows_a): the ladder up and down once per row, row after row, the amplitude
// held through each row, the phase continuous across rows; directions are compared within a row.
TEST(SteppedSine, MapRowsRepeatTheLadderAtEachAmplitude) {
  SteppedSineSetup s = FrequencyLadder();
  s.rows_a = {0.5, 1.5};
  const SteppedSineProtocol p = MakeSteppedSineProtocol(s);
  ASSERT_EQ(p.visits.size(), 10u);
  const SteppedSineDrive d = p.Drive();
  const double ladder[] = {1.0, 2.0, 3.0, 2.0, 1.0};
  for (std::size_t k = 0; k < 10; ++k) {
    const SineVisit& v = p.visits[k];
    EXPECT_EQ(v.row, k / 5);
    EXPECT_DOUBLE_EQ(v.amplitude_1_a, k < 5 ? 0.5 : 1.5);
    EXPECT_DOUBLE_EQ(v.amplitude_2_a, v.amplitude_1_a);
    EXPECT_DOUBLE_EQ(v.value, ladder[k % 5]);
    EXPECT_EQ(v.direction, k % 5 < 3 ? 1 : -1);
    EXPECT_NEAR(std::remainder(d.Phase(v.read_s), 2 * kPi), 0.0, 1e-9);
    if (k > 0) {
      EXPECT_DOUBLE_EQ(v.start_s, p.visits[k - 1].end_s);
    }
  }
  // Row 0 reads period 1 both ways at 1 Hz; row 1 reads 1 rising and 2 falling there: only row
  // 1's value differs, although the two rows share levels.
  std::vector<SineReading> r;
  const int codes[] = {1, 1, 1, 1, 1, 1, 1, 1, 1, 2};
  for (std::size_t k = 0; k < 10; ++k) {
    SineReading x;
    x.visit = p.visits[k];
    x.ok = true;
    x.period_code = codes[k];
    x.half_range_rad = 0.5;
    r.push_back(x);
  }
  const DirectionComparison c = CompareDirections(r, 0.03);
  EXPECT_EQ(c.compared, 4);
  ASSERT_EQ(c.differ.size(), 1u);
  EXPECT_DOUBLE_EQ(c.differ[0], 1.0);
  SteppedSineSetup amp = FrequencyLadder();
  amp.sweep_frequency = false;
  amp.rows_a = {1.0};
  std::string why;
  EXPECT_FALSE(amp.IsValid(&why));
  EXPECT_NE(why.find("rows_a needs a frequency sweep"), std::string::npos);
  s.rows_a = {-1.0};
  EXPECT_FALSE(s.IsValid(&why));
}

}  // namespace
}  // namespace magpend
