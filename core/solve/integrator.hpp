// integrator.hpp: single trajectories of any OdeSystem through SUNDIALS (the reference path).
//
// Methods: CVODE with Adams–Moulton (non-stiff, fixed-point iteration), CVODE with BDF (stiff,
// Newton with a dense direct solver and the system's analytic Jacobian when it has one, difference
// quotients otherwise), and ARKODE's ERKStep (explicit Runge–Kutta with ARKODE's default table for
// the order; the default order 8 is Fehlberg's 13-stage 7(8) pair in SUNDIALS 6.4, Verner's
// 13-stage 8(7) pair in later releases). Hindmarsh et al., "SUNDIALS: Suite of nonlinear and
// differential/algebraic equation solvers", ACM TOMS 31 (2005); Gardner et al., "Enabling new
// flexibility in the SUNDIALS suite", ACM TOMS 48 (2022).
//
// Output is dense at requested times (the integrator steps past them and interpolates, except at
// t_end, which it hits exactly); events are zeros of scalar functions g(t, y) located by SUNDIALS'
// root finder with a direction filter (e.g. local maxima of θ are zeros of θ̇ crossed downwards).
// A g that is exactly zero at t0 is not reported there; it becomes active once it leaves zero.
// Every SUNDIALS call is checked: a failure ends the run with status kFailed and a message naming
// the call and the flag (e.g. "CVode: CV_TOO_MUCH_WORK at t = 3.2"), never with a crash or a NaN.
// A non-finite derivative, state or event value, or an exception thrown by the system or an event
// function, also ends the run with kFailed and says so in the message.
//
//   IntegratorOptions opt;  opt.method = Method::kArkodeErk;  opt.rtol = 1e-10;
//   TrajectoryRequest req{.t0 = 0, .y0 = {0.5, 0}, .t_end = 10, .output_times = {1, 2, 10}};
//   TrajectoryResult r = Integrate(system, req, opt);   // r.ok(), r.states[k], r.events
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "core/solve/ode.hpp"

namespace magpend {

enum class Method {
  kCvodeAdams,  // CVODE, Adams–Moulton orders 1–12, fixed-point nonlinear solver.
  kCvodeBdf,    // CVODE, BDF orders 1–5, Newton + dense linear solver.
  kArkodeErk,   // ARKODE ERKStep, explicit RK (ARKODE's default table for erk_order).
};

// "cvode-adams", "cvode-bdf", "arkode-erk".
const char* MethodName(Method m);
// Parses a name produced by MethodName; returns false for an unknown name.
bool ParseMethod(const std::string& name, Method* out);

struct IntegratorOptions {
  Method method = Method::kArkodeErk;  // which SUNDIALS integrator runs the trajectory
  double rtol = 1e-10;                 // relative tolerance, (0, 1e-2]
  double atol = 1e-12;                 // absolute tolerance per component, > 0
  long max_steps = 1000000;            // internal steps allowed per output interval, >= 1
  double max_step = 0.0;               // largest internal step in time units, 0 = no limit
  int erk_order = 6;                   // ARKODE ERK method order: 2, 3, 4, 5, 6 or 8 (no default
                                       // table of order 7 in ARKODE 6.4). 6 (Verner 6(5), repaired
                                       // here) by default: on the pendulum the order-8 table fails
                                       // with ARK_ERR_FAILURE at rtol 1e-8 and is slower where it
                                       // succeeds (bench_integrators)
  // False, with a message naming the field and the bound in *why (when not null), if out of range.
  bool IsValid(std::string* why) const;
  // "SUNDIALS arkode-erk, rtol 1e-10, atol 1e-12": how results name the solver they used.
  [[nodiscard]] std::string Describe() const;
};

// A scalar event function g(t, y). Its zeros are located during integration.
struct Event {
  std::function<double(double t, const double* y)> g;
  int direction = 0;      // +1: only g rising through 0, -1: only falling, 0: both
  bool terminal = false;  // stop the integration at the first accepted zero
};

struct TrajectoryRequest {
  double t0 = 0.0;                   // initial time
  std::vector<double> y0;            // initial state, OdeSystem::Dimension() values
  double t_end = 0.0;                // final time, > t0
  std::vector<double> output_times;  // strictly increasing, within (t0, t_end]; may be empty
  std::vector<Event> events;         // may be empty
  bool record_event_states = true;   // store y at each event in EventHit::y
};

struct EventHit {
  double t = 0.0;         // time of the zero
  int index = 0;          // which event in TrajectoryRequest::events
  int direction = 0;      // +1 rising, -1 falling
  std::vector<double> y;  // state at t (empty unless record_event_states)
};

struct SolverStats {
  long steps = 0;            // internal steps taken
  long rhs_evaluations = 0;  // calls of OdeSystem::Rhs made by the integrator (including
                             // BDF's difference-quotient Jacobians)
  long failed_steps = 0;     // error-test failures
};

struct TrajectoryResult {
  enum class Status { kOk, kStoppedByEvent, kFailed, kInvalidInput };
  Status status = Status::kOk;
  std::string message;                      // empty when kOk; names the call and flag otherwise
  std::vector<double> times;                // the output_times reached
  std::vector<std::vector<double>> states;  // states[k] at times[k]
  std::vector<EventHit> events;             // in time order
  double t_final = 0.0;                     // last time reached: t_end, the terminal event, or on
                                            // failure the last output time or event (or t0)
  std::vector<double> y_final;              // state at t_final
  SolverStats stats;
  [[nodiscard]] bool ok() const {
    return status == Status::kOk || status == Status::kStoppedByEvent;
  }
};

// The SUNDIALS version this build links, e.g. "6.4.1".
const char* SundialsVersion();

// Integrates system from req.t0 to req.t_end (or the first terminal event).
TrajectoryResult Integrate(const OdeSystem& system, const TrajectoryRequest& req,
                           const IntegratorOptions& options);

}  // namespace magpend
