// lyapunov.hpp: the largest Lyapunov exponent of any OdeSystem with an analytic Jacobian.
//
// Method (Benettin, Galgani, Giorgilli & Strelcyn, Meccanica 15 (1980); Wolf, Swift, Swinney &
// Vastano, Physica D 16 (1985)): the state y and a tangent vector δ are integrated together,
//   ẏ = f(t, y),   δ̇ = J(t, y) δ,   J = ∂f/∂y  (OdeSystem::Jacobian),
// as one augmented system of dimension 2n. Every renormalization_interval_s the integration stops,
// ln‖δ‖ is accumulated and δ is scaled back to unit length, and the integration restarts (one
// Integrate() call per interval). After a transient (during which δ is renormalised too, so it
// aligns with the most expanding direction, but nothing is accumulated)
//   λ = Σ ln‖δ_k‖ / duration_s.
// Convention: λ is the exponent of the flow of the (possibly non-autonomous) system in its
// n-dimensional state space; time is not a state. Unit s⁻¹. For a system forced with period T it
// equals the largest exponent of the stroboscopic map divided by T (the map's exponent per
// iterate is λ·T). Convergence is reported as the running estimate at the renormalisations and as
// |λ − λ(first half of the accumulation)|. δ starts as (1, …, 1)/√n; the result depends only on
// the arguments, so a computation repeated gives bit-identical numbers.
//
//   LyapunovOptions opt;  opt.transient_s = 50;  opt.duration_s = 500;
//   LyapunovResult r = LargestLyapunovExponent(lorenz, 0.0, {1, 1, 1}, opt);
//   if (r.ok) use(r.exponent_per_s, r.convergence_per_s);   // Lorenz: ≈ 0.906 s⁻¹
#pragma once

#include <array>
#include <string>
#include <vector>

#include "core/solve/integrator.hpp"
#include "core/solve/ode.hpp"

namespace magpend {

struct LyapunovOptions {
  double transient_s = 0.0;                 // time integrated (and δ aligned) before
                                            // accumulating, s, finite, >= 0
  double duration_s = 100.0;                // accumulation time, s, finite, > 0
  double renormalization_interval_s = 0.1;  // time between renormalisations, s, > 0 and
                                            // <= duration_s (pendulum: T or T/4)
  int max_running_points = 1000;            // running estimates kept (evenly thinned), >= 2
  IntegratorOptions solver;                 // method and tolerances for the augmented system
  // False, with a message naming the field and its bound in *why (when not null), if out of range.
  bool IsValid(std::string* why) const;
};

struct LyapunovResult {
  bool ok = false;
  std::string message;                         // why not ok; empty when ok
  double exponent_per_s = 0.0;                 // λ over the whole accumulation, s⁻¹
  double half_time_estimate_per_s = 0.0;       // λ over the first half of the intervals, s⁻¹
  double convergence_per_s = 0.0;              // |exponent − half-time estimate|, s⁻¹
  int intervals = 0;                           // renormalisations accumulated
  std::vector<std::array<double, 2>> running;  // (time since accumulation start s, estimate s⁻¹)
                                               // at renormalisations, thinned, last one included
  std::vector<double> final_state;             // y at the end, n values
  double t_final_s = 0.0;                      // end time reached
  long rhs_evaluations = 0;                    // augmented right-hand sides, all intervals
};

// Integrates system and its variational equation from (t0_s, y0); needs system.HasJacobian().
LyapunovResult LargestLyapunovExponent(const OdeSystem& system, double t0_s,
                                       const std::vector<double>& y0,
                                       const LyapunovOptions& options);

}  // namespace magpend
