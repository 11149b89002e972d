// Accuracy of Integrate() against closed forms, run once per method: oscillator states, energy
// conservation, event times, tolerance convergence, exact output times, a stiff problem.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <ostream>
#include <string>
#include <vector>

#include "core/solve/integrator.hpp"
#include "core/solve/ode.hpp"

namespace magpend {

// Readable test parameters in gtest's output (found by argument-dependent lookup).
[[maybe_unused]] static void PrintTo(Method m, std::ostream* os) { *os << MethodName(m); }

namespace {

using Status = TrajectoryResult::Status;

constexpr double kPi = std::numbers::pi;

// y'' = -w² y as the first-order system (y, v).
class Oscillator : public OdeSystem {
 public:
  explicit Oscillator(double w) : w_(w) {}
  [[nodiscard]] std::size_t Dimension() const override { return 2; }
  void Rhs(double /*t*/, const double* y, double* dydt) const override {
    dydt[0] = y[1];
    dydt[1] = -w_ * w_ * y[0];
  }

 private:
  double w_;
};

// y = A cos(wt + p), v = -A w sin(wt + p).
struct ClosedForm {
  double w, amplitude, phase;
  [[nodiscard]] double Y(double t) const { return amplitude * std::cos(w * t + phase); }
  [[nodiscard]] double V(double t) const { return -amplitude * w * std::sin(w * t + phase); }
};

// y'' = -k sin y: a nonlinear conservative system with energy ½v² − k cos y.
class Pendulum : public OdeSystem {
 public:
  explicit Pendulum(double k) : k_(k) {}
  [[nodiscard]] std::size_t Dimension() const override { return 2; }
  void Rhs(double /*t*/, const double* y, double* dydt) const override {
    dydt[0] = y[1];
    dydt[1] = -k_ * std::sin(y[0]);
  }
  [[nodiscard]] double Energy(const std::vector<double>& y) const {
    return 0.5 * y[1] * y[1] - k_ * std::cos(y[0]);
  }

 private:
  double k_;
};

// y' = -λ (y − cos t), stiff for λ = 1000, with its analytic Jacobian (-λ).
class StiffRelaxation : public OdeSystem {
 public:
  static constexpr double kLambda = 1000.0;
  [[nodiscard]] std::size_t Dimension() const override { return 1; }
  void Rhs(double t, const double* y, double* dydt) const override {
    dydt[0] = -kLambda * (y[0] - std::cos(t));
  }
  [[nodiscard]] bool HasJacobian() const override { return true; }
  void Jacobian(double /*t*/, const double* /*y*/, double* jac) const override {
    ++jacobian_calls;
    jac[0] = -kLambda;
  }
  // Solution with y(0) = 0: the particular response plus the transient that cancels it at t = 0.
  static double Exact(double t) {
    const double l = kLambda, d = l * l + 1.0;
    return (l * l * std::cos(t) + l * std::sin(t)) / d - (l * l / d) * std::exp(-l * t);
  }
  mutable long jacobian_calls = 0;
};

const double kW = 2.0 * kPi * 1.3;
const ClosedForm kWave{kW, 0.7, 0.4};  // p = 0.4, so t = 0 is no maximum of y
const double kPeriod = 2.0 * kPi / kW;

TrajectoryRequest WaveRequest(double t_end) {
  TrajectoryRequest req;
  req.t0 = 0.0;
  req.y0 = {kWave.Y(0.0), kWave.V(0.0)};
  req.t_end = t_end;
  return req;
}

std::vector<double> EvenTimes(double t_end, int count) {
  std::vector<double> times;
  for (int k = 1; k <= count; ++k) times.push_back(t_end * k / count);
  return times;
}

class IntegratorWithEachMethod : public ::testing::TestWithParam<Method> {
 protected:
  [[nodiscard]] IntegratorOptions Options(double rtol = 1e-10, double atol = 1e-12) const {
    IntegratorOptions opt;
    opt.method = GetParam();
    opt.rtol = rtol;
    opt.atol = atol;
    return opt;
  }
};

TEST_P(IntegratorWithEachMethod, UndampedOscillatorMatchesClosedForm) {
  Oscillator osc(kW);
  TrajectoryRequest req = WaveRequest(20.0 * kPeriod);
  req.output_times = EvenTimes(req.t_end, 400);
  const TrajectoryResult r = Integrate(osc, req, Options());
  ASSERT_EQ(r.status, Status::kOk) << r.message;
  ASSERT_EQ(r.states.size(), req.output_times.size());
  // The requirement is ~1e-7 of the amplitude at rtol 1e-10. Local errors are ~rtol, but over
  // 20 periods they accumulate as phase drift across 1600 (ERK) to 6500 (BDF) steps. Observed
  // worst relative errors: ERK 2e-9, Adams 1.2e-8, BDF 7e-8 (orders ≤ 5, the most steps). 2e-7
  // keeps BDF inside with a factor of 3 to spare against platform and version differences.
  const double tol_y = 2e-7 * kWave.amplitude;
  const double tol_v = 2e-7 * kWave.amplitude * kW;
  for (std::size_t k = 0; k < r.times.size(); ++k) {
    const double t = r.times[k];
    EXPECT_NEAR(r.states[k][0], kWave.Y(t), tol_y) << "t = " << t;
    EXPECT_NEAR(r.states[k][1], kWave.V(t), tol_v) << "t = " << t;
  }
}

TEST_P(IntegratorWithEachMethod, PendulumEnergyIsConservedWithoutDamping) {
  const Pendulum pendulum(4.0);
  TrajectoryRequest req;
  req.y0 = {2.5, 0.0};  // a large swing (≈143°), far from the linear regime
  req.t_end = 200.0;    // ≈ 40 periods
  req.output_times = EvenTimes(req.t_end, 500);
  const TrajectoryResult r = Integrate(pendulum, req, Options());
  ASSERT_EQ(r.status, Status::kOk) << r.message;
  const double e0 = pendulum.Energy(req.y0);
  // None of the methods is symplectic, so the energy error grows secularly, roughly with the
  // number of steps times rtol. Observed worst drift relative to |E0|: ERK 3e-8, Adams 1e-7,
  // BDF 5e-7 (24000 steps). 2e-6 of |E0| keeps a 4x margin over BDF and still catches a tolerance
  // that is silently ignored: at rtol 1e-4 every method drifts by 5e-3 to 9e-2.
  const double bound = 2e-6 * std::abs(e0);
  double worst = 0.0;
  for (const std::vector<double>& y : r.states)
    worst = std::max(worst, std::abs(pendulum.Energy(y) - e0));
  EXPECT_LT(worst, bound);
}

TEST_P(IntegratorWithEachMethod, MaximaEventsMatchAnalyticTimes) {
  Oscillator osc(kW);
  TrajectoryRequest req = WaveRequest(20.0 * kPeriod);
  req.output_times = EvenTimes(req.t_end, 7);  // events must survive interleaved output times
  // Maxima of y are zeros of y' = v crossed downwards.
  req.events.push_back(Event{[](double, const double* y) { return y[1]; }, -1, false});
  const TrajectoryResult r = Integrate(osc, req, Options());
  ASSERT_EQ(r.status, Status::kOk) << r.message;
  EXPECT_EQ(r.times.size(), req.output_times.size());

  // wt + p = 2πk; with p = 0.4 the first maximum after t = 0 is k = 1, the last k = 20.
  std::vector<double> expected;
  for (int k = 1; (2.0 * kPi * k - kWave.phase) / kW <= req.t_end; ++k) {
    expected.push_back((2.0 * kPi * k - kWave.phase) / kW);
  }
  ASSERT_EQ(expected.size(), 20u);
  ASSERT_EQ(r.events.size(), expected.size());
  for (std::size_t i = 0; i < expected.size(); ++i) {
    // The root finder brackets zeros of the interpolated g to ~100 ulp of t, so the time error is
    // the interpolant's error in g = v divided by |dg/dt| = A w²: observed ≤ 5e-10 (Adams).
    // 1e-8 is the required bound.
    EXPECT_NEAR(r.events[i].t, expected[i], 1e-8) << "event " << i;
    EXPECT_EQ(r.events[i].index, 0);
    EXPECT_EQ(r.events[i].direction, -1);
    ASSERT_EQ(r.events[i].y.size(), 2u);
    // Same state bound as the closed-form test (observed ≤ 5e-8, BDF).
    EXPECT_NEAR(r.events[i].y[0], kWave.amplitude, 2e-7 * kWave.amplitude);
    EXPECT_NEAR(r.events[i].y[1], 0.0, 2e-7 * kWave.amplitude * kW);
  }
}

TEST_P(IntegratorWithEachMethod, EventsInBothDirectionsCarryTheirSign) {
  Oscillator osc(kW);
  TrajectoryRequest req = WaveRequest(3.0 * kPeriod);
  req.record_event_states = false;
  req.events.push_back(Event{[](double, const double* y) { return y[1]; }, 0, false});
  const TrajectoryResult r = Integrate(osc, req, Options());
  ASSERT_EQ(r.status, Status::kOk) << r.message;
  // Extrema at wt + p = πj, j = 1..6 inside three periods; even j maxima (falling v), odd minima.
  ASSERT_EQ(r.events.size(), 6u);
  for (std::size_t i = 0; i < r.events.size(); ++i) {
    const int j = static_cast<int>(i) + 1;
    EXPECT_NEAR(r.events[i].t, (kPi * j - kWave.phase) / kW, 1e-8);
    EXPECT_EQ(r.events[i].direction, j % 2 == 0 ? -1 : +1);
    EXPECT_TRUE(r.events[i].y.empty());
  }
}

TEST_P(IntegratorWithEachMethod, EventZeroAtTheStartTimeIsNotReported) {
  // Released from rest, v = 0 at t0: SUNDIALS holds that root inactive rather than reporting it.
  Oscillator osc(kW);
  TrajectoryRequest req;
  req.y0 = {0.7, 0.0};
  req.t_end = 2.5 * kPeriod;
  req.events.push_back(Event{[](double, const double* y) { return y[1]; }, -1, false});
  const TrajectoryResult r = Integrate(osc, req, Options());
  ASSERT_EQ(r.status, Status::kOk) << r.message;
  ASSERT_EQ(r.events.size(), 2u);
  EXPECT_NEAR(r.events[0].t, kPeriod, 1e-8);
  EXPECT_NEAR(r.events[1].t, 2.0 * kPeriod, 1e-8);
}

TEST_P(IntegratorWithEachMethod, TerminalEventStopsAtTheFirstMaximum) {
  Oscillator osc(kW);
  TrajectoryRequest req = WaveRequest(20.0 * kPeriod);
  const double t_first = (2.0 * kPi - kWave.phase) / kW;
  req.output_times = {0.5 * t_first, 2.0 * t_first, req.t_end};
  req.events.push_back(Event{[](double, const double* y) { return y[1]; }, -1, true});
  const TrajectoryResult r = Integrate(osc, req, Options());
  ASSERT_EQ(r.status, Status::kStoppedByEvent) << r.message;
  EXPECT_TRUE(r.ok());
  ASSERT_EQ(r.events.size(), 1u);
  EXPECT_NEAR(r.events[0].t, t_first, 1e-8);
  EXPECT_EQ(r.t_final, r.events[0].t);
  ASSERT_EQ(r.y_final.size(), 2u);
  EXPECT_NEAR(r.y_final[0], kWave.amplitude, 2e-7 * kWave.amplitude);
  EXPECT_EQ(r.y_final, r.events[0].y);
  // Only the output time before the event was reached.
  EXPECT_EQ(r.times, std::vector<double>{0.5 * t_first});
}

TEST_P(IntegratorWithEachMethod, GlobalErrorShrinksAsToleranceTightens) {
  Oscillator osc(kW);
  const TrajectoryRequest req = WaveRequest(10.0 * kPeriod);
  std::vector<double> errors;
  for (double rtol : {1e-4, 1e-6, 1e-8, 1e-10}) {
    // atol scaled with rtol (state is O(1) to O(5)), so the relative test governs throughout.
    const TrajectoryResult r = Integrate(osc, req, Options(rtol, rtol * 1e-2));
    ASSERT_EQ(r.status, Status::kOk) << r.message;
    errors.push_back(
        std::hypot(r.y_final[0] - kWave.Y(req.t_end), (r.y_final[1] - kWave.V(req.t_end)) / kW));
  }
  for (std::size_t i = 1; i < errors.size(); ++i) {
    EXPECT_LT(errors[i], errors[i - 1]) << "rtol step " << i;
  }
  // The required bound. Observed at rtol 1e-10 over ten periods: ERK 4e-12, Adams 5e-9, BDF 3e-8.
  EXPECT_LT(errors.back(), 1e-7);
}

TEST_P(IntegratorWithEachMethod, OutputTimesAreHonouredExactly) {
  Oscillator osc(kW);
  TrajectoryRequest req = WaveRequest(1.7);
  // Values that are not representable in binary and not multiples of any step size.
  req.output_times = {0.1, 0.123456789, 0.5, 0.4 + 1.0 / 3.0, 1.7};
  const TrajectoryResult r = Integrate(osc, req, Options());
  ASSERT_EQ(r.status, Status::kOk) << r.message;
  EXPECT_EQ(r.times, req.output_times);  // bitwise: no drift from interpolation or stepping
  ASSERT_EQ(r.states.size(), r.times.size());
  EXPECT_EQ(r.t_final, req.t_end);
  EXPECT_EQ(r.y_final, r.states.back());
  EXPECT_TRUE(r.message.empty());
}

TEST_P(IntegratorWithEachMethod, FinalTimeIsHitExactlyWithoutOutputTimes) {
  Oscillator osc(kW);
  for (const std::vector<double>& outputs : {std::vector<double>{}, std::vector<double>{0.3}}) {
    TrajectoryRequest req = WaveRequest(1.2345);
    req.output_times = outputs;
    const TrajectoryResult r = Integrate(osc, req, Options());
    ASSERT_EQ(r.status, Status::kOk) << r.message;
    EXPECT_EQ(r.times, outputs);
    EXPECT_EQ(r.t_final, req.t_end);
    ASSERT_EQ(r.y_final.size(), 2u);
    EXPECT_NEAR(r.y_final[0], kWave.Y(req.t_end), 1e-8);
  }
}

TEST_P(IntegratorWithEachMethod, StatsCountStepsAndEveryRhsCall) {
  class Counting : public Oscillator {
   public:
    using Oscillator::Oscillator;
    void Rhs(double t, const double* y, double* dydt) const override {
      ++calls;
      Oscillator::Rhs(t, y, dydt);
    }
    mutable long calls = 0;
  };
  Counting osc(kW);
  TrajectoryRequest req = WaveRequest(5.0 * kPeriod);
  req.output_times = EvenTimes(req.t_end, 10);
  const TrajectoryResult r = Integrate(osc, req, Options());
  ASSERT_EQ(r.status, Status::kOk) << r.message;
  EXPECT_GT(r.stats.steps, 10);
  EXPECT_EQ(r.stats.rhs_evaluations, osc.calls);
  EXPECT_GE(r.stats.failed_steps, 0);
  EXPECT_LT(r.stats.failed_steps, r.stats.steps);
}

std::string MethodTestName(const ::testing::TestParamInfo<Method>& info) {
  switch (info.param) {
    case Method::kCvodeAdams:
      return "CvodeAdams";
    case Method::kCvodeBdf:
      return "CvodeBdf";
    case Method::kArkodeErk:
      return "ArkodeErk";
  }
  return "Unknown";
}

INSTANTIATE_TEST_SUITE_P(AllMethods, IntegratorWithEachMethod,
                         ::testing::Values(Method::kCvodeAdams, Method::kCvodeBdf,
                                           Method::kArkodeErk),
                         MethodTestName);

// ---- BDF-specific ------------------------------------------------------------------------------

TEST(Integrator, BdfCallsTheAnalyticJacobian) {
  StiffRelaxation stiff;
  TrajectoryRequest req;
  req.y0 = {0.0};
  req.t_end = 1.0;
  IntegratorOptions opt;
  opt.method = Method::kCvodeBdf;
  const TrajectoryResult r = Integrate(stiff, req, opt);
  ASSERT_EQ(r.status, Status::kOk) << r.message;
  EXPECT_GT(stiff.jacobian_calls, 0);
}

TEST(Integrator, ExplicitMethodsNeverCallTheJacobian) {
  for (Method m : {Method::kCvodeAdams, Method::kArkodeErk}) {
    StiffRelaxation stiff;
    TrajectoryRequest req;
    req.y0 = {0.0};
    req.t_end = 0.01;  // short: stiffness makes the explicit methods slow, not wrong
    IntegratorOptions opt;
    opt.method = m;
    opt.rtol = 1e-6;
    opt.atol = 1e-9;
    const TrajectoryResult r = Integrate(stiff, req, opt);
    ASSERT_EQ(r.status, Status::kOk) << MethodName(m) << ": " << r.message;
    EXPECT_EQ(stiff.jacobian_calls, 0) << MethodName(m);
  }
}

TEST(Integrator, BdfSolvesAStiffProblemAccuratelyAndCheaply) {
  StiffRelaxation stiff;
  TrajectoryRequest req;
  req.y0 = {0.0};
  req.t_end = 10.0;
  req.output_times = {0.001, 0.01, 0.1, 1.0, 5.0, 10.0};
  IntegratorOptions opt;
  opt.method = Method::kCvodeBdf;
  opt.rtol = 1e-8;
  opt.atol = 1e-10;
  const TrajectoryResult r = Integrate(stiff, req, opt);
  ASSERT_EQ(r.status, Status::kOk) << r.message;
  for (std::size_t k = 0; k < r.times.size(); ++k) {
    // The solution is O(1); at rtol 1e-8 BDF's observed error is 9e-9, 1e-6 leaves a 100x margin.
    EXPECT_NEAR(r.states[k][0], StiffRelaxation::Exact(r.times[k]), 1e-6) << "t = " << r.times[k];
  }
  // An explicit method is held to h ≲ 2.8/λ by stability: ≥ 3500 steps over [0, 10] (ERKStep at
  // this tolerance even gives up with ARK_ERR_FAILURE). BDF's step follows the smooth cos t
  // instead; its ~400 steps show it is really acting implicitly.
  EXPECT_LT(r.stats.steps, 1500);
}

TEST(Integrator, BdfWithoutAnalyticJacobianUsesDifferenceQuotients) {
  class NoJacobian : public StiffRelaxation {
   public:
    [[nodiscard]] bool HasJacobian() const override { return false; }
  };
  NoJacobian stiff;
  TrajectoryRequest req;
  req.y0 = {0.0};
  req.t_end = 2.0;
  IntegratorOptions opt;
  opt.method = Method::kCvodeBdf;
  opt.rtol = 1e-8;
  opt.atol = 1e-10;
  const TrajectoryResult r = Integrate(stiff, req, opt);
  ASSERT_EQ(r.status, Status::kOk) << r.message;
  EXPECT_EQ(stiff.jacobian_calls, 0);
  EXPECT_NEAR(r.y_final[0], StiffRelaxation::Exact(2.0), 1e-6);
}

}  // namespace
}  // namespace magpend
