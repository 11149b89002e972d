// periodic_orbit.hpp: periodic orbits of a periodically forced system by Newton shooting, their
// Floquet multipliers, and their continuation in one parameter with bifurcation points located.
//
// Shooting. An orbit of period n·T (T the drive period, n = 1..10) starting at the strobe time t0
// is a root of F(x) = Pⁿ(x) − x, P the stroboscopic map x(t0) ↦ x(t0 + T). The flow is integrated
// together with its variational equation Φ̇ = J(t, y) Φ, Φ(t0) = I (OdeSystem::Jacobian; central
// differences of Rhs when the system has none), so each Newton step x ← x − (M − I)⁻¹ F(x) has
// the monodromy matrix M = Φ(t0 + nT) = DPⁿ(x) at hand; steps longer than max_newton_step are
// shortened. At convergence the eigenvalues of M are the orbit's Floquet multipliers: the orbit is
// stable when every |μ| < 1. An orbit that closes after fewer periods d | n is reported with its
// minimal period d (shot again at d).
//
// Multiple shooting (nodes_per_period = k > 0; Stoer and Bulirsch, "Introduction to Numerical
// Analysis", 3rd ed., §7.3.5): the unknowns are m = n·k nodes x_j at t0 + j·T/k and the equations
// the mismatches φ_{T/k}(x_j) − x_{j+1 mod m} = 0, solved by Newton on the cyclic block system with
// Φ_j on the diagonal and −I beside it. Each segment amplifies the integration error and the
// nonlinearity by its own ‖Φ_j‖ only, not by ‖M‖ = ‖Φ_{m−1}⋯Φ_0‖, so orbits far too unstable
// for single shooting (|μ| of 1e6 and more: Fig 9's period 3–6 orbits) converge to a residual
// near the integration error, and a guess that is a run of strobe points starts Newton on all
// of them. M is the product; in two dimensions its small multiplier comes from
// det M = Π det Φ_j. Starting guesses are close returns of a strobe sequence
// (‖x_{k+n} − x_k‖ small): after a transient they are the brute-force attractor's strobe points,
// in a chaotic window they are the approximate unstable orbits a trajectory passes near.
//
// Continuation (Keller's pseudo-arclength; Seydel, "Practical Bifurcation and Stability Analysis",
// 3rd ed., Springer 2010, §4; Kuznetsov, "Elements of Applied Bifurcation Theory", §10.2): the
// branch z = (x, p) of F(x, p) = 0 is followed with the tangent τ (the null vector of
// [M − I | ∂F/∂p], ∂F/∂p by a forward difference in p), a predictor z + Δs τ and a Newton
// corrector on F = 0 with τ·(z − z_pred) = 0, so folds in p pass without a singular matrix. The
// step grows after easy corrections and is halved after failed ones or a tangent that turns by
// more than max_turn_rad. Test functions at every point: det(M − I) (a multiplier crossing +1:
// fold when τ_p changes sign too, branch point otherwise), det(M + I) (a multiplier crossing −1:
// period doubling) and Π_{i<j}(μ_i μ_j − 1) (a complex pair crossing |μ| = 1: Neimark–Sacker,
// kept only when the pair is complex there); a fold or period doubling is kept only when the
// located orbit has a multiplier within 0.05 of +1 or −1. A sign change between two points is
// located by the Illinois variant of regula falsi on the arclength of the step, each evaluation a
// corrected point.
//
//   const SystemAt at = [](double w) { return SweptSystem{MakeDuffing(w), 2 * kPi / w}; };
//   PeriodicOrbit o = ShootPeriodicOrbit(*at(1.0).system, 2 * kPi, 0.0, 1, {0.1, 0}, {});
//   ContinuationResult c = ContinueOrbit(at, 1.0, o, ContinuationOptions{.to = 3.0});
//   for (const BranchEvent& e : c.events) use(e.kind, e.parameter);
#pragma once

#include <complex>
#include <map>
#include <string>
#include <utility>
#include <vector>

#include <Eigen/Core>

#include "core/analysis/bifurcation.hpp"
#include "core/solve/integrator.hpp"
#include "core/solve/ode.hpp"

namespace magpend {

inline constexpr int kMaxOrbitPeriod = 10;
inline constexpr int kMaxNodesPerPeriod = 16;

struct ShootingOptions {
  int max_iterations = 40;  // Newton iterations, >= 1
  double tolerance = 1e-8;  // converged when ‖Pⁿ(x) − x‖ < tolerance·(1 + ‖x‖)·max(1, ‖M‖_F)
                            // (the integration error is amplified by the monodromy), > 0
  double max_newton_step = 0.5;    // longest Newton step in state units, > 0
  int samples_per_period = 256;    // samples of one orbit period per drive period, >= 2
  double stability_margin = 1e-6;  // stable when every |μ| < 1 − margin, >= 0
  double max_residual = 0.0;  // > 0: converged only when ‖Pⁿ(x) − x‖ is below this too (an
                              // absolute bound, where ‖M‖ in the thousands would excuse
                              // any residual: orbits too unstable for single shooting fail)
  int nodes_per_period = 0;   // 0: single shooting over n·T; k = 1..16: multiple shooting with
                              // k nodes per drive period (the residual is then the largest
                              // mismatch of a segment's end and the next node)
  IntegratorOptions solver{.method = Method::kArkodeErk, .rtol = 1e-10, .atol = 1e-12};
  bool IsValid(std::string* why) const;
};

struct PeriodicOrbit {
  bool ok = false;
  std::string message;  // why not ok: Newton did not converge, the integration failed
  int period = 1;       // n: the orbit closes after n drive periods (minimal)
  double drive_period_s = 0.0;
  double t0_s = 0.0;                              // the strobe phase: x = state at t0 + kT
  std::vector<double> state;                      // x at t0
  std::vector<std::vector<double>> strobe;        // the n strobe points x, P(x), …, Pⁿ⁻¹(x)
  Eigen::MatrixXd monodromy;                      // DPⁿ at x
  std::vector<std::complex<double>> multipliers;  // eigenvalues of the monodromy, |μ| descending
  bool stable = false;                            // every |μ| < 1 − stability_margin
  double residual = 0.0;                          // ‖Pⁿ(x) − x‖ at the returned x (multiple
                                                  // shooting: the largest segment mismatch)
  int iterations = 0;                             // Newton iterations taken
  std::vector<double> times_s;                    // one orbit period n·T from t0, sampled
  std::vector<std::vector<double>> states;        // the state at times_s
  double max_component0 = 0.0;                    // max of state component 0 (θ) over the period
  double min_component0 = 0.0;                    // min of it
  std::vector<double> maxima;                     // local maxima of component 0 (component 1
                                                  // crossing zero downwards), one period
  double half_frequency_amplitude = 0.0;  // the f/2 component of component 0 (θm of Fig 13):
                                          // √(a² + b²), a, b = (2/nT) ∫ θ cos, sin(πf t) dt over
                                          // the period from the samples; 0 for odd n (no f/2)
};

// y(t0 + duration) and Φ = ∂y(t0 + duration)/∂y0 from (t0, y0).
struct FlowWithMonodromy {
  bool ok = false;
  std::string message;
  std::vector<double> y;
  Eigen::MatrixXd phi;
  std::vector<std::vector<double>> at_periods;  // y at t0 + k·period_s, k = 1..periods (if asked)
};
FlowWithMonodromy Flow(const OdeSystem& system, double t0_s, const std::vector<double>& y0,
                       double duration_s, const IntegratorOptions& solver, int periods = 0);

// Newton shooting for an orbit of period n·T from `guess` (Dimension() values); with
// nodes_per_period > 0 the nodes start on the flow from the guess.
PeriodicOrbit ShootPeriodicOrbit(const OdeSystem& system, double drive_period_s, double t0_s, int n,
                                 const std::vector<double>& guess, const ShootingOptions& options);
// The same from up to n strobe points x_0, x_1, … (states at t0, t0 + T, …): multiple shooting
// starts its strobe nodes on them (the nodes between on the flow from each), single shooting
// from x_0.
PeriodicOrbit ShootPeriodicOrbitFromStrobe(const OdeSystem& system, double drive_period_s,
                                           double t0_s, int n,
                                           const std::vector<std::vector<double>>& strobe,
                                           const ShootingOptions& options);

// The Floquet multipliers of a monodromy matrix, |μ| descending (ties: larger imaginary part
// first, so a conjugate pair is listed +, −).
std::vector<std::complex<double>> FloquetMultipliers(const Eigen::MatrixXd& monodromy);

// A starting guess for shooting: a point of a strobe sequence that returns close to itself.
struct OrbitGuess {
  int period = 1;
  std::vector<double> state;
  double closure = 0.0;                     // ‖x_{k+n} − x_k‖
  int index = 0;                            // k in the strobe sequence
  std::vector<std::vector<double>> strobe;  // x_k … x_{k+n−1}: the nodes of multiple shooting
};
// Close returns of `strobe` for n = 1..max_period: for each n every k whose return distance is a
// local minimum in k and below `radius`, best first, at most `max_guesses` in all (one per n
// first, so every period is tried) and, when max_per_period > 0, at most that many of each n.
std::vector<OrbitGuess> CloseReturns(const std::vector<std::vector<double>>& strobe, int max_period,
                                     double radius, int max_guesses, int max_per_period = 0);
// The strobe sequence of one trajectory from (t0, y0): `count` points after `transient_periods`.
std::vector<std::vector<double>> StrobeSequence(const OdeSystem& system, double drive_period_s,
                                                double t0_s, const std::vector<double>& y0,
                                                int transient_periods, int count,
                                                const IntegratorOptions& solver,
                                                std::string* error);

// Shoots every guess (its own period) and keeps the distinct converged orbits (two orbits are one
// when they have the same period and a strobe point within 1e-6 (1 + ‖x‖) of each other), in the
// order of the guesses.
std::vector<PeriodicOrbit> OrbitsFromGuesses(const OdeSystem& system, double drive_period_s,
                                             double t0_s, const std::vector<OrbitGuess>& guesses,
                                             const ShootingOptions& options);

// Orbits from one trajectory: the strobe sequence after a transient, its close returns as guesses,
// each shot at its period.
struct OrbitSearchOptions {
  int transient_periods = 200;  // drive periods before the strobe sequence, >= 0
  int search_periods = 64;      // strobe points searched for close returns, > max_period
  int max_period = 10;          // periods tried, 1..10
  double radius = 0.2;   // close return: ‖x_{k+n} − x_k‖ below this (θ rad, θ̇ rad/s)
  int max_guesses = 20;  // guesses shot at most, >= 1
  int only_period = 0;   // > 0: guesses of this period only
  int max_guesses_per_period = 0;  // > 0: at most this many guesses of each period
  ShootingOptions shooting;
  bool IsValid(std::string* why) const;
};
struct OrbitSearchResult {
  bool ok = false;
  std::string message;
  std::vector<PeriodicOrbit> orbits;        // distinct converged orbits, in the guesses' order
  std::vector<OrbitGuess> guesses;          // the guesses shot
  std::vector<std::vector<double>> strobe;  // the strobe sequence searched
};
OrbitSearchResult FindOrbits(const OdeSystem& system, double drive_period_s, double t0_s,
                             const std::vector<double>& y0, const OrbitSearchOptions& options);

// Per period n = 1..max_period: the guesses shot and the orbits found of that period, how many of
// them are unstable, the range of their largest |μ| and their largest residual.
struct OrbitsOfPeriod {
  int period = 1;
  int guesses = 0, orbits = 0, unstable = 0;
  double min_abs_multiplier = 0.0;  // of the orbits' largest |μ| (NaN: no orbit)
  double max_abs_multiplier = 0.0;  // NaN: no orbit
  double max_residual = 0.0;        // 0: no orbit
};
std::vector<OrbitsOfPeriod> OrbitsPerPeriod(const OrbitSearchResult& r, int max_period);

// The orbit of `orbits` with a strobe point nearest `point` (Euclidean in the first two state
// components), of orbits equally near the first; orbit nullptr when none has a strobe point.
struct NearestOrbit {
  const PeriodicOrbit* orbit = nullptr;  // points into `orbits`
  double distance = 0.0;
};
NearestOrbit OrbitNearest(const std::vector<PeriodicOrbit>& orbits,
                          const std::vector<double>& point);

// --- classes checked by shooting ----------------------------------------------------------------
//
// Where a brute-force class and the largest Lyapunov exponent disagree (a periodic class with
// λ₁ > positive_per_s, or class 11 with λ₁ < −negative_per_s), Newton shooting from the run's
// final strobe point settles it: for a periodic class n, the orbit of period n shot from there
// must converge and be stable (else the class becomes 11: the strobe sat near an unstable orbit);
// for class 11, the orbits of periods 1–10 found from the close returns of a short strobe
// sequence from there: the first stable one gives the class its period (a slowly contracting
// transient that the window did not see close). A shooting that converges on nothing keeps the
// class and says so.
struct ClassCheckOptions {
  double positive_per_s = 0.02;  // a periodic class with λ₁ above this is checked (claims.hpp:
                                 // kLyapunovZero, where class and λ₁ are said to disagree)
  double negative_per_s = 0.02;  // class 11 with λ₁ below −this is checked
  int search_periods = 24;       // strobe points searched for close returns (class 11)
  int max_guesses = 10;          // guesses shot (class 11)
  ShootingOptions shooting{.max_iterations = 12, .max_residual = 1e-6};
};
struct ClassCheck {
  bool candidate = false;  // class and λ₁ disagree
  int code = -1;           // the brute-force class
  int refined_code = -1;   // after the check (the class itself when nothing converged)
  bool converged = false;  // an orbit was found
  int orbit_period = 0;    // its period (0: none)
  bool stable = false;
  double max_multiplier = 0.0;  // its largest |μ|
  double residual = 0.0;
  std::string outcome;  // "confirmed", "periodic orbit unstable", "settles on period n",
                        // "no stable orbit found", "not converged"
};
// The periodic class n of a strobe point confirmed by shooting, whatever λ₁ says: the orbit of
// period n shot from there converges and is stable ("confirmed"; refined_code its minimal
// period), converges unstable ("periodic orbit unstable", refined_code 11) or does not converge
// ("not converged", the class kept). CheckClassByShooting's test for periodic classes.
ClassCheck ConfirmPeriodicClass(const OdeSystem& system, double drive_period_s,
                                const std::vector<double>& strobe_state, int code,
                                const ClassCheckOptions& options);
ClassCheck CheckClassByShooting(const OdeSystem& system, double drive_period_s,
                                const std::vector<double>& strobe_state, int code,
                                double lyapunov_per_s, const ClassCheckOptions& options);

// The class checks of a whole diagram (a bifurcation kind's check_by_shooting): which values are
// shot, the confirmations of the robust periodic ones tallied, the classes after the checks.
//
//   const ClassCheckSelection sel = SelectClassChecks(diagram, 200);
//   // checks[i] = CheckClassByShooting(... sel.candidates[i] ...)
//   const RefinedDiagram after = ApplyClassChecks(diagram, sel.candidates, checks);

// A value of a diagram: its branch and its index on the branch.
struct DiagramPointRef {
  std::size_t branch = 0, point = 0;
};
// The ok values whose class and λ₁ disagree (LyapunovAgreesWithPeriod, claims.hpp) are the
// candidates, except at rest (class 0: the state sits on an unstable equilibrium, no orbit to
// shoot); the ok values of a periodic class 1..10 whose λ₁ agrees are robust. Each list keeps its
// first max_checks, in branch and value order.
struct ClassCheckSelection {
  std::vector<DiagramPointRef> candidates;  // shot by CheckClassByShooting
  std::vector<DiagramPointRef> robust;      // shot by ConfirmPeriodicClass
  int disagreeing = 0;                      // all candidates, before the cap
  int unstable_rest = 0;                    // class 0 with λ₁ disagreeing
  int robust_periodic = 0;                  // all robust values, before the cap
};
ClassCheckSelection SelectClassChecks(const BifurcationResult& r, int max_checks);

// The robust values' confirmations: stable orbits (of them, those whose minimal period is shorter
// than the class), unstable ones, and shootings that did not converge.
struct ConfirmationTally {
  int stable = 0, unstable = 0, not_converged = 0, shorter_period = 0;
  double largest_multiplier = 0.0;  // the largest |μ| of a stable orbit (0: none)
};
ConfirmationTally TallyConfirmations(const std::vector<ClassCheck>& confirmations);

// The diagram with each checked value's class replaced by checks[i].refined_code.
struct RefinedDiagram {
  BifurcationResult diagram;
  int changed = 0;       // values whose class changed
  int stable_orbit = 0;  // a stable orbit of the refined class was shot where λ₁ still disagrees
  std::map<std::string, int> outcomes;  // per ClassCheck::outcome, every "settles on period n"
                                        // counted as "settles on a stable orbit"
};
RefinedDiagram ApplyClassChecks(const BifurcationResult& r,
                                const std::vector<DiagramPointRef>& checked,
                                const std::vector<ClassCheck>& checks);

// --- continuation ------------------------------------------------------------------------------

// The pseudo-arclength tangent of a branch whose Jacobian j has one column more than rows: the
// unit null vector of j, from the bordered system [j; previousᵀ] t = (0, …, 0, 1), oriented along
// `previous` (the last tangent, or a guide for the first one). Shared by the one-parameter
// continuation and the two-parameter curves (bifurcation_curve.hpp).
Eigen::VectorXd ArclengthTangent(const Eigen::MatrixXd& j, const Eigen::VectorXd& previous);

struct ContinuationOptions {
  double from = 0.0;           // the branch ends when p leaves [from, to]
  double to = 1.0;             // > from
  int direction = +1;          // initial direction of p: +1 or −1
  double initial_step = 0.01;  // first arclength step, > 0
  double min_step = 1e-6;      // the branch ends when the step falls below this, > 0
  double max_step = 0.1;       // longest step, >= initial_step
  int max_points = 400;        // points on the branch, >= 2
  int max_corrector_iterations = 8;
  double max_turn_rad = 0.5;        // a step whose tangent turns more is redone shorter
  double parameter_fd_step = 1e-6;  // ∂F/∂p by a forward difference of this · (1 + |p|)
  bool locate = true;               // locate bifurcation points between branch points
  double locate_tolerance = 1e-8;   // stop locating when the arclength bracket is below this
  double max_multiplier = 1e3;      // the branch ends where |μ| exceeds this: single shooting of
                                    // so unstable an orbit loses its accuracy
  double noise_floor = 1e-7;        // |test function| below this at both ends is not a crossing
  int collapse_period = 0;          // > 0: the branch ends where its strobe points this many
  double collapse_distance = 0.0;   // periods apart come within collapse_distance (a period-2n
                                    // branch rejoining the period-n orbit; set by the switch)
  ShootingOptions shooting;         // tolerance, solver, samples, stability margin
  bool IsValid(std::string* why) const;
};

struct BranchPoint {
  double parameter = 0.0;
  PeriodicOrbit orbit;             // converged orbit at the parameter (its multipliers, stability)
  double tangent_parameter = 0.0;  // τ_p: its sign changes at a fold
  double test_fold = 0.0;          // det(M − I)
  double test_period_doubling = 0.0;  // det(M + I)
  double test_neimark_sacker = 0.0;   // Π_{i<j}(μ_i μ_j − 1)
  double arclength = 0.0;             // along the branch from its start
};

struct BranchEvent {
  std::string kind;  // "fold", "branch_point", "period_doubling", "neimark_sacker"
  double parameter = 0.0;
  PeriodicOrbit orbit;      // at the located point
  int after_point = 0;      // between points[after_point] and points[after_point + 1]
  double test_value = 0.0;  // the test function there (≈ 0)
  bool located = false;     // refined to the tolerance (else the linear estimate)
};

struct ContinuationResult {
  bool ok = false;
  std::string message;  // why not ok (the start did not converge)
  int period = 1;
  std::vector<BranchPoint> points;  // in order along the branch
  std::vector<BranchEvent> events;  // in order along the branch
  std::string end_reason;           // "parameter bound", "max points", "step below min_step",
                                    // "closed loop", "multiplier above max_multiplier"
  long shots = 0;                   // integrations with the variational equation
};

// Follows the orbit of period `start.period` through (p0, start.state) in p; `at(p)` is the
// system and its drive period at p (bifurcation.hpp). `start` needs not be converged: it is shot
// at p0 first.
ContinuationResult ContinueOrbit(const SystemAt& at, double p0, const PeriodicOrbit& start,
                                 const ContinuationOptions& options);

// --- branch switching at a period doubling -------------------------------------------------------
//
// At a period doubling of a period-n orbit x_pd (multiplier −1, eigenvector v) the period-2n
// branch crosses the period-n branch with the tangent (v, 0): the switch corrects the predictor
// (x_pd + s v, p_pd) on P²ⁿ(x) − x = 0 with v·(x − x_pd) = s fixed and the parameter free
// (offsets s, s/2, 2s, s/4 until one converges to an orbit whose strobe points n periods apart
// differ), then continues that branch away from the doubling; it ends where the orbit rejoins a
// period-n orbit (the far end of a bubble), besides the usual ends. The 2n branch's own period
// doublings lead on down the cascade (FollowCascade).
//
//   ContinuationResult one = ContinueOrbit(at, p0, orbit, o);
//   for (const CascadeBranch& b : FollowCascade(at, one, o, CascadeOptions{.levels = 2}))
//     use(b.sw.branch.period, b.sw.parameter, b.sw.branch.events);
struct BranchSwitch {
  bool ok = false;
  std::string message;                // why not ok
  int from_period = 0;                // n
  double parameter = 0.0;             // the period doubling's parameter
  std::complex<double> multiplier{};  // its multiplier nearest −1
  std::vector<double> direction{};    // v (unit)
  double offset = 0.0;                // s of the first point
  ContinuationResult branch{};        // the period-2n branch from the switch on
};
BranchSwitch SwitchAtPeriodDoubling(const SystemAt& at, const BranchEvent& pd,
                                    const ContinuationOptions& options, double offset);

struct CascadeOptions {
  int levels = 2;                      // doublings followed: 1 → 2 → 4 is 2 levels, 0..3
  int max_switches_per_level = 4;      // switches tried on each level, >= 1
  double offset = 1e-2;                // s of the switch, state units, > 0
  double same_point_tolerance = 1e-6;  // a doubling within this·(1 + |p|) of one switched at
                                       // (or within 100× of a bubble's far end) is skipped
  bool IsValid(std::string* why) const;
};
struct CascadeBranch {
  int level = 1;         // 1: switched from the root branch
  int parent = -1;       // index in the cascade of the branch switched from; -1: the root
  int parent_event = 0;  // index of the period doubling in the parent's events
  BranchSwitch sw;
};
// Every period doubling of `root` is switched at (at most max_switches_per_level per level), then
// those of each new branch, `levels` deep; failed switches are kept (sw.ok false).
std::vector<CascadeBranch> FollowCascade(const SystemAt& at, const ContinuationResult& root,
                                         const ContinuationOptions& options,
                                         const CascadeOptions& cascade);

// "fold", "period doubling", ... for an event kind, as the figures name them.
std::string BranchEventName(const std::string& kind);

// --- a continued branch read ---------------------------------------------------------------------
//
// What a continuation run reports of its branches: the orbit it starts from, the runs down and up
// from it joined into one branch, the parameter range covered, and its period doublings against
// those of a brute-force diagram (the midpoints of the sweep steps where the period code goes
// from n to 2n on one branch of the sweep).
//
//   const PeriodicOrbit* start = StartingOrbit(found.orbits);
//   const JoinedBranch b = JoinBranches(down, up);
//   const BranchCoverage c = CoverageOf(b.points);   // c.stable_points, c.from, c.to
//   const DiagramDoublings d = DoublingsOfDiagram(branch, value, period_code);
//   const DoublingComparison m = CompareDoublings(events, d);   // m.compared, m.within_step

// The orbit a continuation starts from: the first stable one of `orbits`, else the first; nullptr
// when there is none.
const PeriodicOrbit* StartingOrbit(const std::vector<PeriodicOrbit>& orbits);

// The runs down (direction −1) and up (+1) from one start as one branch in increasing arclength:
// down's points reversed without its first (the start, up's first too), then up's; down's events
// reversed, then up's. The pointers point into `down` and `up`.
struct JoinedBranch {
  std::vector<const BranchPoint*> points;
  std::vector<const BranchEvent*> events;
};
JoinedBranch JoinBranches(const ContinuationResult& down, const ContinuationResult& up);

// The parameter range of a branch's points and how many of them are stable; from and to are NaN
// for a branch without points.
struct BranchCoverage {
  int stable_points = 0;
  double from = 0.0;  // the smallest parameter of a point (NaN: no points)
  double to = 0.0;    // the largest
};
BranchCoverage CoverageOf(const std::vector<const BranchPoint*>& points);
BranchCoverage CoverageOf(const std::vector<BranchPoint>& points);

// A period doubling of a brute-force diagram: where the period code (1..5) of one branch of the
// sweep goes from n to 2n, or from 2n back to n, between two sweep values.
struct DiagramDoubling {
  double value = 0.0;   // the midpoint of the two sweep values
  int from_period = 0;  // n
  std::string branch;   // the sweep's branch: "fixed" (0), "up" (1), "down" (2)
};
struct DiagramDoublings {
  std::vector<DiagramDoubling> doublings;  // in the order of the rows
  double sweep_step = 0.0;  // the first step between two rows of one branch (NaN: none)
};
// From the diagram's columns, one value per row: the branch code (0, 1, 2), the swept parameter
// and the period code (1..10, other codes never double).
DiagramDoublings DoublingsOfDiagram(const std::vector<double>& branch,
                                    const std::vector<double>& value,
                                    const std::vector<double>& period_code);

// Each period doubling of the continued branches (index 0: the main branch, c: the c-th switched
// one) against the diagram's doubling of the same period n nearest it. A branch that passes
// through a pitchfork onto its shifted copy meets the same doubling twice: a doubling of one
// branch within 1e-5·(1 + |p|) of one already compared is skipped.
struct DoublingMatch {
  int branch = 0;                  // the continued branch's index
  double parameter = 0.0;          // the continuation's doubling
  int period = 0;                  // n: the period of the orbit that doubles
  bool matched = false;            // the diagram has a doubling of period n
  double brute_force = 0.0;        // its value (matched only)
  std::string brute_force_branch;  // its sweep branch
  double difference = 0.0;         // parameter − brute_force
  bool within_step = false;        // |difference| <= the sweep step
};
struct DoublingComparison {
  std::vector<DoublingMatch> matches;  // one per doubling compared or unmatched, in order
  int compared = 0;                    // matched ones
  int within_step = 0;                 // matched within one sweep step
};
DoublingComparison CompareDoublings(const std::vector<std::pair<int, const BranchEvent*>>& events,
                                    const DiagramDoublings& diagram);

// Simulated responses against a continued branch (Fig 13: the f/2 amplitude θm of simulations at
// given Im against a branch continued in Im): each simulation at an Im where the branch has a
// stable stretch (two consecutive stable points of one branch around it) is compared with the
// stretch's θm there, linear between its points; where several stretches cover that Im, the one
// nearest the simulation. On the branch: within tolerance_rad.
struct BranchStretches {
  std::vector<double> parameter;  // the branch's points, in order
  std::vector<double> value;      // θm at each point, rad
  std::vector<double> stable;     // 1 stable, 0 not
  std::vector<double> branch;     // the branch each point belongs to
};
struct SimulatedOnBranch {
  double parameter = 0.0, simulated = 0.0, branch = 0.0;  // Im, its θm, the stretch's θm there
};
struct BranchSimulationCheck {
  std::vector<SimulatedOnBranch> values;  // the simulations at an Im with a stable stretch
  int on_branch = 0;                      // of those, within the tolerance
  double tolerance_rad = 0.0;
  double largest_difference_on_branch_rad = 0.0;
};
BranchSimulationCheck CompareSimulationsWithBranch(const std::vector<double>& parameter,
                                                   const std::vector<double>& simulated,
                                                   const BranchStretches& branch,
                                                   double tolerance_rad = 0.01);

}  // namespace magpend
