// integrator.cpp: the SUNDIALS-backed reference integrator (see integrator.hpp for the contract).
#include "core/solve/integrator.hpp"

#include <arkode/arkode.h>
#include <arkode/arkode_butcher_erk.h>
#include <arkode/arkode_erkstep.h>
#include <cvode/cvode.h>
#include <cvode/cvode_ls.h>
#include <nvector/nvector_serial.h>
#include <sundials/sundials_context.h>
#include <sundials/sundials_types.h>
#include <sundials/sundials_version.h>
#include <sunlinsol/sunlinsol_dense.h>
#include <sunmatrix/sunmatrix_dense.h>
#include <sunnonlinsol/sunnonlinsol_fixedpoint.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <memory>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

#include "core/io/format.hpp"

// SUNDIALS 7.1 deprecated the ERKStep* spellings in favour of the shared ARKode* ones. They still
// work there; keep the one spelling that also builds against 6.4 (Debian 12) and silence only the
// deprecation notice, only on the versions that emit it.
#if SUNDIALS_VERSION_MAJOR >= 7
#pragma GCC diagnostic ignored "-Wdeprecated-declarations"
#endif

namespace magpend {
namespace {

// OdeSystem speaks double; handing SUNDIALS' arrays straight to it is only valid in the (default,
// Debian-packaged) double-precision build.
static_assert(std::is_same_v<sunrealtype, double>,
              "magpend needs SUNDIALS built with double precision");

// ---- ownership ---------------------------------------------------------------------------------

struct ContextFree {
  void operator()(SUNContext c) const noexcept { SUNContext_Free(&c); }
};
struct VectorFree {
  void operator()(N_Vector v) const noexcept { N_VDestroy(v); }
};
struct MatrixFree {
  void operator()(SUNMatrix m) const noexcept { SUNMatDestroy(m); }
};
struct LinearSolverFree {
  void operator()(SUNLinearSolver s) const noexcept { SUNLinSolFree(s); }
};
struct NonlinearSolverFree {
  void operator()(SUNNonlinearSolver s) const noexcept { SUNNonlinSolFree(s); }
};
struct CvodeFree {
  void operator()(void* mem) const noexcept { CVodeFree(&mem); }
};
struct ErkFree {
  void operator()(void* mem) const noexcept { ERKStepFree(&mem); }
};
struct ButcherTableFree {
  void operator()(ARKodeButcherTable b) const noexcept { ARKodeButcherTable_Free(b); }
};
// The *GetReturnFlagName functions hand back a malloc'ed string the caller must free.
struct CStringFree {
  void operator()(char* s) const noexcept { std::free(s); }
};

using ContextPtr = std::unique_ptr<std::remove_pointer_t<SUNContext>, ContextFree>;
using VectorPtr = std::unique_ptr<std::remove_pointer_t<N_Vector>, VectorFree>;
using MatrixPtr = std::unique_ptr<std::remove_pointer_t<SUNMatrix>, MatrixFree>;
using LinearSolverPtr = std::unique_ptr<std::remove_pointer_t<SUNLinearSolver>, LinearSolverFree>;
using NonlinearSolverPtr =
    std::unique_ptr<std::remove_pointer_t<SUNNonlinearSolver>, NonlinearSolverFree>;
using CvodeMemPtr = std::unique_ptr<void, CvodeFree>;
using ErkMemPtr = std::unique_ptr<void, ErkFree>;

using ButcherTablePtr = std::unique_ptr<ARKodeButcherTableMem, ButcherTableFree>;

using FlagNamer = char* (*)(long int);

std::string FlagName(FlagNamer namer, int flag) {
  std::unique_ptr<char, CStringFree> name(namer(flag));
  if (name == nullptr) return "flag " + std::to_string(flag);
  return name.get();
}

// ---- callbacks ---------------------------------------------------------------------------------

// What the C callbacks need, plus what they learned: SUNDIALS only sees a return code, so the
// reason behind it is parked here and folded into the failure message.
struct CallbackData {
  const OdeSystem* system = nullptr;
  const std::vector<Event>* events = nullptr;
  std::size_t n = 0;
  std::vector<double> jacobian_row_major;
  std::string callback_problem;  // first problem raised inside a user callback
  int non_finite_rhs = 0;        // non-finite derivatives seen so far in this run
  bool rhs_fatal = false;        // once set, every right-hand side call fails
  std::string solver_message;    // last error text SUNDIALS reported through the handler

  void NoteProblem(std::string what) {
    if (callback_problem.empty()) callback_problem = std::move(what);
  }
};

// Returns the index of the first non-finite entry, or n when all are finite.
std::size_t FirstNonFinite(const double* v, std::size_t n) {
  for (std::size_t i = 0; i < n; ++i) {
    if (!std::isfinite(v[i])) return i;
  }
  return n;
}

// How many non-finite derivatives a run may produce before they count as fatal; see RhsCallback.
constexpr int kNonFiniteRhsBudget = 100;

// A non-finite derivative is first reported as recoverable (+1): the usual cause is a trial step
// that overshot into a region where the model is undefined, and CVODE then retries with a smaller
// step (ERKStep cannot retry and stops with ARK_UNREC_RHSFUNC_ERR). At a genuine singularity CVODE
// would creep towards it, one tiny step and one failed evaluation at a time, until max_steps; the
// budget turns that into a prompt failure. Exceptions must not unwind through SUNDIALS' C frames,
// so they end the run at once. Fatal is sticky: CVODE's fixed-point iteration (6.4) treats a
// negative return like a convergence failure and retries with a smaller step, so every later call
// must fail too for the run to end (after MXNCF = 10 tries, with CV_CONV_FAILURE).
int RhsCallback(sunrealtype t, N_Vector y, N_Vector ydot, void* user_data) {
  auto* data = static_cast<CallbackData*>(user_data);
  if (data->rhs_fatal) return -1;
  double* dydt = N_VGetArrayPointer(ydot);
  try {
    data->system->Rhs(t, N_VGetArrayPointer(y), dydt);
  } catch (const std::exception& e) {
    data->NoteProblem("right-hand side threw at t = " + FormatNumber(t, 10) + ": " + e.what());
    data->rhs_fatal = true;
    return -1;
  } catch (...) {
    data->NoteProblem("right-hand side threw a non-standard exception at t = " +
                      FormatNumber(t, 10));
    data->rhs_fatal = true;
    return -1;
  }
  const std::size_t bad = FirstNonFinite(dydt, data->n);
  if (bad != data->n) {
    data->NoteProblem("right-hand side returned a non-finite value (component " +
                      std::to_string(bad) + ") at t = " + FormatNumber(t, 10));
    if (++data->non_finite_rhs >= kNonFiniteRhsBudget) {
      data->rhs_fatal = true;
      return -1;
    }
    return 1;
  }
  return 0;
}

// A non-finite g would make the root finder's sign tests meaningless, so it ends the run.
int RootCallback(sunrealtype t, N_Vector y, sunrealtype* gout, void* user_data) {
  auto* data = static_cast<CallbackData*>(user_data);
  const double* yv = N_VGetArrayPointer(y);
  const std::vector<Event>& events = *data->events;
  for (std::size_t i = 0; i < events.size(); ++i) {
    try {
      gout[i] = events[i].g(t, yv);
    } catch (const std::exception& e) {
      data->NoteProblem("event " + std::to_string(i) + " threw at t = " + FormatNumber(t, 10) +
                        ": " + e.what());
      return -1;
    } catch (...) {
      data->NoteProblem("event " + std::to_string(i) +
                        " threw a non-standard exception at t = " + FormatNumber(t, 10));
      return -1;
    }
    if (!std::isfinite(gout[i])) {
      data->NoteProblem("event " + std::to_string(i) +
                        " returned a non-finite value at t = " + FormatNumber(t, 10));
      return -1;
    }
  }
  return 0;
}

// OdeSystem fills row-major; SUNDIALS' dense matrix is column-major.
int JacobianCallback(sunrealtype t, N_Vector y, N_Vector /*fy*/, SUNMatrix jac, void* user_data,
                     N_Vector /*tmp1*/, N_Vector /*tmp2*/, N_Vector /*tmp3*/) {
  auto* data = static_cast<CallbackData*>(user_data);
  const std::size_t n = data->n;
  std::vector<double>& buf = data->jacobian_row_major;
  try {
    data->system->Jacobian(t, N_VGetArrayPointer(y), buf.data());
  } catch (const std::exception& e) {
    data->NoteProblem("Jacobian threw at t = " + FormatNumber(t, 10) + ": " + e.what());
    return -1;
  } catch (...) {
    data->NoteProblem("Jacobian threw a non-standard exception at t = " + FormatNumber(t, 10));
    return -1;
  }
  if (FirstNonFinite(buf.data(), n * n) != n * n) {
    data->NoteProblem("Jacobian returned a non-finite entry at t = " + FormatNumber(t, 10));
    return 1;  // recoverable: CVODE retries with a smaller step, as for the right-hand side
  }
  for (std::size_t j = 0; j < n; ++j) {
    sunrealtype* column = SUNDenseMatrix_Column(jac, static_cast<sunindextype>(j));
    for (std::size_t i = 0; i < n; ++i) column[i] = buf[i * n + j];
  }
  return 0;
}

#if SUNDIALS_VERSION_MAJOR >= 7
void ErrorHandler(int /*line*/, const char* func, const char* /*file*/, const char* msg,
                  SUNErrCode /*code*/, void* user_data, SUNContext /*ctx*/) {
  auto* data = static_cast<CallbackData*>(user_data);
  data->solver_message = std::string(func ? func : "?") + ": " + (msg ? msg : "");
}
#else
// Warnings (e.g. "t + h = t") are dropped: they are advisory, and printing them would break the
// headless pipeline's promise of a quiet stderr. Errors are kept for the failure message.
void ErrorHandler(int error_code, const char* module, const char* function, char* msg,
                  void* user_data) {
  if (error_code == CV_WARNING) return;  // ARK_WARNING has the same value
  auto* data = static_cast<CallbackData*>(user_data);
  data->solver_message = std::string(module ? module : "?") + "::" + (function ? function : "?") +
                         ": " + (msg ? msg : "");
}
#endif

// ---- validation --------------------------------------------------------------------------------

bool ValidateRequest(const OdeSystem& system, const TrajectoryRequest& req, std::string* why) {
  const std::size_t n = system.Dimension();
  if (n == 0) {
    *why = "system dimension is 0";
    return false;
  }
  if (req.y0.size() != n) {
    *why = "y0 has " + std::to_string(req.y0.size()) + " values but the system dimension is " +
           std::to_string(n);
    return false;
  }
  const std::size_t bad = FirstNonFinite(req.y0.data(), n);
  if (bad != n) {
    *why = "y0[" + std::to_string(bad) + "] is not finite";
    return false;
  }
  if (!std::isfinite(req.t0) || !std::isfinite(req.t_end)) {
    *why = "t0 and t_end must be finite (t0 = " + FormatNumber(req.t0) +
           ", t_end = " + FormatNumber(req.t_end, 10) + ")";
    return false;
  }
  if (!(req.t_end > req.t0)) {
    *why = "t_end = " + FormatNumber(req.t_end, 10) + " must be > t0 = " + FormatNumber(req.t0);
    return false;
  }
  double previous = req.t0;
  for (std::size_t k = 0; k < req.output_times.size(); ++k) {
    const double t = req.output_times[k];
    if (!(t > req.t0 && t <= req.t_end)) {
      *why = "output_times[" + std::to_string(k) + "] = " + FormatNumber(t, 10) +
             " is outside (t0, t_end] = (" + FormatNumber(req.t0) + ", " +
             FormatNumber(req.t_end, 10) + "]";
      return false;
    }
    if (k > 0 && !(t > previous)) {
      *why = "output_times must be strictly increasing: output_times[" + std::to_string(k) +
             "] = " + FormatNumber(t, 10) + " <= output_times[" + std::to_string(k - 1) +
             "] = " + FormatNumber(previous, 10);
      return false;
    }
    previous = t;
  }
  for (std::size_t i = 0; i < req.events.size(); ++i) {
    if (!req.events[i].g) {
      *why = "events[" + std::to_string(i) + "] has an empty function g";
      return false;
    }
    const int d = req.events[i].direction;
    if (d != -1 && d != 0 && d != 1) {
      *why = "events[" + std::to_string(i) + "].direction = " + std::to_string(d) +
             " must be -1, 0 or +1";
      return false;
    }
  }
  return true;
}

// ---- the run -----------------------------------------------------------------------------------

// The handful of entry points that differ between CVODE and ERKStep; their signatures match, so
// one output/event loop serves both.
struct Stepper {
  const char* evolve_name;
  void* mem;
  int (*evolve)(void*, sunrealtype, N_Vector, sunrealtype*, int);
  const char* root_info_name;
  int (*root_info)(void*, int*);
  FlagNamer flag_name;
  int normal_task;
  int root_return;
};

class Run {
 public:
  Run(const TrajectoryRequest& req, CallbackData* data, TrajectoryResult* result)
      : req_(req), data_(data), result_(result), last_t_(req.t0), last_y_(req.y0) {}

  // Checks a setup call; on failure fills the result and returns false.
  bool Check(int flag, const char* call, FlagNamer namer) {
    if (flag == 0) return true;  // CV_SUCCESS, ARK_SUCCESS, CVLS_SUCCESS are all 0
    Fail(std::string(call) + ": " + FlagName(namer, flag));
    return false;
  }
  bool CheckCreated(const void* p, const char* call) {
    if (p != nullptr) return true;
    Fail(std::string(call) + " returned NULL");
    return false;
  }
  // For calls whose codes have no *GetReturnFlagName.
  bool CheckCode(int code, const char* call) {
    if (code == 0) return true;
    Fail(std::string(call) + " returned " + std::to_string(code));
    return false;
  }

  void Drive(const Stepper& s, N_Vector y) {
    const std::size_t n = data_->n;
    double* yv = N_VGetArrayPointer(y);
    std::vector<int> roots_found(req_.events.size(), 0);

    // The last interval always ends at t_end (the stop time), whether or not it is an output.
    std::vector<double> targets = req_.output_times;
    const bool t_end_is_output = !targets.empty() && targets.back() == req_.t_end;
    if (!t_end_is_output) targets.push_back(req_.t_end);

    for (std::size_t k = 0; k < targets.size(); ++k) {
      const double target = targets[k];
      for (;;) {
        data_->callback_problem.clear();
        data_->solver_message.clear();
        sunrealtype t_reached = last_t_;
        const int flag = s.evolve(s.mem, target, y, &t_reached, s.normal_task);
        if (flag < 0) {
          std::string msg = std::string(s.evolve_name) + ": " + FlagName(s.flag_name, flag) +
                            " at t = " + FormatNumber(t_reached, 10);
          Fail(std::move(msg));
          return;
        }
        const std::size_t bad = FirstNonFinite(yv, n);
        if (bad != n) {
          Fail(std::string(s.evolve_name) + " produced a non-finite state (component " +
               std::to_string(bad) + ") at t = " + FormatNumber(t_reached, 10));
          return;
        }
        last_t_ = t_reached;
        last_y_.assign(yv, yv + n);
        if (flag != s.root_return) break;  // reached target (success or stop time)

        const int root_flag = s.root_info(s.mem, roots_found.data());
        if (!Check(root_flag, s.root_info_name, s.flag_name)) return;
        bool stop = false;
        for (std::size_t i = 0; i < roots_found.size(); ++i) {
          if (roots_found[i] == 0) continue;
          EventHit hit;
          hit.t = t_reached;
          hit.index = static_cast<int>(i);
          hit.direction = roots_found[i] > 0 ? 1 : -1;
          if (req_.record_event_states) hit.y = last_y_;
          result_->events.push_back(std::move(hit));
          stop = stop || req_.events[i].terminal;
        }
        if (stop) {
          result_->status = TrajectoryResult::Status::kStoppedByEvent;
          Finish();
          return;
        }
      }
      if (k < req_.output_times.size()) {
        // CV_NORMAL / ARK_NORMAL return exactly at tout (interpolated, or the stop time itself),
        // so the requested value is the time of this state.
        result_->times.push_back(target);
        result_->states.push_back(last_y_);
      }
    }
    Finish();
  }

  void Finish() {
    result_->t_final = last_t_;
    result_->y_final = last_y_;
  }

 private:
  void Fail(std::string msg) {
    if (!data_->solver_message.empty()) msg += " (" + data_->solver_message + ")";
    if (!data_->callback_problem.empty()) msg += "; " + data_->callback_problem;
    result_->status = TrajectoryResult::Status::kFailed;
    result_->message = std::move(msg);
    Finish();
  }

  const TrajectoryRequest& req_;
  CallbackData* data_;
  TrajectoryResult* result_;
  double last_t_;
  std::vector<double> last_y_;
};

ContextPtr MakeContext() {
  SUNContext ctx = nullptr;
#if SUNDIALS_VERSION_MAJOR >= 7
  if (SUNContext_Create(SUN_COMM_NULL, &ctx) != 0) return nullptr;
#else
  if (SUNContext_Create(nullptr, &ctx) != 0) return nullptr;
#endif
  return ContextPtr(ctx);
}

void FillCvodeStats(void* m, bool bdf, SolverStats* stats) {
  long steps = 0, rhs = 0, lin_rhs = 0, fails = 0;
  // The getters fail only on a NULL memory pointer, which cannot reach here.
  (void)CVodeGetNumSteps(m, &steps);
  (void)CVodeGetNumRhsEvals(m, &rhs);
  (void)CVodeGetNumErrTestFails(m, &fails);
  // Difference-quotient Jacobians call the right-hand side too; CVODE counts those separately.
  if (bdf) (void)CVodeGetNumLinRhsEvals(m, &lin_rhs);
  stats->steps = steps;
  stats->rhs_evaluations = rhs + lin_rhs;
  stats->failed_steps = fails;
}

void IntegrateCvode(const TrajectoryRequest& req, const IntegratorOptions& opt, SUNContext ctx,
                    N_Vector y, CallbackData* data, Run* run, SolverStats* stats) {
  const bool bdf = opt.method == Method::kCvodeBdf;
  const auto n = static_cast<sunindextype>(data->n);
  const FlagNamer name = CVodeGetReturnFlagName;
  const FlagNamer ls_name = CVodeGetLinReturnFlagName;

  // Declared before the integrator memory so that they are freed after it: CVODE keeps pointers
  // to the matrix and solvers but does not own them.
  MatrixPtr matrix;
  LinearSolverPtr linear_solver;
  NonlinearSolverPtr nonlinear_solver;
  CvodeMemPtr mem(CVodeCreate(bdf ? CV_BDF : CV_ADAMS, ctx));
  if (!run->CheckCreated(mem.get(), "CVodeCreate")) return;
  void* m = mem.get();

  auto set_up = [&]() -> bool {
#if SUNDIALS_VERSION_MAJOR < 7
    if (!run->Check(CVodeSetErrHandlerFn(m, ErrorHandler, data), "CVodeSetErrHandlerFn", name)) {
      return false;
    }
#endif
    if (!run->Check(CVodeInit(m, RhsCallback, req.t0, y), "CVodeInit", name) ||
        !run->Check(CVodeSetUserData(m, data), "CVodeSetUserData", name) ||
        !run->Check(CVodeSStolerances(m, opt.rtol, opt.atol), "CVodeSStolerances", name) ||
        !run->Check(CVodeSetMaxNumSteps(m, opt.max_steps), "CVodeSetMaxNumSteps", name) ||
        !run->Check(CVodeSetStopTime(m, req.t_end), "CVodeSetStopTime", name)) {
      return false;
    }
    if (opt.max_step > 0 &&
        !run->Check(CVodeSetMaxStep(m, opt.max_step), "CVodeSetMaxStep", name)) {
      return false;
    }
    if (bdf) {
      matrix.reset(SUNDenseMatrix(n, n, ctx));
      if (!run->CheckCreated(matrix.get(), "SUNDenseMatrix")) return false;
      linear_solver.reset(SUNLinSol_Dense(y, matrix.get(), ctx));
      if (!run->CheckCreated(linear_solver.get(), "SUNLinSol_Dense")) return false;
      // CVODE's default nonlinear solver is Newton; it only needs the linear solver attached.
      if (!run->Check(CVodeSetLinearSolver(m, linear_solver.get(), matrix.get()),
                      "CVodeSetLinearSolver", ls_name)) {
        return false;
      }
      if (data->system->HasJacobian()) {
        data->jacobian_row_major.assign(data->n * data->n, 0.0);
        if (!run->Check(CVodeSetJacFn(m, JacobianCallback), "CVodeSetJacFn", ls_name)) {
          return false;
        }
      }
    } else {
      // Adams is for non-stiff problems, where fixed-point iteration converges and needs no
      // Jacobian; without Anderson acceleration (m = 0) it is plain functional iteration.
      nonlinear_solver.reset(SUNNonlinSol_FixedPoint(y, 0, ctx));
      if (!run->CheckCreated(nonlinear_solver.get(), "SUNNonlinSol_FixedPoint")) return false;
      if (!run->Check(CVodeSetNonlinearSolver(m, nonlinear_solver.get()), "CVodeSetNonlinearSolver",
                      name)) {
        return false;
      }
    }
    const int nev = static_cast<int>(req.events.size());
    if (nev == 0) return true;
    std::vector<int> directions;
    for (const Event& e : req.events) directions.push_back(e.direction);
    // An event function that is zero at t0 (e.g. a release from rest for a θ̇ = 0 event) is
    // expected, not suspicious; CVODE holds such a root inactive until g leaves zero.
    return run->Check(CVodeRootInit(m, nev, RootCallback), "CVodeRootInit", name) &&
           run->Check(CVodeSetRootDirection(m, directions.data()), "CVodeSetRootDirection", name) &&
           run->Check(CVodeSetNoInactiveRootWarn(m), "CVodeSetNoInactiveRootWarn", name);
  };

  if (set_up()) {
    run->Drive(Stepper{"CVode", m, CVode, "CVodeGetRootInfo", CVodeGetRootInfo, name, CV_NORMAL,
                       CV_ROOT_RETURN},
               y);
  }
  FillCvodeStats(m, bdf, stats);
}

// ERKStep before the fix for llnl/sundials#311 (2023; Debian 12 ships 6.4.1) treats every table
// whose last node is c_s = 1 as first-same-as-last: it reuses the last stage derivative as
// f(t_{n+1}, y_{n+1}), which is only right when the last row of A equals b. Of 6.4's defaults this
// hits Heun–Euler (2), Verner 8-5-6 (6) and Fehlberg 13-7-8 (8). Measured on y'' = -y and the
// pendulum: Heun–Euler stays order 2 (at half the cost) and Fehlberg drops only to order 7 while
// its step control stays well calibrated; run correctly, Fehlberg's weak 7(8) error estimate lets
// steps grow 2-3x and its global and dense-output errors at rtol 1e-10 grow 30-200x. Those two are
// left as SUNDIALS runs them. Verner 8-5-6 collapses to order 3 (a 6th-order method needing more
// steps than the 5th-order one), so it alone is repaired: appending a stage with A row = b, c = 1
// and zero weights makes it genuinely FSAL, the extra stage evaluates f(t_{n+1}, y_{n+1}) itself,
// and a step still costs s evaluations. In a fixed SUNDIALS the repair is equally correct and free.
// Returns null when the default table needs no repair (ERKStepSetOrder then suffices).
ButcherTablePtr RepairedDefaultTable(int order, bool* failed) {
  *failed = false;
  if (order != 6 || ERKSTEP_DEFAULT_6 != ARKODE_VERNER_8_5_6) return nullptr;
  ButcherTablePtr table(ARKodeButcherTable_LoadERK(ARKODE_VERNER_8_5_6));
  if (table == nullptr) {
    *failed = true;
    return nullptr;
  }
  const int s = table->stages;
  bool last_row_is_b = true;
  for (int j = 0; j < s; ++j) {
    last_row_is_b = last_row_is_b && std::abs(table->A[s - 1][j] - table->b[j]) <= 1e-14;
  }
  // 1e-10 is the tolerance ERKStep itself uses for "c_s = 1".
  if (std::abs(table->c[s - 1] - 1.0) > 1e-10 || last_row_is_b) return nullptr;

  const int s1 = s + 1;
  std::vector<sunrealtype> a(static_cast<std::size_t>(s1 * s1), 0.0), b(s1, 0.0), c(s1, 0.0),
      d(s1, 0.0);
  for (int i = 0; i < s; ++i) {
    for (int j = 0; j < s; ++j) a[static_cast<std::size_t>(i * s1 + j)] = table->A[i][j];
    a[static_cast<std::size_t>(s * s1 + i)] = table->b[i];
    b[i] = table->b[i];
    c[i] = table->c[i];
    d[i] = table->d != nullptr ? table->d[i] : 0.0;
  }
  c[s] = 1.0;
  ButcherTablePtr fsal(
      ARKodeButcherTable_Create(s1, table->q, table->p, c.data(), a.data(), b.data(), d.data()));
  if (fsal == nullptr) *failed = true;
  return fsal;
}

void IntegrateErk(const TrajectoryRequest& req, const IntegratorOptions& opt, SUNContext ctx,
                  N_Vector y, CallbackData* data, Run* run, SolverStats* stats) {
  const FlagNamer name = ERKStepGetReturnFlagName;
  ErkMemPtr mem(ERKStepCreate(RhsCallback, req.t0, y, ctx));
  if (!run->CheckCreated(mem.get(), "ERKStepCreate")) return;
  void* m = mem.get();

  auto set_up = [&]() -> bool {
#if SUNDIALS_VERSION_MAJOR < 7
    if (!run->Check(ERKStepSetErrHandlerFn(m, ErrorHandler, data), "ERKStepSetErrHandlerFn",
                    name)) {
      return false;
    }
#endif
    if (!run->Check(ERKStepSetUserData(m, data), "ERKStepSetUserData", name) ||
        !run->Check(ERKStepSStolerances(m, opt.rtol, opt.atol), "ERKStepSStolerances", name) ||
        !run->Check(ERKStepSetMaxNumSteps(m, opt.max_steps), "ERKStepSetMaxNumSteps", name) ||
        !run->Check(ERKStepSetStopTime(m, req.t_end), "ERKStepSetStopTime", name)) {
      return false;
    }
    bool table_failed = false;
    const ButcherTablePtr table = RepairedDefaultTable(opt.erk_order, &table_failed);
    if (table_failed) return run->CheckCreated(nullptr, "ARKodeButcherTable_Create");
    // ERKStepSetTable copies the table.
    if (table != nullptr
            ? !run->Check(ERKStepSetTable(m, table.get()), "ERKStepSetTable", name)
            : !run->Check(ERKStepSetOrder(m, opt.erk_order), "ERKStepSetOrder", name)) {
      return false;
    }
    if (opt.max_step > 0 &&
        !run->Check(ERKStepSetMaxStep(m, opt.max_step), "ERKStepSetMaxStep", name)) {
      return false;
    }
    const int nev = static_cast<int>(req.events.size());
    if (nev == 0) return true;
    std::vector<int> directions;
    for (const Event& e : req.events) directions.push_back(e.direction);
    return run->Check(ERKStepRootInit(m, nev, RootCallback), "ERKStepRootInit", name) &&
           run->Check(ERKStepSetRootDirection(m, directions.data()), "ERKStepSetRootDirection",
                      name) &&
           run->Check(ERKStepSetNoInactiveRootWarn(m), "ERKStepSetNoInactiveRootWarn", name);
  };

  if (set_up()) {
    run->Drive(Stepper{"ERKStepEvolve", m, ERKStepEvolve, "ERKStepGetRootInfo", ERKStepGetRootInfo,
                       name, ARK_NORMAL, ARK_ROOT_RETURN},
               y);
  }
  long steps = 0, rhs = 0, fails = 0;
  (void)ERKStepGetNumSteps(m, &steps);
  (void)ERKStepGetNumRhsEvals(m, &rhs);
  (void)ERKStepGetNumErrTestFails(m, &fails);
  *stats = SolverStats{steps, rhs, fails};
}

}  // namespace

std::string IntegratorOptions::Describe() const {
  char buf[96];
  std::snprintf(buf, sizeof buf, "SUNDIALS %s, rtol %g, atol %g", MethodName(method), rtol, atol);
  return buf;
}

TrajectoryResult Integrate(const OdeSystem& system, const TrajectoryRequest& req,
                           const IntegratorOptions& options) {
  TrajectoryResult result;
  result.t_final = req.t0;
  result.y_final = req.y0;

  std::string why;
  if (!options.IsValid(&why) || !ValidateRequest(system, req, &why)) {
    result.status = TrajectoryResult::Status::kInvalidInput;
    result.message = "invalid input: " + why;
    return result;
  }

  CallbackData data;
  data.system = &system;
  data.events = &req.events;
  data.n = system.Dimension();
  Run run(req, &data, &result);

  // Declaration order is destruction order reversed: the context outlives everything made in it.
  ContextPtr ctx = MakeContext();
  if (!run.CheckCreated(ctx.get(), "SUNContext_Create")) return result;
#if SUNDIALS_VERSION_MAJOR >= 7
  // Replace the default handler (which logs to stderr) with one that records into the result.
  if (!run.CheckCode(SUNContext_ClearErrHandlers(ctx.get()), "SUNContext_ClearErrHandlers") ||
      !run.CheckCode(SUNContext_PushErrHandler(ctx.get(), ErrorHandler, &data),
                     "SUNContext_PushErrHandler")) {
    return result;
  }
#endif
  VectorPtr y(N_VNew_Serial(static_cast<sunindextype>(data.n), ctx.get()));
  if (!run.CheckCreated(y.get(), "N_VNew_Serial")) return result;
  double* yv = N_VGetArrayPointer(y.get());
  for (std::size_t i = 0; i < data.n; ++i) yv[i] = req.y0[i];

  if (options.method == Method::kArkodeErk) {
    IntegrateErk(req, options, ctx.get(), y.get(), &data, &run, &result.stats);
  } else {
    IntegrateCvode(req, options, ctx.get(), y.get(), &data, &run, &result.stats);
  }
  return result;
}

}  // namespace magpend
