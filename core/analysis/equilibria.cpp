#include "core/analysis/equilibria.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

#include <Eigen/Eigenvalues>

namespace magpend {

int EquilibriaResult::StableCount() const {
  return static_cast<int>(std::count_if(equilibria.begin(), equilibria.end(),
                                        [](const Equilibrium& e) { return e.stable; }));
}

std::array<std::complex<double>, 2> SortedEigenvalues(const Eigen::Matrix2d& m) {
  Eigen::EigenSolver<Eigen::Matrix2d> es(m, false);
  std::array<std::complex<double>, 2> ev = {es.eigenvalues()(0), es.eigenvalues()(1)};
  std::sort(ev.begin(), ev.end(), [](auto x, auto y) {
    return x.real() != y.real() ? x.real() < y.real() : x.imag() < y.imag();
  });
  return ev;
}

namespace {

// Root of a continuous f with f(lo), f(hi) of opposite sign, by bisection to machine precision.
template <class F>
double Bisect(F f, double lo, double hi, int max_iterations) {
  double flo = f(lo);
  for (int k = 0; k < max_iterations && hi - lo > 4 * std::numeric_limits<double>::epsilon() *
                                                      std::max(1.0, std::abs(lo));
       ++k) {
    const double mid = 0.5 * (lo + hi);
    const double fm = f(mid);
    if (fm == 0.0) return mid;
    if ((fm < 0) == (flo < 0)) {
      lo = mid;
      flo = fm;
    } else {
      hi = mid;
    }
  }
  return 0.5 * (lo + hi);
}

// Newton's method kept inside the bracket [lo, hi] (f(lo)·f(hi) < 0): the bracket shrinks to the
// current iterate every step and a Newton step that would leave it is replaced by bisection.
template <class F, class DF>
double SafeNewton(F f, DF df, double lo, double hi, int max_iterations) {
  double flo = f(lo);
  double x = 0.5 * (lo + hi);
  double fx = f(x);
  for (int k = 0; k < max_iterations; ++k) {
    if (fx == 0.0) return x;
    if ((fx < 0) == (flo < 0)) {
      lo = x;
      flo = fx;
    } else {
      hi = x;
    }
    const double d = df(x);
    double next = d != 0.0 ? x - fx / d : 0.5 * (lo + hi);
    if (!(next > lo && next < hi)) next = 0.5 * (lo + hi);
    const double step = std::abs(next - x);
    x = next;
    fx = f(x);
    if (step <= 2 * std::numeric_limits<double>::epsilon() * std::max(1.0, std::abs(x))) break;
  }
  return x;
}

std::string Classify(const std::array<std::complex<double>, 2>& ev) {
  const double scale = std::max({std::abs(ev[0]), std::abs(ev[1]), 1e-300});
  const double tol = 1e-12 * scale;
  const double r0 = ev[0].real(), r1 = ev[1].real();
  if (std::abs(r0) <= tol || std::abs(r1) <= tol) return "non-hyperbolic";
  const bool complex = std::abs(ev[0].imag()) > tol;
  if (r0 < 0 && r1 < 0) return complex ? "stable focus" : "stable node";
  if (r0 > 0 && r1 > 0) return complex ? "unstable focus" : "unstable node";
  return "saddle";
}

}  // namespace

std::vector<std::string> PaperLabels(std::size_t count, Currents c) {
  if (count == 5) return {"a", "b", "o", "c", "d"};
  if (count != 3) return {};
  const bool p1 = c.i1_a > 0, p2 = c.i2_a > 0;
  if (!p1 && !p2) return {"b", "o", "c"};
  if (!p1 && p2) return {"a", "b", "c"};
  if (p1 && !p2) return {"b", "c", "d"};
  return {};
}

EquilibriaResult FindEquilibria(const Pendulum& pendulum, Currents currents,
                                const EquilibriaOptions& opt) {
  EquilibriaResult result;
  std::string why;
  if (!opt.IsValid(&why)) {
    result.ok = false;
    result.message = "invalid equilibria options: " + why;
    return result;
  }
  auto F = [&](double th) { return pendulum.StaticTorque(th, currents); };
  auto dF = [&](double th) { return pendulum.StaticTorqueSlope(th, currents); };

  const int n = opt.grid_points;
  const double h = (opt.theta_max_rad - opt.theta_min_rad) / (n - 1);
  auto grid = [&](int k) { return k == n - 1 ? opt.theta_max_rad : opt.theta_min_rad + k * h; };

  // Break points: the interval ends and every critical point of F.
  std::vector<double> breaks = {opt.theta_min_rad};
  double prev = dF(grid(0));
  for (int k = 1; k < n; ++k) {
    const double cur = dF(grid(k));
    if ((prev < 0 && cur > 0) || (prev > 0 && cur < 0)) {
      breaks.push_back(Bisect(dF, grid(k - 1), grid(k), opt.max_iterations));
    } else if (cur == 0.0 && k < n - 1) {
      breaks.push_back(grid(k));
    }
    prev = cur;
  }
  breaks.push_back(opt.theta_max_rad);

  std::vector<Equilibrium> found;
  auto add = [&](double th, bool degenerate) {
    Equilibrium e;
    e.theta_rad = th;
    e.residual_nm = F(th);
    e.degenerate = degenerate;
    found.push_back(e);
  };
  for (std::size_t k = 0; k + 1 < breaks.size(); ++k) {
    const double lo = breaks[k], hi = breaks[k + 1];
    const double flo = F(lo), fhi = F(hi);
    const bool interior_lo = k > 0;  // lo is a critical point, not the interval end
    if (interior_lo && std::abs(flo) <= opt.degenerate_torque_nm) {
      add(lo, true);
      continue;  // the double root is the only zero near this critical point
    }
    if (k == 0 && flo == 0.0) add(lo, false);
    if (fhi == 0.0) {
      add(hi, false);
      continue;
    }
    if ((flo < 0) != (fhi < 0) && flo != 0.0)
      add(SafeNewton(F, dF, lo, hi, opt.max_iterations), false);
  }
  std::sort(found.begin(), found.end(),
            [](const Equilibrium& x, const Equilibrium& y) { return x.theta_rad < y.theta_rad; });
  // A root found exactly on a break point can be added from both sides.
  found.erase(std::unique(found.begin(), found.end(),
                          [](const Equilibrium& x, const Equilibrium& y) {
                            return std::abs(x.theta_rad - y.theta_rad) < 1e-12;
                          }),
              found.end());

  for (Equilibrium& e : found) {
    e.eigenvalues = SortedEigenvalues(pendulum.Linearization(e.theta_rad, 0.0, currents));
    e.type = e.degenerate ? "non-hyperbolic" : Classify(e.eigenvalues);
    e.stable =
        e.eigenvalues[0].real() < 0 && e.eigenvalues[1].real() < 0 && e.type != "non-hyperbolic";
  }
  const auto labels = PaperLabels(found.size(), currents);
  for (std::size_t k = 0; k < labels.size(); ++k) found[k].label = labels[k];
  result.equilibria = std::move(found);
  return result;
}

ApproximateRoots ComputeApproximateRoots(const PendulumParameters& p, Currents c) {
  const double s = p.sigma_nm_per_a, e = p.Epsilon(), a = p.alpha_rad;
  const double C = p.c_nm_per_rad, g = p.gamma_nm;
  const double ca = std::cos(a), sa = std::sin(a), se = std::sqrt(e);
  const double I[3] = {0.0, c.i1_a, c.i2_a};
  // Eq. (12), as printed.
  const double D1 = s * (c.i1_a - c.i2_a) * (1 + e - ca) * sa;
  const double E1 = 0.5 * s * (3 - 2 * ca - 2 * e * ca - ca * ca) * (c.i1_a + c.i2_a) +
                    (C + g) * std::pow(1 + e - ca, 2.5);
  double A[3], B[3], Cq[3];
  for (int k = 1; k <= 2; ++k) {
    A[k] = 480 * (C * e * e * ca + g * e * e - 2 * s * I[k] * se * ca);
    B[k] = 20 * (9 * C * e * ca + 9 * g * e - 2 * g * e * e + 4 * s * I[k] * se * ca);
    Cq[k] = 45 * C * ca - 30 * C * e * ca - 90 * g * e + 45 * g + 4 * g * e * e -
            8 * s * I[k] * se * ca;
  }
  const double nan = std::numeric_limits<double>::quiet_NaN();
  // x² = (−B + √(B² − AC))/C; NaN propagates where no real root exists.
  auto offset = [&](int k) {
    const double disc = B[k] * B[k] - A[k] * Cq[k];
    if (disc < 0) return nan;
    const double x2 = (-B[k] + std::sqrt(disc)) / Cq[k];
    return x2 >= 0 ? std::sqrt(x2) : nan;
  };
  ApproximateRoots r;
  r.theta_rad = {-a - offset(2), -a, -D1 / E1, a, a + offset(1)};
  const bool p1 = c.i1_a > 0, p2 = c.i2_a > 0;
  // Section 3.1, cases (i)–(iv).
  r.expected = {p2, true, p1 == p2, true, p1};
  return r;
}

}  // namespace magpend
