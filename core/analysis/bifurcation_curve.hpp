// bifurcation_curve.hpp: curves of folds and period doublings of periodic orbits in a plane of
// two parameters (two-parameter continuation).
//
// A fold (a multiplier at +1) or a period doubling (a multiplier at −1) of an orbit of period n·T
// found by one-parameter continuation is a point of a curve in the plane (p1, p2). The curve is a
// solution branch of the minimally extended system (Kuznetsov, "Elements of Applied Bifurcation
// Theory", 3rd ed., §10.2.2 and §10.3; Seydel, "Practical Bifurcation and Stability Analysis",
// §5.4) in the unknowns z = (x, p1, p2):
//
//   Pⁿ(x; p1, p2) − x = 0      (d equations: x is on an orbit of period n)
//   g(x; p1, p2)        = 0      (g = det(M − I) for a fold, det(M + I) for a period doubling,
//                                 M = DPⁿ the monodromy matrix)
//
// d + 1 equations in d + 2 unknowns: a curve, followed by pseudo-arclength as one-parameter
// branches are (periodic_orbit.hpp), through turning points in either parameter. The Jacobian is
// [M − I, ∂F/∂p1, ∂F/∂p2; ∇g]; M comes from the variational equations, the parameter columns and
// ∇g by forward differences of the flow and of M (d + 2 more shots with the variational
// equations). The corrector is a chord Newton: the Jacobian of the last converged point, renewed
// when the residual stops shrinking. Along the curve each point keeps its multipliers: the other
// multiplier's modulus tells whether the orbit changes stability there (|μ₂| < 1) or an unstable
// orbit passes the test (|μ₂| > 1), and a fold curve passing the Neimark–Sacker test or a double
// multiplier is where two curves meet (cusp, a 1:1 or 1:2 resonance). The curve ends at the
// parameter box, after max_points, where its step falls below min_step, where the orbit's largest
// |μ| exceeds max_multiplier (single shooting's accuracy), where it closes on itself, or where it
// stalls: many points on which only the state moves (seen on the pendulum where a fold curve
// creeps along the state at fixed (f, Im), at a near-singular extended Jacobian).
//
// Curves from seeds (FollowedCurve and the functions after it): the located folds and period
// doublings of one-parameter branches start curves, an event within 2e-3 (box units) of a curve of
// its kind and period already followed is not followed again, and a curve's two halves from its
// start are joined in order along it.
//
//   const SystemAt2 at = [](double w, double g) { return SweptSystem{...(w, g)..., 2 * kPi / w}; };
//   BifurcationCurve c = ContinueBifurcationCurve(at, CurveKind::kFold, 1, {w0, g0}, x0, +1, {});
//   for (const CurvePoint& q : c.points) use(q.p[0], q.p[1]);
//   const CurveStartEvents s = CurveStarts({&down_in_f, &up_in_f}, CurveOptions{}.max_residual);
//   const FollowedCurve f = JoinCurve(c_down, c_up);   // f.points, f.end_first, f.end_last
#pragma once

#include <array>
#include <complex>
#include <functional>
#include <string>
#include <vector>

#include "core/analysis/bifurcation.hpp"
#include "core/analysis/periodic_orbit.hpp"
#include "core/solve/integrator.hpp"

namespace magpend {

// The system at (p1, p2) and its drive period.
using SystemAt2 = std::function<SweptSystem(double p1, double p2)>;

enum class CurveKind { kFold, kPeriodDoubling };
// "fold" or "period_doubling" (as the one-parameter events name them).
std::string CurveKindName(CurveKind k);

struct CurveOptions {
  std::array<double, 2> from = {0.0, 0.0};  // the curve ends when (p1, p2) leaves the box
  std::array<double, 2> to = {1.0, 1.0};    // to > from in both
  double initial_step = 0.01;               // first arclength step in (x, p1, p2), > 0
  double min_step = 1e-5;                   // the curve ends when the step falls below, > 0
  double max_step = 0.1;                    // longest step, >= initial_step
  int max_points = 200;                     // points on the curve, >= 2
  int max_corrector_iterations = 10;        // chord Newton iterations per point, >= 1
  double max_turn_rad = 0.4;                // a step whose tangent turns more is redone shorter
  double fd_step = 1e-6;                    // forward differences: h = fd_step · (1 + |v|), > 0
  double tolerance = 1e-8;       // converged: ‖Pⁿ(x) − x‖ and |g| below tolerance
                                 // · scale (scale: (1 + ‖x‖) ‖M‖ and 1 + ‖M‖²)
  double max_residual = 1e-3;    // and ‖Pⁿ(x) − x‖ below this in any case: a
                                 // monodromy of large norm (strong shear) would
                                 // otherwise excuse any residual (1e-3: the period
                                 // maps' closure tolerance, rad)
  double max_multiplier = 1e3;   // the curve ends where the largest |μ| exceeds this
  int stall_points = 40;         // the curve ends where its last stall_points points
  double stall_distance = 2e-4;  // moved less than this in (p1, p2), each parameter
                                 // scaled by its box (the state alone moving)
  IntegratorOptions solver{.method = Method::kArkodeErk, .rtol = 1e-10, .atol = 1e-12};
  bool IsValid(std::string* why) const;
};

struct CurvePoint {
  std::array<double, 2> p = {0.0, 0.0};           // (p1, p2)
  std::vector<double> state;                      // x: a strobe point of the orbit
  std::vector<std::complex<double>> multipliers;  // of M at the point, |μ| descending
  double residual = 0.0;                          // ‖Pⁿ(x) − x‖
  double test = 0.0;                              // g at the point (≈ 0)
  double other_modulus = 0.0;  // |μ| of the multiplier farthest from the critical ±1
  double arclength = 0.0;      // along the curve from its start, in (x, p1, p2)
};

struct BifurcationCurve {
  bool ok = false;
  std::string message;  // why not ok (the start did not converge onto the curve)
  CurveKind kind = CurveKind::kFold;
  int period = 1;
  std::vector<CurvePoint> points;  // in order along the curve
  std::string end_reason;          // "parameter bound", "max points", "step below min_step",
                                   // "multiplier above max_multiplier", "closed loop",
                                   // "stalled in the parameters"
  long shots = 0;                  // integrations with the variational equations
};

// Follows the curve of `kind` points of period-`period` orbits from (p, x): the start is first
// corrected onto the curve with p2 held (Newton in (x, p1)), then continued with the initial
// direction of p2 given by `direction` (+1 or −1).
BifurcationCurve ContinueBifurcationCurve(const SystemAt2& at, CurveKind kind, int period,
                                          std::array<double, 2> p, const std::vector<double>& x,
                                          int direction, const CurveOptions& options);

// --- curves from seeds ---------------------------------------------------------------------------

// One curve, both directions from its start joined in order along it.
struct FollowedCurve {
  CurveKind kind = CurveKind::kFold;
  int period = 1;
  int seed = 0;                     // the seed whose branch gave its start
  std::array<double, 2> start{};    // (p1, p2) of the event it started from
  std::vector<CurvePoint> points;   // empty when a half failed
  std::string end_first, end_last;  // the ends' reasons (first point's end, last point's end)
  long shots = 0;
  std::string message;  // when a half did not converge (the first half's message first)
};
// The halves followed from one start in directions −1 (`down`) and +1 (`up`): down's points
// reversed without its first (the start, up's first too), then up's; the ends' reasons and both
// halves' shots. kind, period, seed and start are the caller's to set.
FollowedCurve JoinCurve(const BifurcationCurve& down, const BifurcationCurve& up);

// The distance in box units (p1 divided by scale1, p2 by scale2) from (p1, p2) to the polyline of
// `points` (its segments, or the one point); infinity without points.
double DistanceToCurve(const std::vector<CurvePoint>& points, double p1, double p2, double scale1,
                       double scale2);
// The first of `curves` of this kind and period within `tolerance` box units of (p1, p2), else −1.
int CurveNear(const std::vector<FollowedCurve>& curves, CurveKind kind, int period, double p1,
              double p2, double scale1, double scale2, double tolerance);

// --- curves against a period map -----------------------------------------------------------------

// A period map as a grid of class codes: rows frequencies, columns amplitudes.
struct MapGrid {
  std::vector<double> f, a;  // the axes' values, increasing
  std::vector<int> code;     // f-major
  [[nodiscard]] int At(long i, long j) const {
    return code[std::size_t(i) * a.size() + std::size_t(j)];
  }
};
// The grid of a map's cells (frequency, amplitude, class code), in any order; false with *why
// when they do not fill a grid of at least 2 × 2.
bool GridOfCells(const std::vector<double>& frequency_hz, const std::vector<double>& amplitude_a,
                 const std::vector<double>& code, MapGrid* grid, std::string* why);

// How curves in (f, Im) sit on a map: (1) along each curve, sampled every half cell, whether the
// cells 1.5 cells to either side (normal to the curve) differ in class; (2) of the map's
// boundaries between neighbouring cells of different classes with a periodic class (1–10) on at
// least one side, how many lie within 2 cells of some curve (all such boundaries, and those
// between two periodic classes). Curve points are (f, Im) in p[0], p[1].
struct CurveMapComparison {
  struct PerCurve {
    long samples = 0, separating = 0;
  };
  std::vector<PerCurve> per_curve;
  long samples = 0, separating = 0;
  long boundaries = 0, boundaries_near = 0;                // a periodic side
  long periodic_periodic = 0, periodic_periodic_near = 0;  // both sides periodic
};
CurveMapComparison CompareCurvesWithMap(const MapGrid& grid,
                                        const std::vector<FollowedCurve>& curves);

// The events of one-parameter branches (in p1) that start curves: the located folds and period
// doublings whose orbit's residual is below max_residual (CurveOptions::max_residual), in order.
struct CurveStartEvents {
  std::vector<BranchEvent> events;
  int above_max_residual = 0;  // located folds and period doublings left out for their residual
};
CurveStartEvents CurveStarts(const std::vector<const ContinuationResult*>& branches,
                             double max_residual);

// The range of each parameter over a curve's points: {{p1 min, p1 max}, {p2 min, p2 max}}, NaN
// without points.
std::array<std::array<double, 2>, 2> CurveRange(const std::vector<CurvePoint>& points);

}  // namespace magpend
