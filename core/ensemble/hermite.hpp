// hermite.hpp: the extremum of θ inside one integrator step from the step's cubic Hermite
// interpolant (dense output from the end points alone).
//
// Over a step of length h from (θ0, θ̇0) to (θ1, θ̇1), with s = (t − t0)/h ∈ [0, 1],
//   θ(s) = (2s³ − 3s² + 1) θ0 + (s³ − 2s² + s) h θ̇0 + (−2s³ + 3s²) θ1 + (s³ − s²) h θ̇1,
// whose derivative dθ/ds = A s² + B s + C is the quadratic with
//   A = 3h(θ̇0 + θ̇1) − 6Δ,  B = 6Δ − h(4θ̇0 + 2θ̇1),  C = h θ̇0,  Δ = θ1 − θ0,
// and dθ/ds(0) = h θ̇0, dθ/ds(1) = h θ̇1 exactly. When θ̇ changes sign over the step (θ̇0 > 0 ≥ θ̇1:
// a maximum; θ̇0 < 0 ≤ θ̇1: a minimum) the quadratic has exactly one root in (0, 1]; θ there is the
// extremum. The interpolant is exact for cubics and its error is O(h⁴), below the error of the
// RK4 or 5(4) step itself.
//
//   double th;  if (HermiteExtremum(th0, v0, th1, v1, h, &th, nullptr)) record(th);
#pragma once

#include <algorithm>
#include <cmath>

namespace magpend {

// True when θ̇ changes sign over the step as described (then *theta is θ at the root, *s its
// position in [0, 1] when s is not null); false otherwise.
inline bool HermiteExtremum(double theta0, double velocity0, double theta1, double velocity1,
                            double h, double* theta, double* s_out) {
  const bool maximum = velocity0 > 0 && velocity1 <= 0;
  const bool minimum = velocity0 < 0 && velocity1 >= 0;
  if (!maximum && !minimum) return false;
  const double delta = theta1 - theta0;
  const double c = h * velocity0, end = h * velocity1;
  const double a = 3.0 * (c + end) - 6.0 * delta;
  const double b = 6.0 * delta - 4.0 * c - 2.0 * end;
  // The one root in (0, 1] of a s² + b s + c, c ≠ 0 and a + b + c = end of the other sign (or 0).
  double s = 1.0;
  if (end != 0.0) {
    const double disc = std::max(0.0, b * b - 4.0 * a * c);
    const double q = -0.5 * (b + std::copysign(std::sqrt(disc), b));
    // Roots q/a and c/q (the stable pair); take the one in [0, 1].
    const double r1 = q != 0.0 ? c / q : -1.0;
    const double r2 = a != 0.0 ? q / a : -1.0;
    if (r1 >= 0.0 && r1 <= 1.0)
      s = r1;
    else if (r2 >= 0.0 && r2 <= 1.0)
      s = r2;
    else
      s = -c / (end - c);  // rounding put both just outside: the linear root of θ̇
  }
  const double s2 = s * s, s3 = s2 * s;
  *theta = (2 * s3 - 3 * s2 + 1) * theta0 + (s3 - 2 * s2 + s) * c + (-2 * s3 + 3 * s2) * theta1 +
           (s3 - s2) * end;
  if (s_out != nullptr) *s_out = s;
  return true;
}

}  // namespace magpend
