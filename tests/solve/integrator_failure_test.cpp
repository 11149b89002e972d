// How Integrate() reports what goes wrong: invalid options and requests, solver failures, and
// non-finite or throwing user code, always as a result with a message, never a crash. Also the
// method names.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>
#include <string>
#include <vector>

#include "core/solve/integrator.hpp"
#include "core/solve/ode.hpp"

namespace magpend {
namespace {

using Status = TrajectoryResult::Status;

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// gmock's HasSubstr without linking gmock (test_solve links gtest_main only).
::testing::AssertionResult Contains(const std::string& text, const std::string& part) {
  if (text.find(part) != std::string::npos) return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure() << "\"" << text << "\" does not contain \"" << part << "\"";
}

class Oscillator : public OdeSystem {
 public:
  [[nodiscard]] std::size_t Dimension() const override { return 2; }
  void Rhs(double /*t*/, const double* y, double* dydt) const override {
    dydt[0] = y[1];
    dydt[1] = -y[0];
  }
};

// Fine until t_bad, then its derivative is NaN.
class GoesBad : public OdeSystem {
 public:
  explicit GoesBad(double t_bad) : t_bad_(t_bad) {}
  [[nodiscard]] std::size_t Dimension() const override { return 1; }
  void Rhs(double t, const double* /*y*/, double* dydt) const override {
    dydt[0] = t < t_bad_ ? 1.0 : kNaN;
  }

 private:
  double t_bad_;
};

class Throws : public OdeSystem {
 public:
  [[nodiscard]] std::size_t Dimension() const override { return 1; }
  void Rhs(double t, const double* /*y*/, double* dydt) const override {
    if (t > 0.25) throw std::runtime_error("model exploded");
    dydt[0] = 1.0;
  }
};

TrajectoryRequest OscillatorRequest(double t_end) {
  TrajectoryRequest req;
  req.y0 = {1.0, 0.0};
  req.t_end = t_end;
  return req;
}

const Method kAllMethods[] = {Method::kCvodeAdams, Method::kCvodeBdf, Method::kArkodeErk};

// Element-wise equality in which NaN equals NaN (one bad input is a NaN in y0).
bool SameValues(const std::vector<double>& a, const std::vector<double>& b) {
  if (a.size() != b.size()) return false;
  for (std::size_t i = 0; i < a.size(); ++i) {
    if (!(a[i] == b[i] || (std::isnan(a[i]) && std::isnan(b[i])))) return false;
  }
  return true;
}

// ---- solver failures ---------------------------------------------------------------------------

TEST(Integrator, TooFewStepsFailsWithTheFlagName) {
  const Oscillator osc;
  const TrajectoryRequest req = OscillatorRequest(1000.0);
  for (Method m : kAllMethods) {
    IntegratorOptions opt;
    opt.method = m;
    opt.max_steps = 10;
    const TrajectoryResult r = Integrate(osc, req, opt);
    SCOPED_TRACE(MethodName(m));
    EXPECT_EQ(r.status, Status::kFailed);
    EXPECT_FALSE(r.ok());
    const char* flag = m == Method::kArkodeErk ? "ERKStepEvolve: ARK_TOO_MUCH_WORK at t = "
                                               : "CVode: CV_TOO_MUCH_WORK at t = ";
    EXPECT_TRUE(Contains(r.message, flag));
    EXPECT_EQ(r.stats.steps, 10);
    // Nothing was returned successfully, so the last good state is the initial one.
    EXPECT_EQ(r.t_final, req.t0);
    EXPECT_EQ(r.y_final, req.y0);
  }
}

TEST(Integrator, FailureKeepsWhatWasReachedBeforeIt) {
  const Oscillator osc;
  TrajectoryRequest req = OscillatorRequest(1000.0);
  req.output_times = {0.5, 1000.0};
  for (Method m : kAllMethods) {
    IntegratorOptions opt;
    opt.method = m;
    opt.rtol = 1e-6;
    opt.atol = 1e-9;
    opt.max_steps = 200;  // plenty for [0, 0.5], far too few for [0.5, 1000]
    const TrajectoryResult r = Integrate(osc, req, opt);
    SCOPED_TRACE(MethodName(m));
    EXPECT_EQ(r.status, Status::kFailed);
    EXPECT_TRUE(Contains(r.message, "TOO_MUCH_WORK"));
    EXPECT_EQ(r.times, std::vector<double>{0.5});
    EXPECT_EQ(r.t_final, 0.5);
    ASSERT_EQ(r.states.size(), 1u);
    EXPECT_EQ(r.y_final, r.states[0]);
    EXPECT_NEAR(r.y_final[0], std::cos(0.5), 1e-4);  // rtol 1e-6 over half a radian
  }
}

TEST(Integrator, NonFiniteRightHandSideFailsInsteadOfCrashing) {
  for (Method m : kAllMethods) {
    for (double t_bad : {0.0, 0.5}) {  // bad from the first call, and bad later on
      const GoesBad system(t_bad);
      TrajectoryRequest req;
      req.y0 = {0.0};
      req.t_end = 1.0;
      req.output_times = {0.25, 1.0};
      IntegratorOptions opt;
      opt.method = m;
      const TrajectoryResult r = Integrate(system, req, opt);
      SCOPED_TRACE(std::string(MethodName(m)) + ", t_bad = " + std::to_string(t_bad));
      EXPECT_EQ(r.status, Status::kFailed);
      EXPECT_TRUE(Contains(r.message, "non-finite"));
      EXPECT_LE(r.t_final, std::max(t_bad, 0.25));
      for (double v : r.y_final) EXPECT_TRUE(std::isfinite(v));
    }
  }
}

TEST(Integrator, ExceptionFromTheModelBecomesAFailure) {
  const Throws system;
  TrajectoryRequest req;
  req.y0 = {0.0};
  req.t_end = 1.0;
  for (Method m : kAllMethods) {
    IntegratorOptions opt;
    opt.method = m;
    const TrajectoryResult r = Integrate(system, req, opt);
    SCOPED_TRACE(MethodName(m));
    EXPECT_EQ(r.status, Status::kFailed);
    EXPECT_TRUE(Contains(r.message, "model exploded"));
  }
}

TEST(Integrator, NonFiniteEventFunctionFails) {
  const Oscillator osc;
  TrajectoryRequest req = OscillatorRequest(2.0);
  req.events.push_back(
      Event{[](double t, const double*) { return t < 1.0 ? 1.0 : kNaN; }, 0, false});
  for (Method m : kAllMethods) {
    IntegratorOptions opt;
    opt.method = m;
    const TrajectoryResult r = Integrate(osc, req, opt);
    SCOPED_TRACE(MethodName(m));
    EXPECT_EQ(r.status, Status::kFailed);
    EXPECT_TRUE(Contains(r.message, "event 0 returned a non-finite value"));
  }
}

// ---- invalid input -----------------------------------------------------------------------------

struct BadInput {
  const char* what;
  TrajectoryRequest req;
  IntegratorOptions opt;
  const char* expected;  // substring the message must contain
};

std::vector<BadInput> BadInputs() {
  const TrajectoryRequest good = [] {
    TrajectoryRequest r = OscillatorRequest(2.0);
    r.output_times = {0.5, 1.0};
    return r;
  }();
  std::vector<BadInput> cases;
  // The edit comes last so that each case reads: what is wrong, what the message must say, how.
  auto add_req = [&](const char* what, const char* expected, auto edit) {
    BadInput c{what, good, IntegratorOptions{}, expected};
    edit(c.req);
    cases.push_back(c);
  };
  auto add_opt = [&](const char* what, const char* expected, auto edit) {
    BadInput c{what, good, IntegratorOptions{}, expected};
    edit(c.opt);
    cases.push_back(c);
  };
  using Req = TrajectoryRequest&;
  using Opt = IntegratorOptions&;
  add_req("y0 too short", "y0 has 1 values", [](Req r) { r.y0 = {1.0}; });
  add_req("y0 NaN", "y0[1] is not finite", [](Req r) { r.y0[1] = kNaN; });
  add_req("t_end == t0", "t_end = 0 must be > t0", [](Req r) { r = OscillatorRequest(0.0); });
  add_req("t_end < t0", "must be > t0", [](Req r) { r = OscillatorRequest(-1.0); });
  add_req("outputs decreasing", "strictly increasing", [](Req r) { r.output_times = {1.0, 0.5}; });
  add_req("outputs repeated", "strictly increasing", [](Req r) { r.output_times = {0.5, 0.5}; });
  add_req("output at t0", "output_times[0] = 0 is outside (t0, t_end]", [](Req r) {
    r.output_times = {0.0, 1.0};
  });
  add_req("output past t_end", "output_times[1] = 2.5 is outside", [](Req r) {
    r.output_times = {1.0, 2.5};
  });
  add_req("empty event", "events[0] has an empty function",
          [](Req r) { r.events.push_back(Event{}); });
  add_req("bad direction", "events[0].direction = 2", [](Req r) {
    r.events.push_back(Event{[](double, const double*) { return 1.0; }, 2, false});
  });
  add_opt("rtol 0", "rtol = 0 must be in (0, 1e-2]", [](Opt o) { o.rtol = 0.0; });
  add_opt("rtol loose", "rtol = 0.1 must be in (0, 1e-2]", [](Opt o) { o.rtol = 0.1; });
  add_opt("rtol NaN", "rtol = nan must be in", [](Opt o) { o.rtol = kNaN; });
  add_opt("atol 0", "atol = 0 must be finite and > 0", [](Opt o) { o.atol = 0.0; });
  add_opt("max_steps 0", "max_steps = 0 must be >= 1", [](Opt o) { o.max_steps = 0; });
  add_opt("max_step < 0", "max_step = -1 must be finite and >= 0", [](Opt o) { o.max_step = -1; });
  add_opt("erk_order 1", "erk_order = 1 must be in 2..8", [](Opt o) { o.erk_order = 1; });
  add_opt("erk_order 9", "erk_order = 9 must be in 2..8", [](Opt o) { o.erk_order = 9; });
  add_opt("erk_order 7", "erk_order = 7 is not available", [](Opt o) { o.erk_order = 7; });
  return cases;
}

TEST(Integrator, InvalidInputIsRejectedWithAMessageNamingTheProblem) {
  const Oscillator osc;
  for (const BadInput& c : BadInputs()) {
    for (Method m : kAllMethods) {
      IntegratorOptions opt = c.opt;
      opt.method = m;
      const TrajectoryResult r = Integrate(osc, c.req, opt);
      SCOPED_TRACE(std::string(c.what) + " / " + MethodName(m));
      EXPECT_EQ(r.status, Status::kInvalidInput);
      EXPECT_FALSE(r.ok());
      EXPECT_TRUE(Contains(r.message, c.expected));
      EXPECT_TRUE(r.times.empty());
      EXPECT_EQ(r.stats.steps, 0);
      EXPECT_EQ(r.t_final, c.req.t0);
      EXPECT_TRUE(SameValues(r.y_final, c.req.y0));
    }
  }
}

TEST(Integrator, OptionsValidityNamesTheFieldAndBound) {
  IntegratorOptions opt;
  std::string why = "untouched";
  EXPECT_TRUE(opt.IsValid(&why));
  EXPECT_EQ(why, "untouched");
  EXPECT_TRUE(opt.IsValid(nullptr));
  for (int order : {2, 3, 4, 5, 6, 8}) {
    opt.erk_order = order;
    EXPECT_TRUE(opt.IsValid(&why)) << order;
  }
  opt.erk_order = 7;
  EXPECT_FALSE(opt.IsValid(nullptr));
  EXPECT_FALSE(opt.IsValid(&why));
  EXPECT_TRUE(Contains(why, "2, 3, 4, 5, 6 and 8"));
  opt = IntegratorOptions{};
  opt.max_step = 0.5;  // a positive limit is fine and is applied
  EXPECT_TRUE(opt.IsValid(&why));
}

TEST(Integrator, EveryValidErkOrderRunsAndHigherOrdersNeedFewerSteps) {
  class Counting : public Oscillator {
   public:
    void Rhs(double t, const double* y, double* dydt) const override {
      ++calls;
      Oscillator::Rhs(t, y, dydt);
    }
    mutable long calls = 0;
  };
  const TrajectoryRequest req = OscillatorRequest(2.0 * std::numbers::pi);
  long previous_steps = 0;
  for (int order : {2, 3, 4, 5, 6, 8}) {
    const Counting osc;
    IntegratorOptions opt;
    opt.erk_order = order;
    opt.rtol = 1e-7;
    opt.atol = 1e-10;
    const TrajectoryResult r = Integrate(osc, req, opt);
    ASSERT_EQ(r.status, Status::kOk) << order << ": " << r.message;
    EXPECT_EQ(r.stats.rhs_evaluations, osc.calls) << order;  // also for the repaired order-6 table
    // One period at rtol 1e-7: observed errors are 1e-9 (order 6) to 3e-7 (orders 2, 3); 1e-5
    // only asks that every order really integrates the problem.
    EXPECT_NEAR(r.y_final[0], 1.0, 1e-5) << order;
    EXPECT_NEAR(r.y_final[1], 0.0, 1e-5) << order;
    // The step count falls strictly with the order (observed 19378, 739, 254, 65, 52, 43). This
    // also guards the Verner 8-5-6 repair in integrator.cpp: unrepaired, 6.4's order 6 takes 136
    // steps here, twice as many as order 5.
    if (previous_steps > 0) {
      EXPECT_LT(r.stats.steps, previous_steps) << order;
    }
    previous_steps = r.stats.steps;
  }
}

TEST(Integrator, HighErkOrdersMeetTightTolerances) {
  // Per-order accuracy at rtol 1e-10 over five periods. Without the Verner 8-5-6 repair, 6.4's
  // order 6 behaves as order 3 and ends 1.5e-7 off, 15x outside the bound below.
  const Oscillator osc;
  const TrajectoryRequest req = OscillatorRequest(10.0 * std::numbers::pi);
  for (int order : {5, 6, 8}) {
    IntegratorOptions opt;
    opt.erk_order = order;
    opt.rtol = 1e-10;
    opt.atol = 1e-13;
    const TrajectoryResult r = Integrate(osc, req, opt);
    ASSERT_EQ(r.status, Status::kOk) << order << ": " << r.message;
    // Observed: 1.2e-10 (order 5), 2e-11 (6), 3e-12 (8); 1e-8 leaves an 80x margin.
    EXPECT_LT(std::hypot(r.y_final[0] - 1.0, r.y_final[1]), 1e-8) << order;
  }
}

TEST(Integrator, MaxStepLimitsTheStepSize) {
  const Oscillator osc;
  const TrajectoryRequest req = OscillatorRequest(10.0);
  for (Method m : kAllMethods) {
    IntegratorOptions opt;
    opt.method = m;
    opt.rtol = 1e-4;
    opt.atol = 1e-6;
    opt.max_step = 0.01;
    const TrajectoryResult r = Integrate(osc, req, opt);
    ASSERT_EQ(r.status, Status::kOk) << MethodName(m) << ": " << r.message;
    EXPECT_GE(r.stats.steps, 1000) << MethodName(m);  // 10 / 0.01
  }
}

// ---- names -------------------------------------------------------------------------------------

TEST(Integrator, MethodNamesRoundTrip) {
  EXPECT_STREQ(MethodName(Method::kCvodeAdams), "cvode-adams");
  EXPECT_STREQ(MethodName(Method::kCvodeBdf), "cvode-bdf");
  EXPECT_STREQ(MethodName(Method::kArkodeErk), "arkode-erk");
  for (Method m : kAllMethods) {
    Method parsed = m == Method::kArkodeErk ? Method::kCvodeAdams : Method::kArkodeErk;
    ASSERT_TRUE(ParseMethod(MethodName(m), &parsed));
    EXPECT_EQ(parsed, m);
  }
}

TEST(Integrator, UnknownMethodNameIsRejected) {
  Method m = Method::kCvodeBdf;
  EXPECT_FALSE(ParseMethod("cvode", &m));
  EXPECT_FALSE(ParseMethod("CVODE-BDF", &m));
  EXPECT_FALSE(ParseMethod("", &m));
  EXPECT_EQ(m, Method::kCvodeBdf);
}

}  // namespace
}  // namespace magpend
